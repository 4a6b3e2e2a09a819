// The emulated RGB-D camera: headless start-up, pinhole geometry of the renderer, the D435i depth
// noise and invalid-pixel model, determinism under a seed, lighting, and YAML settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>

#include "core/config.h"
#include "core/error.h"
#include "sensors/camera_config.h"
#include "sensors/rgbd_camera.h"

using namespace twin;
using namespace twin::sensors;

namespace {

// An axis-aligned square facing the camera (normal -z) at depth z_m, centred at (x_m, y_m).
RenderMesh square(std::uint64_t id, double z_m, double half_m, float albedo, double x_m = 0, double y_m = 0) {
  RenderMesh m;
  m.id = id;
  const float h = static_cast<float>(half_m);
  m.positions_M = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.X_WM.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  m.albedo = Eigen::Vector3f::Constant(albedo);
  return m;
}

RenderMesh uvSphere(std::uint64_t id, double radius_m, const Eigen::Vector3d& centre, int stacks = 96, int slices = 192) {
  RenderMesh m;
  m.id = id;
  for (int i = 0; i <= stacks; ++i) {
    const double th = M_PI * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * M_PI * j / slices;
      const Eigen::Vector3f n(static_cast<float>(std::sin(th) * std::cos(ph)), static_cast<float>(std::sin(th) * std::sin(ph)),
                              static_cast<float>(std::cos(th)));
      m.positions_M.push_back(n * static_cast<float>(radius_m));
      m.normals_M.push_back(n);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * (slices + 1) + j, b = a + 1, c = a + slices + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  m.X_WM.translation() = centre;
  return m;
}

// Camera at the world origin looking along +z (optical frame = world frame), lit from behind it.
RenderScene frontLitScene() {
  RenderScene s;
  Light l;
  l.vector_W = Eigen::Vector3d(0, 0, 1);  // travels away from the camera onto what it sees
  l.intensity = 1.0f;
  s.lights.push_back(l);
  s.ambient = Eigen::Vector3f::Constant(0.15f);
  return s;
}

std::shared_ptr<EglContext> sharedContext() {
  static std::shared_ptr<EglContext> ctx = EglContext::create();
  return ctx;
}

double decodeSrgb(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double meanLinearRgb(const std::vector<std::uint8_t>& rgb) {
  double sum = 0;
  for (std::uint8_t v : rgb) sum += decodeSrgb(v / 255.0);
  return sum / static_cast<double>(rgb.size());
}

}  // namespace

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
    EXPECT_NEAR(su_img / n_img, su_ref / n_ref, 1.0) << "centre u, sphere at " << c.transpose();
    EXPECT_NEAR(sv_img / n_img, sv_ref / n_ref, 1.0) << "centre v, sphere at " << c.transpose();
    EXPECT_NEAR(std::sqrt(n_img / M_PI), std::sqrt(n_ref / M_PI), 1.0) << "radius, sphere at " << c.transpose();
    // Pinhole projection of the centre (exact for the on-axis sphere, whose image is a circle).
    if (c.x() == 0 && c.y() == 0) {
      const double r_px = K.fx * R / std::sqrt(c.z() * c.z() - R * R);
      EXPECT_NEAR(std::sqrt(n_img / M_PI), r_px, 1.0);
      EXPECT_NEAR(su_img / n_img, K.cx, 1.0);
      EXPECT_NEAR(sv_img / n_img, K.cy, 1.0);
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

// The depth target is read as RED/FLOAT where the driver offers it and as RGBA/FLOAT (the read
// every OpenGL ES driver must accept) where it does not: both reads must give the same images, bit
// for bit, on a scene with several depths and the background.
TEST(CameraRenderer, PortableDepthReadGivesTheSameImages) {
  MeshRenderer fast(sharedContext());
  MeshRenderer portable(sharedContext(), DepthReadFormat::kRgbaFloat);
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(160, 120);
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 2.0, 0.8, 0.5f));
  scene.meshes.push_back(uvSphere(2, 0.15, Eigen::Vector3d(0.1, 0.05, 1.0), 24, 48));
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

TEST(CameraDepth, PlaneAtHalfMetreMatchesTheNoiseModel) {
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.5, 2.0, 0.5f));
  Rng rng(1);
  const CameraFrameMsg f = cam.capture(scene, 1000, rng);
  EXPECT_EQ(f.capture_us, 1000);
  ASSERT_EQ(f.depth_mm.size(), 640u * 480u);
  double n = 0, sum = 0, sum2 = 0;
  for (std::uint16_t d : f.depth_mm)
    if (d) {
      n += 1;
      sum += d;
      sum2 += static_cast<double>(d) * d;
    }
  ASSERT_GT(n, 0.9 * 640 * 480);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double rms_mm = depthNoiseRms_m(0.5, s) * 1000;
  EXPECT_NEAR(rms_mm, 1.19, 0.01);  // 0.5^2 * 0.08 / (337.2 px * 0.05 m)
  std::printf("plane at 0.5 m: mean %.3f mm, sd %.3f mm, model RMS %.3f mm, %.0f valid\n", mean, sd, rms_mm, n);
  EXPECT_NEAR(mean, 500.0, 1.0);
  EXPECT_NEAR(sd, rms_mm, 0.3 * rms_mm);
}

TEST(CameraDepth, MidGreyPlaneHasNoInvalidPixelsBeyondTheLeftBand) {
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.5, 2.0, 0.5f));
  Rng rng(2);
  const CameraFrameMsg f = cam.capture(scene, 0, rng);
  // The right imager, 50 mm to the right, does not see the leftmost f*B/Z columns (33.7 px here).
  const double band_px = stereoFocalPx(s) * s.depth.baseline_m / 0.5;
  int invalid_outside = 0, valid_inside = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const bool invalid = f.depth_mm[static_cast<std::size_t>(v) * 640 + u] == 0;
      if (u >= band_px + 1 && invalid) ++invalid_outside;
      if (u <= band_px - 1 && !invalid) ++valid_inside;
    }
  EXPECT_EQ(invalid_outside, 0);
  EXPECT_EQ(valid_inside, 0);
  // Without the stereo geometry there is nothing left to invalidate on this plane.
  s.depth.stereo_occlusion = false;
  RgbdCamera flat(s, sharedContext());
  const CameraFrameMsg g = flat.capture(scene, 0, rng);
  EXPECT_EQ(std::count(g.depth_mm.begin(), g.depth_mm.end(), 0), 0);
}

TEST(CameraDepth, OcclusionEdgeLeavesAnInvalidBandOnTheFarSurface) {
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.8, 3.0, 0.5f));   // background
  scene.meshes.push_back(square(2, 0.4, 0.1, 0.5f));   // occluder, 0.2 m wide, centred
  Rng rng(3);
  const CameraFrameMsg f = cam.capture(scene, 0, rng);
  const auto& truth = cam.groundTruth().depth_m;
  const int v = 240;
  const std::size_t row = static_cast<std::size_t>(v) * 640;
  int left = -1, right = -1;
  for (int u = 0; u < 640; ++u)
    if (truth[row + u] > 0 && truth[row + u] < 0.6f) {
      if (left < 0) left = u;
      right = u;
    }
  ASSERT_GT(left, 100);
  // Band left of the occluder: f*B*(1/0.4 - 1/0.8) = 21.1 px.
  const double expected = stereoFocalPx(s) * s.depth.baseline_m * (1 / 0.4 - 1 / 0.8);
  int band = 0;
  for (int u = left - 1; u >= 0 && f.depth_mm[row + u] == 0; --u) ++band;
  std::printf("occluder left edge at u=%d: invalid band %d px (model %.2f px)\n", left, band, expected);
  EXPECT_NEAR(band, expected, 2.0);
  // On the right of the occluder only the correlation-window edge band (1 px) is lost.
  int right_band = 0;
  for (int u = right + 1; u < 640 && f.depth_mm[row + u] == 0; ++u) ++right_band;
  EXPECT_LE(right_band, s.depth.edge_band_px);
  EXPECT_GE(right_band, 1);
  // The occluder itself keeps its depth.
  EXPECT_NEAR(f.depth_mm[row + (left + right) / 2], 400, 6);
}

TEST(CameraDepth, DarkAndSpecularSurfacesLoseDepth) {
  CameraSettings s;
  s.depth.stereo_occlusion = false;  // isolate the surface effects
  RgbdCamera cam(s, sharedContext());
  Rng rng(4);
  RenderScene dark = frontLitScene();
  dark.meshes.push_back(square(1, 0.6, 2.0, 0.02f));
  const CameraFrameMsg fd = cam.capture(dark, 0, rng);
  EXPECT_EQ(std::count(fd.depth_mm.begin(), fd.depth_mm.end(), 0), 640 * 480);

  RenderScene shiny = frontLitScene();
  shiny.meshes.push_back(square(2, 0.6, 2.0, 0.5f));
  shiny.meshes[0].specular = 0.9f;
  const CameraFrameMsg fs = cam.capture(shiny, 0, rng);
  // Facing the camera, the centre is within 12 deg of the mirror direction: saturated, no depth.
  int centre_valid = 0;
  for (int v = 230; v < 250; ++v)
    for (int u = 310; u < 330; ++u) centre_valid += fs.depth_mm[static_cast<std::size_t>(v) * 640 + u] != 0;
  EXPECT_EQ(centre_valid, 0);
  // A matte plane in the same place keeps every pixel.
  RenderScene matte = frontLitScene();
  matte.meshes.push_back(square(3, 0.6, 2.0, 0.5f));
  const CameraFrameMsg fm = cam.capture(matte, 0, rng);
  EXPECT_EQ(std::count(fm.depth_mm.begin(), fm.depth_mm.end(), 0), 0);
}

TEST(CameraDepth, RangeLimitsInvalidate) {
  CameraSettings s;
  s.depth.stereo_occlusion = false;
  s.depth.max_range_m = 2.0;
  RgbdCamera cam(s, sharedContext());
  Rng rng(5);
  EXPECT_NEAR(minRange_m(s), 337.2 * 0.05 / 126, 0.01);
  for (double z : {0.1, 3.0}) {
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(square(1, z, 10.0, 0.5f));
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    EXPECT_EQ(std::count(f.depth_mm.begin(), f.depth_mm.end(), 0), 640 * 480) << "plane at " << z << " m";
  }
}

TEST(CameraNoise, SameSeedSameImagesDifferentSeedDifferentNoise) {
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.7, 2.0, 0.5f));
  scene.meshes.push_back(uvSphere(2, 0.1, {0.05, 0, 0.5}, 32, 64));
  Rng a(42), b(42), c(43);
  const CameraFrameMsg fa = cam.capture(scene, 0, a), fb = cam.capture(scene, 0, b), fc = cam.capture(scene, 0, c);
  EXPECT_EQ(fa.rgb, fb.rgb);
  EXPECT_EQ(fa.depth_mm, fb.depth_mm);
  std::size_t rgb_diff = 0, depth_diff = 0;
  for (std::size_t i = 0; i < fa.rgb.size(); ++i) rgb_diff += fa.rgb[i] != fc.rgb[i];
  for (std::size_t i = 0; i < fa.depth_mm.size(); ++i) depth_diff += fa.depth_mm[i] != fc.depth_mm[i];
  EXPECT_GT(rgb_diff, fa.rgb.size() / 4);
  EXPECT_GT(depth_diff, fa.depth_mm.size() / 4);
  // The next frame from the same stream is new noise, not a replay.
  const CameraFrameMsg fa2 = cam.capture(scene, 0, a);
  EXPECT_NE(fa.depth_mm, fa2.depth_mm);
}

TEST(CameraRgb, HalfTheLightGivesHalfTheLinearSignal) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.5f));
  CameraSettings s;
  RgbdCamera full(s, sharedContext());
  s.rgb.light_scale = 0.5;
  RgbdCamera half(s, sharedContext());
  Rng rng(6);
  const double m_full = meanLinearRgb(full.capture(scene, 0, rng).rgb);
  const double m_half = meanLinearRgb(half.capture(scene, 0, rng).rgb);
  // Linear radiance 0.575 at full light (not saturated); encoded means differ by 0.5^(1/2.2).
  std::printf("mean linear RGB: full light %.4f, half light %.4f, ratio %.4f\n", m_full, m_half, m_half / m_full);
  EXPECT_NEAR(m_full, 0.575, 0.03);
  EXPECT_NEAR(m_half / m_full, 0.5, 0.05);
}

// The fragment shader is generated per variant (light count and kinds, matte or specular). Each
// variant must give the Blinn-Phong radiance of docs/sensors.md: here at the centre of a square
// facing the camera, computed on the CPU, for a directional light alone, with a point light added
// and with all four lights the renderer takes (the most flat varyings the shaders pass), on a
// matte and on a glossy surface.
TEST(CameraRgb, EveryShadingVariantGivesTheDocumentedRadiance) {
  MeshRenderer r(sharedContext());
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(64, 48);
  ImagingParams imaging;
  imaging.glare = 0.3f;
  Light key;  // travels along +z, away from the camera: n.l = n.h = 1 at the centre
  key.vector_W = Eigen::Vector3d(0, 0, 1);
  key.intensity = 0.4f;
  Light lamp;
  lamp.kind = Light::Kind::Point;
  lamp.vector_W = Eigen::Vector3d(0.3, 0, 0);
  lamp.intensity = 0.1f;
  Light fill;  // from above and behind the camera, off the axis
  fill.vector_W = Eigen::Vector3d(0, 0.6, 0.8);
  fill.intensity = 0.15f;
  Light lamp2 = lamp;
  lamp2.vector_W = Eigen::Vector3d(-0.2, 0.1, 0.1);
  lamp2.intensity = 0.05f;
  const std::vector<Light> all_lights = {key, lamp, fill, lamp2};
  ASSERT_EQ(all_lights.size(), static_cast<std::size_t>(MeshRenderer::kMaxLights));
  const double z = 0.6, albedo = 0.5, ambient = 0.15, shininess = 32;
  // Blinn-Phong at the centre point p = (0, 0, z), normal and view direction (0, 0, -1).
  auto expected = [&](std::size_t num_lights, double specular) {
    const Eigen::Vector3d n(0, 0, -1), v(0, 0, -1), p(0, 0, z);
    double radiance = ambient * albedo;
    for (std::size_t i = 0; i < num_lights; ++i) {
      const Light& L = all_lights[i];
      Eigen::Vector3d l;
      double e = L.intensity;
      if (L.kind == Light::Kind::Point) {
        const Eigen::Vector3d d = L.vector_W - p;
        l = d.normalized();
        e /= d.squaredNorm();
      } else {
        l = -L.vector_W.normalized();
      }
      const double ndh = std::max(0.0, n.dot((l + v).normalized()));
      const double broad = std::pow(ndh, shininess / 16);
      const double lobe = std::pow(broad, 16) + imaging.glare * broad;
      radiance += e * std::max(0.0, n.dot(l)) * (albedo * (1 - specular) + specular * lobe);
    }
    return radiance;
  };
  for (std::size_t num_lights : {1, 2, 4})
    for (double specular : {0.0, 0.3}) {
      RenderScene scene;
      scene.ambient = Eigen::Vector3f::Constant(static_cast<float>(ambient));
      scene.lights.assign(all_lights.begin(), all_lights.begin() + static_cast<long>(num_lights));
      RenderMesh m = square(1, z, 1.0, static_cast<float>(albedo));
      m.specular = static_cast<float>(specular);
      m.shininess = static_cast<float>(shininess);
      scene.meshes.push_back(m);
      RenderOutput out;
      r.render(scene, cam, imaging, out);
      const std::size_t centre = 4 * (24 * 64 + 32);
      const double got = decodeSrgb(out.rgba[centre] / 255.0);
      // One 8-bit level near 0.4 is about 0.0035 in linear units; the sRGB fit adds up to 0.083 level.
      EXPECT_NEAR(got, expected(num_lights, specular), 0.006) << num_lights << " lights, specular " << specular;
      std::printf("%zu lights, specular %.1f: rendered %.4f, Blinn-Phong %.4f\n", num_lights, specular, got,
                  expected(num_lights, specular));
    }
}

// The shader encodes sRGB with a polynomial fit (docs/sensors.md, "Shading") whose error is 0.083
// of one 8-bit level. Lit by ambient alone, a white square must then round to the exact sRGB code:
// for every code n, linear levels that encode to n + 0.35 and n + 0.65 must give n and n + 1 (a fit
// off by more than 0.15 level somewhere fails), over the whole range, including the linear
// segment below linear 0.0031308.
TEST(CameraRgb, ColourIsEncodedWithTheSrgbCurve) {
  MeshRenderer r(sharedContext());
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(64, 48);
  int wrong = 0;
  for (int n = 0; n < 255; ++n)
    for (double offset : {0.35, 0.65}) {
      const double level = n + offset;  // the exact encoded value, in 8-bit levels
      RenderScene scene;
      scene.ambient = Eigen::Vector3f::Constant(static_cast<float>(decodeSrgb(level / 255.0)));
      scene.meshes.push_back(square(1, 0.6, 1.0, 1.0f));
      RenderOutput out;
      r.render(scene, cam, ImagingParams{}, out);
      const int got = out.rgba[4 * (24 * 64 + 32)];
      const int want = offset < 0.5 ? n : n + 1;
      if (got != want) ++wrong;
      EXPECT_EQ(got, want) << "exact level " << level;
    }
  std::printf("sRGB encoding: %d of 510 codes off the exact rounding\n", wrong);
}

TEST(CameraRgb, SensorNoiseFollowsReadPlusShotModel) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.5f));
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  Rng rng(8);
  const CameraFrameMsg f = cam.capture(scene, 0, rng);
  double n = 0, sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < f.rgb.size(); i += 3) {
    n += 1;
    sum += f.rgb[i];
    sum2 += static_cast<double>(f.rgb[i]) * f.rgb[i];
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // Linear level L = 0.575: sigma = sqrt(0.002^2 + 0.0004 L) = 0.0153, times the sRGB slope
  // 1.055/2.4 L^(-7/12) = 0.61, times 255: 2.37 levels.
  const double L = 0.575;
  const double expected = std::sqrt(4e-6 + 4e-4 * L) * (1.055 / 2.4) * std::pow(L, -7.0 / 12.0) * 255.0;
  std::printf("RGB noise on the grey plane: sd %.3f levels (model %.3f)\n", sd, expected);
  EXPECT_NEAR(sd, expected, 0.3 * expected);
  s.rgb.enabled = false;
  RgbdCamera clean(s, sharedContext());
  const CameraFrameMsg g = clean.capture(scene, 0, rng);
  EXPECT_EQ(std::count(g.rgb.begin(), g.rgb.end(), g.rgb[0]), static_cast<long>(g.rgb.size()));
}

TEST(CameraRgb, WarmIlluminantAgainstDaylightBalanceTintsRed) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.5f));
  CameraSettings s;
  s.rgb.illuminant_K = 3000;
  RgbdCamera warm(s, sharedContext());
  Rng rng(7);
  const CameraFrameMsg f = warm.capture(scene, 0, rng);
  double r = 0, b = 0;
  for (std::size_t i = 0; i < f.rgb.size(); i += 3) {
    r += f.rgb[i];
    b += f.rgb[i + 2];
  }
  std::printf("3000 K light, 6500 K balance: R/B = %.3f\n", r / b);
  EXPECT_GT(r / b, 1.5);
  const Eigen::Vector3f neutral = blackbodyRgb(6500);
  EXPECT_NEAR(neutral.x(), 1.0f, 0.05f);
  EXPECT_NEAR(neutral.z(), 1.0f, 0.05f);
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
  expectError("rgb: {light_scale: 3}", "rgb.light_scale");
  expectError("rgb: {light_scale: 3}", "[0.2, 2]");
  expectError("depth: {subpixle: 0.1}", "unknown key");
  expectError("preset: d435i_1280x720", "d435i_640x480");
  expectError("position_m: [0, 0, 1]", "look_at_m");
  expectError("resolution: [640.5, 480]", "whole numbers");
}
