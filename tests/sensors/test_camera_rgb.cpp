// The emulated camera's colour image: light level, the shading variants' radiance, the sRGB
// encoding, the sensor noise model and the illuminant's white balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sensors/rgbd_camera.h"
#include "camera_test_scenes.h"

using namespace twin;
using namespace twin::sensors;
using namespace twin::sensors::test;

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

// Exposure is a linear gain on the scene's radiance before encoding: half the exposure, half the
// linear signal (as half the light), and double it, double (0.575 -> 1.15 would clip: a darker
// square, albedo 0.25, keeps it below 1).
TEST(CameraRgb, ExposureScalesTheLinearSignal) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.25f));
  CameraSettings s;
  RgbdCamera nominal(s, sharedContext());
  s.rgb.exposure = 0.5;
  RgbdCamera half(s, sharedContext());
  s.rgb.exposure = 2.0;
  RgbdCamera twice(s, sharedContext());
  Rng rng(8);
  const double m1 = meanLinearRgb(nominal.capture(scene, 0, rng).rgb);
  const double m_half = meanLinearRgb(half.capture(scene, 0, rng).rgb);
  const double m2 = meanLinearRgb(twice.capture(scene, 0, rng).rgb);
  std::printf("mean linear RGB: exposure 1 %.4f, 0.5 %.4f (ratio %.4f), 2 %.4f (ratio %.4f)\n", m1, m_half, m_half / m1, m2,
              m2 / m1);
  EXPECT_NEAR(m_half / m1, 0.5, 0.05);
  EXPECT_NEAR(m2 / m1, 2.0, 0.1);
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

// A 3000 K light under a camera balanced for 6500 K tints the image red, at the same brightness:
// a light's intensity is its luminance. Measured on a dark grey square, whose linear signal stays
// far below full scale in every channel (a clipped red channel would hide the ratio). Tanner
// Helland's black-body fit gives sRGB (255, 177.2, 109.9) at 3000 K and (255, 254.1, 250.1) at
// 6500 K: linear (2.269, 1, 0.353) and (1.008, 1, 0.965), so the camera's linear R/B is
// (2.269 / 1.008) / (0.353 / 0.965) = 6.15.
TEST(CameraRgb, WarmIlluminantAgainstDaylightBalanceTintsRedAtTheSameLuminance) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.1f));
  const auto linearMeans = [&](const CameraSettings& s, std::uint64_t seed) {
    RgbdCamera cam(s, sharedContext());
    Rng rng(seed);
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < f.rgb.size(); i += 3)
      for (int c = 0; c < 3; ++c) sum[c] += decodeSrgb(f.rgb[i + c] / 255.0);
    return Eigen::Vector3d(sum / static_cast<double>(f.rgb.size() / 3));
  };
  const auto luminance = [](const Eigen::Vector3d& c) { return 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z(); };
  CameraSettings s;
  const Eigen::Vector3d daylight = linearMeans(s, 7);
  s.rgb.illuminant_K = 3000;
  const Eigen::Vector3d warm = linearMeans(s, 7);
  std::printf("3000 K light, 6500 K balance: linear R/B %.3f (6.15 expected), luminance %.4f (daylight %.4f), "
              "red %.3f\n", warm.x() / warm.z(), luminance(warm), luminance(daylight), warm.x());
  ASSERT_LT(warm.maxCoeff(), 0.5);  // nothing near full scale
  EXPECT_NEAR(warm.x() / warm.z(), 6.15, 0.15);
  EXPECT_NEAR(luminance(warm), luminance(daylight), 0.02 * luminance(daylight));
  EXPECT_NEAR(daylight.x() / daylight.z(), 1.0, 0.03);
  // Balanced for the light it is under, the camera sees grey as grey again, as bright as before.
  s.rgb.white_balance_K = 3000;
  const Eigen::Vector3d balanced = linearMeans(s, 7);
  EXPECT_NEAR(balanced.x() / balanced.z(), 1.0, 0.03);
  EXPECT_NEAR(luminance(balanced), luminance(daylight), 0.02 * luminance(daylight));
  // The other way round (daylight under a camera balanced for 3000 K): blue by the inverse ratio,
  // and no brighter either (the two temperatures' colours alone would brighten it 23 %).
  s.rgb.illuminant_K = 6500;
  const Eigen::Vector3d cool = linearMeans(s, 7);
  std::printf("6500 K light, 3000 K balance: linear B/R %.3f, luminance %.4f\n", cool.z() / cool.x(), luminance(cool));
  EXPECT_NEAR(cool.z() / cool.x(), 6.15, 0.15);
  EXPECT_NEAR(luminance(cool), luminance(daylight), 0.02 * luminance(daylight));
  const Eigen::Vector3f neutral = blackbodyRgb(6500);
  EXPECT_NEAR(neutral.x(), 1.008f, 0.002f);
  EXPECT_NEAR(neutral.z(), 0.965f, 0.002f);
}

// rgb.glare weights a broad specular lobe (docs/sensors.md "Shading"): a shiny object's highlight
// spreads over its lit side and clips; the light does not spill onto neighbouring pixels (veiling
// glare in the lens is not modelled), and matte surfaces never change.
TEST(CameraRgb, GlareBrightensTheShinySurfaceOnly) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.8, 2.0, 0.3f));  // matte background
  scene.meshes.push_back(uvSphere(2, 0.1, {0, 0, 0.5}, 48, 96));
  scene.meshes[1].albedo = Eigen::Vector3f::Constant(0.3f);
  const auto capture = [&](double glare, float specular, std::vector<float>* truth_depth) {
    CameraSettings s;
    s.rgb.glare = glare;
    scene.meshes[1].specular = specular;
    RgbdCamera cam(s, sharedContext());
    Rng rng(12);
    CameraFrameMsg f = cam.capture(scene, 0, rng);
    if (truth_depth) *truth_depth = cam.groundTruth().depth_m;
    return f.rgb;
  };
  std::vector<float> depth;
  const auto shiny0 = capture(0.0, 0.6f, &depth), shiny2 = capture(2.0, 0.6f, nullptr);
  std::size_t ball = 0, brighter = 0, background_changed = 0;
  for (std::size_t p = 0; p < depth.size(); ++p) {
    const bool on_ball = depth[p] > 0 && depth[p] < 0.7f;
    int sum0 = 0, sum2 = 0;
    for (int c = 0; c < 3; ++c) sum0 += shiny0[3 * p + c], sum2 += shiny2[3 * p + c];
    if (on_ball) {
      ++ball;
      brighter += sum2 > sum0 + 30;  // 10 levels a channel: far beyond the noise
    } else {
      background_changed += sum2 != sum0;
    }
  }
  std::printf("glare 2 against 0: %zu of %zu ball pixels brighter, %zu background pixels changed\n", brighter, ball,
              background_changed);
  ASSERT_GT(ball, 5000u);
  EXPECT_GT(brighter, ball / 2);
  EXPECT_EQ(background_changed, 0u);
  EXPECT_TRUE(capture(0.0, 0.0f, nullptr) == capture(2.0, 0.0f, nullptr));  // a matte ball: no lobe at all
}

// Light at or above full scale clips in the sensor after its noise: a blown-out square reads flat
// 255 in every channel, while one just below full scale keeps its noise.
TEST(CameraRgb, SaturatedPixelsAreFlatFullScale) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.8f));
  CameraSettings s;
  s.rgb.exposure = 4.0;  // linear 0.8 * 1.15 * 4, far above 1
  RgbdCamera blown(s, sharedContext());
  Rng rng(13);
  const CameraFrameMsg f = blown.capture(scene, 0, rng);
  EXPECT_EQ(std::count(f.rgb.begin(), f.rgb.end(), 255), static_cast<long>(f.rgb.size()));
  s.rgb.exposure = 0.9;  // linear about 0.83: noisy
  RgbdCamera bright(s, sharedContext());
  const CameraFrameMsg g = bright.capture(scene, 0, rng);
  EXPECT_LT(std::count(g.rgb.begin(), g.rgb.end(), g.rgb[0]), static_cast<long>(g.rgb.size() / 4));
}

// The rules below each survived a deliberate mutation against the earlier tests; these pin them.
// The background (nothing hit) is lit like the scene: light_scale, exposure and white balance.
TEST(CameraRgb, BackgroundFollowsLightScaleExposureAndWhiteBalance) {
  RenderScene scene;  // nothing hit: background 0.2 grey
  const auto meanRgb = [&](const CameraSettings& s) {
    RgbdCamera cam(s, sharedContext());
    Rng rng(31);
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < f.rgb.size(); i += 3)
      for (int c = 0; c < 3; ++c) sum[c] += decodeSrgb(f.rgb[i + c] / 255.0);
    return Eigen::Vector3d(sum / static_cast<double>(f.rgb.size() / 3));
  };
  CameraSettings s;
  s.rgb.enabled = false;
  EXPECT_NEAR(meanRgb(s).y(), 0.2, 0.003);
  s.rgb.light_scale = 0.5;
  EXPECT_NEAR(meanRgb(s).y(), 0.1, 0.003);
  s.rgb.light_scale = 1;
  s.rgb.exposure = 2;
  EXPECT_NEAR(meanRgb(s).y(), 0.4, 0.005);
  s.rgb.exposure = 1;
  s.rgb.illuminant_K = 3000;
  const Eigen::Vector3d warm = meanRgb(s);
  EXPECT_NEAR(warm.x() / warm.z(), 6.15, 0.2);
}

namespace {
double renderCentre(const RenderScene& scene, const RenderCamera& cam, const ImagingParams& imaging) {
  MeshRenderer r(sharedContext());
  RenderOutput out;
  r.render(scene, cam, imaging, out);
  return decodeSrgb(out.rgba[4 * (24 * 64 + 32)] / 255.0);
}
}  // namespace

// The glare lobe off the mirror direction, against Blinn-Phong with the shader's exponents.
TEST(CameraRgb, BroadGlareLobeOffAxis) {
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(64, 48);
  ImagingParams imaging;
  imaging.glare = 4.0f;
  const double a = 70 * M_PI / 180, albedo = 0.5, specular = 0.5, shininess = 32, I = 0.5, ambient = 0.15;
  RenderScene scene;
  scene.ambient = Eigen::Vector3f::Constant(static_cast<float>(ambient));
  Light l;
  l.vector_W = Eigen::Vector3d(std::sin(a), 0, std::cos(a));
  l.intensity = static_cast<float>(I);
  scene.lights = {l};
  RenderMesh m = square(1, 0.6, 1.0, static_cast<float>(albedo));
  m.specular = static_cast<float>(specular);
  m.shininess = static_cast<float>(shininess);
  scene.meshes.push_back(m);
  const double ndl = std::cos(a), ndh = std::cos(a / 2), broad = std::pow(ndh, shininess / 16);
  const double expected = ambient * albedo + I * ndl * (albedo * (1 - specular) + specular * (std::pow(broad, 16) + 4.0 * broad));
  const double got = renderCentre(scene, cam, imaging);
  std::printf("off-axis glare: rendered %.4f, Blinn-Phong %.4f\n", got, expected);
  EXPECT_NEAR(got, expected, 0.006);
}

// A posed camera and a point light placed relative to it render as with the identity pose.
TEST(CameraRgb, LightsFollowTheCameraPose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, 0.1, -0.2);
  RenderCamera cam;
  cam.intrinsics = d435iIntrinsics(64, 48);
  cam.X_WC = T;
  RenderScene scene;
  scene.ambient = Eigen::Vector3f::Constant(0.15f);
  Light lamp;
  lamp.kind = Light::Kind::Point;
  lamp.vector_W = T * Eigen::Vector3d(0.3, 0, 0);
  lamp.intensity = 0.3f;
  scene.lights = {lamp};
  RenderMesh m = square(1, 0.6, 1.0, 0.5f);
  m.X_WM = T * m.X_WM;
  scene.meshes.push_back(m);
  const double d2 = 0.3 * 0.3 + 0.6 * 0.6, ndl = 0.6 / std::sqrt(d2);
  const double expected = 0.15 * 0.5 + 0.3 / d2 * ndl * 0.5;
  const double got = renderCentre(scene, cam, ImagingParams{});
  std::printf("posed camera, point light: rendered %.4f, expected %.4f\n", got, expected);
  EXPECT_NEAR(got, expected, 0.006);
}

// Read and shot noise each follow their own setting, within 5 % (with the 1/12 of rounding).
TEST(CameraRgb, ReadAndShotNoiseEachFollowTheirSetting) {
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.6, 2.0, 0.5f));
  const auto sdRed = [&](double read, double shot) {
    CameraSettings s;
    s.rgb.read_noise = read;
    s.rgb.shot_noise = shot;
    RgbdCamera cam(s, sharedContext());
    Rng rng(33);
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    double n = 0, sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < f.rgb.size(); i += 3) n += 1, sum += f.rgb[i], sum2 += double(f.rgb[i]) * f.rgb[i];
    const double mean = sum / n;
    return std::sqrt(sum2 / n - mean * mean);
  };
  const double L = 0.575, slope = (1.055 / 2.4) * std::pow(L, -7.0 / 12.0) * 255.0;
  const double read_only = std::sqrt(std::pow(0.01 * slope, 2) + 1.0 / 12), shot_only = std::sqrt(0.0004 * L * slope * slope + 1.0 / 12);
  const double got_read = sdRed(0.01, 0), got_shot = sdRed(0, 0.0004);
  std::printf("read only: sd %.3f (model %.3f); shot only: sd %.3f (model %.3f)\n", got_read, read_only, got_shot, shot_only);
  EXPECT_NEAR(got_read, read_only, 0.05 * read_only);
  EXPECT_NEAR(got_shot, shot_only, 0.05 * shot_only);
}
