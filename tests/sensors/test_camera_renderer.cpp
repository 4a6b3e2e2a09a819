// The camera's renderer: headless start-up, pinhole geometry, the mesh cache, the portable depth
// read, and the YAML settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/config.h"
#include "core/error.h"
#include "sensors/camera_config.h"
#include "sensors/rgbd_camera.h"
#include "camera_test_scenes.h"

using namespace twin;
using namespace twin::sensors;
using namespace twin::sensors::test;

TEST(CameraRenderer, StartsHeadlessWithoutADisplay) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  auto ctx = EglContext::create();
  ASSERT_NE(ctx, nullptr);
  EXPECT_FALSE(ctx->glRenderer().empty());
  EXPECT_TRUE(ctx->platform() == "surfaceless" || ctx->platform() == "device");
  std::printf("EGL platform %s, GL_RENDERER %s, GL_VERSION %s\n", ctx->platform().c_str(), ctx->glRenderer().c_str(),
              ctx->glVersion().c_str());
  MeshRenderer r(ctx);
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 1.0, 2.0, 0.5f));
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(64, 48);
  RenderOutput out;
  r.render(scene, cam, {}, out);
  ASSERT_EQ(out.depth_m.size(), 64u * 48u);
  EXPECT_NEAR(out.depth_m[24 * 64 + 32], 1.0f, 1e-5f);
}

TEST(CameraRenderer, UnknownPlatformIsAClearError) {
  EglContextOptions opt;
  opt.platform = "x11";
  try {
    EglContext::create(opt);
    FAIL() << "expected an EglError";
  } catch (const EglError& e) {
    EXPECT_NE(std::string(e.what()).find("auto, device or surfaceless"), std::string::npos) << e.what();
  }
}

TEST(CameraRenderer, SphereProjectsAsThePinholeModelPredicts) {
  MeshRenderer r(sharedContext());
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(640, 480);
  const CameraIntrinsics& K = cam.intrinsics;
  const double R = 0.1;
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d(0.3, -0.2, 1.2)}) {
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(uvSphere(7, R, c));
    RenderOutput out;
    r.render(scene, cam, {}, out);
    // Rendered silhouette vs the exact one: a pixel is inside when its centre's ray meets the sphere.
    double n_img = 0, su_img = 0, sv_img = 0, n_ref = 0, su_ref = 0, sv_ref = 0;
    for (int v = 0; v < K.height_px; ++v)
      for (int u = 0; u < K.width_px; ++u) {
        if (out.depth_m[static_cast<std::size_t>(v) * K.width_px + u] > 0) {
          n_img += 1;
          su_img += u;
          sv_img += v;
        }
        const Eigen::Vector3d ray = Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1).normalized();
        const double tc = ray.dot(c);
        if ((c - tc * ray).squaredNorm() <= R * R) {
          n_ref += 1;
          su_ref += u;
          sv_ref += v;
        }
      }
    ASSERT_GT(n_img, 100);
    std::printf("sphere at (%.2f %.2f %.2f): centre (%.3f, %.3f) vs (%.3f, %.3f), radius %.3f vs %.3f px\n", c.x(), c.y(),
                c.z(), su_img / n_img, sv_img / n_img, su_ref / n_ref, sv_ref / n_ref, std::sqrt(n_img / M_PI),
                std::sqrt(n_ref / M_PI));
    // Tolerance 0.1 px (measured: centres within 0.01 px, radii within 0.04 px; the sphere is a
    // tessellated mesh, whose silhouette lies a little inside the true one).
    EXPECT_NEAR(su_img / n_img, su_ref / n_ref, 0.1) << "centre u, sphere at " << c.transpose();
    EXPECT_NEAR(sv_img / n_img, sv_ref / n_ref, 0.1) << "centre v, sphere at " << c.transpose();
    EXPECT_NEAR(std::sqrt(n_img / M_PI), std::sqrt(n_ref / M_PI), 0.1) << "radius, sphere at " << c.transpose();
    // Pinhole projection of the centre (exact for the on-axis sphere, whose image is a circle).
    if (c.x() == 0 && c.y() == 0) {
      const double r_px = K.fx * R / std::sqrt(c.z() * c.z() - R * R);
      std::printf("on-axis sphere: radius %.3f px, pinhole %.3f px\n", std::sqrt(n_img / M_PI), r_px);
      EXPECT_NEAR(std::sqrt(n_img / M_PI), r_px, 0.1);
      EXPECT_NEAR(su_img / n_img, K.cx, 0.1);
      EXPECT_NEAR(sv_img / n_img, K.cy, 0.1);
      // Depth at the centre is z along the optical axis to the near pole: Z - R.
      EXPECT_NEAR(out.depth_m[240 * 640 + 320], c.z() - R, 1e-3);
    }
  }
}

TEST(CameraRenderer, StaticMeshesAreCachedAndDynamicOnesReuploaded) {
  MeshRenderer r(sharedContext());
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(160, 120);
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 2.0, 5.0, 0.5f));
  scene.meshes.push_back(square(2, 1.0, 0.1f, 0.5f));
  scene.meshes[1].dynamic = true;
  RenderOutput out;
  r.render(scene, cam, {}, out);
  EXPECT_EQ(r.cachedMeshCount(), 2u);
  r.render(scene, cam, {}, out);
  // Only the dynamic square's 4 positions (48 bytes) travel on the second frame.
  EXPECT_EQ(r.lastTimings().uploaded_bytes, 4 * sizeof(Eigen::Vector3f));
  // Moving the dynamic mesh's vertices (not its pose) must show up in the image.
  for (auto& p : scene.meshes[1].positions_M) p.z() -= 0.5f;
  r.render(scene, cam, {}, out);
  EXPECT_NEAR(out.depth_m[60 * 160 + 80], 0.5f, 1e-5f);
  scene.meshes.push_back(scene.meshes[0]);
  EXPECT_THROW(r.render(scene, cam, {}, out), InvariantError);  // duplicate id
}

namespace {
// A 160 x 120 D435i-like camera and a scene with several depths and background: a sphere 1 m away
// in front of a plane at 2 m that leaves the image's edges empty.
RenderCamera smallCamera() {
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(160, 120);
  return cam;
}
RenderScene sphereBeforeAPlane() {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 2.0, 0.8, 0.5f));
  scene.meshes.push_back(uvSphere(2, 0.15, Eigen::Vector3d(0.1, 0.05, 1.0), 24, 48));
  return scene;
}
}  // namespace

// The EGL device platform, the path an NVIDIA GPU takes, asked for by name: on a machine without a
// GPU it takes Mesa's software device, so that the enumeration, the device's display, its context
// and a render run here too. Both software, the images must equal the surfaceless platform's bit
// for bit (the same llvmpipe); on a GPU the device's depth must still be the plane's.
TEST(CameraRenderer, DevicePlatformStartsAndRendersHeadless) {
  unsetenv("TWIN_EGL_PLATFORM");  // it would override the option
  EglContextOptions opt;
  opt.platform = "device";
  const std::shared_ptr<EglContext> device = EglContext::create(opt);
  EXPECT_EQ(device->platform(), "device");
  EXPECT_TRUE(device->fallbackReason().empty());
  std::printf("EGL device platform: GL_RENDERER %s, GL_VERSION %s\n", device->glRenderer().c_str(),
              device->glVersion().c_str());
  const RenderCamera cam = smallCamera();
  const RenderScene scene = sphereBeforeAPlane();
  RenderOutput on_device, on_surfaceless;
  {
    MeshRenderer r(device);
    r.render(scene, cam, {}, on_device);
  }
  MeshRenderer(sharedContext()).render(scene, cam, {}, on_surfaceless);
  ASSERT_EQ(on_device.depth_m.size(), 160u * 120u);
  EXPECT_NEAR(on_device.depth_m[60 * 160 + 60], 2.0f, 1e-4f);  // left of the sphere: the plane behind it
  const auto hits = std::count_if(on_device.depth_m.begin(), on_device.depth_m.end(), [](float z) { return z > 0; });
  EXPECT_GT(hits, 1000);
  if (device->isSoftware() && sharedContext()->isSoftware()) {
    EXPECT_EQ(std::memcmp(on_device.depth_m.data(), on_surfaceless.depth_m.data(), on_device.depth_m.size() * sizeof(float)), 0);
    EXPECT_EQ(on_device.rgba, on_surfaceless.rgba);
    EXPECT_EQ(on_device.material, on_surfaceless.material);
  }
}

// The depth target is read as RED/FLOAT where the driver offers it and as RGBA/FLOAT (the read
// every OpenGL ES driver must accept) where it does not: both reads must give the same images, bit
// for bit, on a scene with several depths and the background.
TEST(CameraRenderer, PortableDepthReadGivesTheSameImages) {
  MeshRenderer fast(sharedContext());
  MeshRenderer portable(sharedContext(), DepthReadFormat::kRgbaFloat);
  const RenderCamera cam = smallCamera();
  const RenderScene scene = sphereBeforeAPlane();
  RenderOutput a, b;
  fast.render(scene, cam, {}, a);
  portable.render(scene, cam, {}, b);
  EXPECT_TRUE(portable.readsDepthAsRgba());
  std::printf("this driver's depth read: %s\n", fast.readsDepthAsRgba() ? "RGBA/FLOAT" : "RED/FLOAT");
  ASSERT_EQ(a.depth_m.size(), b.depth_m.size());
  EXPECT_EQ(std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * sizeof(float)), 0);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.material, b.material);
  // The scene has hits at several depths and background pixels, so the comparison says something.
  const auto hits = std::count_if(a.depth_m.begin(), a.depth_m.end(), [](float z) { return z > 0; });
  EXPECT_GT(hits, 1000);
  EXPECT_LT(hits, static_cast<long>(a.depth_m.size()));
}

// The D435i's modes as the datasheet and published calibrations give them: the 87 deg FOV spans
// the 1280-column imager (1280 x 720 keeps it whole, 848 x 480 scales it), while 640 x 480 keeps
// the imager's 800 rows at 480 and crops the width: its focal length is 0.6 of 1280 x 720's.
TEST(CameraIntrinsics, D435iModesScaleTheImagerAndCropIt) {
  const auto fov = [](double half_extent_px, double f_px) { return 2 * std::atan(half_extent_px / f_px) * 180 / M_PI; };
  const CameraIntrinsics hd = d435iIntrinsics(1280, 720), wide = d435iIntrinsics(848, 480), vga = d435iIntrinsics(640, 480);
  EXPECT_NEAR(fov(640, hd.fx), 87.0, 1e-9);
  EXPECT_NEAR(fov(360, hd.fy), 58.0, 2.0);  // the sheet's vertical 58 deg, to its stated tolerance
  EXPECT_NEAR(fov(424, wide.fx), 87.0, 0.5);
  EXPECT_NEAR(vga.fx / hd.fx, 0.6, 1e-12);
  EXPECT_NEAR(fov(240, vga.fy), fov(400, hd.fy), 1e-9);  // the whole imager height
  EXPECT_LT(fov(320, vga.fx), 80.0);                      // not 87: the width is cropped
  EXPECT_DOUBLE_EQ(vga.fx, vga.fy);
  EXPECT_DOUBLE_EQ(vga.cx, 319.5);
  EXPECT_DOUBLE_EQ(vga.cy, 239.5);
}

TEST(CameraConfig, LoadsSettingsAndRejectsMistakes) {
  const ConfigNode ok = ConfigNode::loadString(R"(
preset: d435i_848x480
position_m: [0.5, 0, 0.5]
look_at_m: [0, 0, 0]
depth: {subpixel: 0.05, max_range_m: 3}
rgb: {light_scale: 0.4, illuminant_K: 4000}
)", "camera.yaml");
  const CameraSettings s = loadCameraSettings(ok);
  EXPECT_EQ(s.intrinsics.width_px, 848);
  EXPECT_NEAR(s.intrinsics.fx, 0.5 * 848 / std::tan(43.5 * M_PI / 180), 1e-9);
  EXPECT_DOUBLE_EQ(s.depth.subpixel, 0.05);
  EXPECT_DOUBLE_EQ(s.rgb.light_scale, 0.4);
  EXPECT_NEAR((s.X_WC.linear().col(2) - Eigen::Vector3d(-1, 0, -1).normalized()).norm(), 0, 1e-12);

  auto expectError = [](const std::string& yaml, const std::string& needle) {
    try {
      loadCameraSettings(ConfigNode::loadString(yaml, "camera.yaml"));
      ADD_FAILURE() << "no error for: " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("camera.yaml"), std::string::npos) << e.what();
    }
  };
  expectError("rgb: {white_balance_K: 1500}", "[2800, 6500]");  // no camera balances that far
  expectError("rgb: {illuminant_K: 1500}", "rgb.illuminant_K");    // the fit has no blue there
  expectError("rgb: {light_scale: 3}", "rgb.light_scale");
  expectError("rgb: {light_scale: 3}", "[0.2, 2]");
  expectError("depth: {subpixle: 0.1}", "unknown key");
  expectError("preset: d435i_1280x720", "d435i_640x480");
  expectError("position_m: [0, 0, 1]", "look_at_m");
  expectError("up: [0, 1, 0]", "give those too");  // it would be ignored on the default pose
  expectError("resolution: [640.5, 480]", "element 0: expected a whole number in [16, 4096], found 640.5");
  // Only the low threshold given, above the default high one: the message blames the key written.
  expectError("depth: {dark_return_lo: 0.1}", "field 'depth.dark_return_lo'");
  expectError("depth: {dark_return_lo: 0.1}", "dark_return_hi (0.08, the default) must exceed dark_return_lo (0.1)");
  // A FOV beside calibrated intrinsics would be ignored; the stereo FOV key is gone (the image's fx).
  expectError("hfov_deg: 80\nintrinsics: {fx: 615, fy: 615, cx: 319.5, cy: 239.5}", "field 'hfov_deg'");
  expectError("depth: {hfov_deg: 87}", "the stereo focal length is the image's fx");
  // Settings under which no pixel could ever have depth, or every specular one loses it.
  expectError("depth: {max_range_m: 0.1}", "field 'depth.max_range_m': the depth range is empty");
  expectError("depth: {max_range_m: 0.1}", "0.1606");  // 404.6 px * 0.05 m / 126 px
  expectError("depth: {min_range_m: 7}", "field 'depth.min_range_m'");
  expectError("intrinsics: {fx: 20000, fy: 20000, cx: 319.5, cy: 239.5}", "field 'intrinsics'");
  expectError("depth: {max_disparity_px: 1}", "field 'depth.max_disparity_px'");
  expectError("hfov_deg: 10\nresolution: [4096, 2304]", "field 'hfov_deg'");
  EXPECT_NO_THROW(loadCameraSettings(ConfigNode::loadString("depth: {enabled: false, max_range_m: 0.1}", "camera.yaml")));
  // Clip planes that miss the depth range (6 m by default; 0.16 m at the nearest).
  expectError("near_m: 7\nfar_m: 9", "field 'near_m': the clip planes [near_m 7, far_m 9] m miss the depth range");
  expectError("far_m: 0.15", "field 'far_m'");
  EXPECT_NO_THROW(loadCameraSettings(ConfigNode::loadString("far_m: 0.3", "camera.yaml")));  // cuts the depth, as asked
  // Looking straight down with the default up (z): the roll is undefined; an up across the view fixes it.
  expectError("position_m: [0, 0, 0.5]\nlook_at_m: [0, 0, 0]", "field 'up': the default [0, 0, 1] is parallel to the view");
  expectError("position_m: [0, 0, 0.5]\nlook_at_m: [0, 0, 0]\nup: [0, 0, -2]", "field 'up': is parallel");
  EXPECT_NO_THROW(
      loadCameraSettings(ConfigNode::loadString("position_m: [0, 0, 0.5]\nlook_at_m: [0, 0, 0]\nup: [1, 0, 0]", "camera.yaml")));
  expectError("depth: {specular_grazing_deg: 5}", "field 'depth.specular_grazing_deg': specular_mirror_deg (12) must be "
                                                  "below specular_grazing_deg (5)");
}
