// The emulated D435i depth: the noise model on a plane, invalid pixels (left band, occlusion edges,
// dark and specular surfaces, range), and determinism under a seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "sensors/rgbd_camera.h"
#include "camera_test_scenes.h"

using namespace twin;
using namespace twin::sensors;
using namespace twin::sensors::test;

namespace {
// The valid pixels of a depth image: how many, their mean and their sd (mm).
struct DepthStats {
  double valid = 0, mean_mm = 0, sd_mm = 0;
};
DepthStats depthStats(const std::vector<std::uint16_t>& depth_mm) {
  double n = 0, sum = 0, sum2 = 0;
  for (std::uint16_t d : depth_mm)
    if (d) {
      n += 1;
      sum += d;
      sum2 += static_cast<double>(d) * d;
    }
  const double mean = n > 0 ? sum / n : 0;
  return {n, mean, n > 0 ? std::sqrt(sum2 / n - mean * mean) : 0};
}
}  // namespace

TEST(CameraDepth, PlaneAtHalfMetreMatchesTheNoiseModel) {
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.5, 2.0, 0.5f));
  Rng rng(1);
  const CameraFrameMsg f = cam.capture(scene, 1000, rng);
  EXPECT_EQ(f.capture_us, 1000);
  ASSERT_EQ(f.depth_mm.size(), 640u * 480u);
  const DepthStats st = depthStats(f.depth_mm);
  const double n = st.valid, mean = st.mean_mm, sd = st.sd_mm;
  ASSERT_GT(n, 0.9 * 640 * 480);
  const double rms_mm = depthNoiseRms_m(0.5, s) * 1000;
  EXPECT_NEAR(rms_mm, 0.99, 0.01);  // 0.5^2 * 0.08 / (404.6 px * 0.05 m), the 640 x 480 mode
  std::printf("plane at 0.5 m: mean %.3f mm, sd %.3f mm, model RMS %.3f mm, %.0f valid\n", mean, sd, rms_mm, n);
  EXPECT_NEAR(mean, 500.0, 1.0);
  // Rounded half up, the mean is unbiased (truncation would give 499.5); sampling error 0.002 mm.
  EXPECT_NEAR(mean, 500.0, 0.05);
  // The image holds whole millimetres, whose rounding adds 1/12 mm^2 to the model's variance; 3 %
  // is ten times the sd's sampling error over 288,000 pixels and a quarter of what s = 0.07 would move.
  const double quantised_mm = std::sqrt(rms_mm * rms_mm + 1.0 / 12);
  EXPECT_NEAR(sd, quantised_mm, 0.03 * quantised_mm);
}

// The D435i's depth RMS grows as Z^2 (RMS = Z^2 s / (f B)): the same plane at 0.4 m and at 1.0 m,
// whose sd must follow the model at each distance and their ratio (1.0 / 0.4)^2 = 6.25. A noise of
// the right size at one distance but not growing with it fails here.
TEST(CameraDepth, NoiseGrowsAsTheSquareOfTheDistance) {
  CameraSettings s;
  RgbdCamera cam(s, sharedContext());
  const auto planeSd = [&](double z_m) {
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(square(1, z_m, 3.0, 0.5f));
    Rng rng(2);
    const DepthStats st = depthStats(cam.capture(scene, 1000, rng).depth_mm);
    EXPECT_GT(st.valid, 0.8 * 640 * 480) << "plane at " << z_m << " m";
    EXPECT_NEAR(st.mean_mm, 1000 * z_m, 2.0) << "plane at " << z_m << " m";
    return st.sd_mm;
  };
  const double near_sd = planeSd(0.4), far_sd = planeSd(1.0);
  const double near_rms = depthNoiseRms_m(0.4, s) * 1000, far_rms = depthNoiseRms_m(1.0, s) * 1000;
  std::printf("depth sd: %.3f mm at 0.4 m (model %.3f), %.3f mm at 1.0 m (model %.3f), ratio %.3f\n", near_sd, near_rms,
              far_sd, far_rms, far_sd / near_sd);
  EXPECT_NEAR(far_rms / near_rms, 6.25, 1e-9);
  // The image holds whole millimetres: rounding adds a variance of 1/12 mm^2 to the model's
  // (0.633 -> 0.696 mm at 0.4 m, 3.955 -> 3.966 mm at 1.0 m), so the ratio of the sds is 5.70
  // rather than 6.25.
  const double near_q = std::sqrt(near_rms * near_rms + 1.0 / 12), far_q = std::sqrt(far_rms * far_rms + 1.0 / 12);
  EXPECT_NEAR(near_sd, near_q, 0.03 * near_q);
  EXPECT_NEAR(far_sd, far_q, 0.03 * far_q);
  EXPECT_NEAR(far_sd / near_sd, far_q / near_q, 0.05 * far_q / near_q);
}

// The right imager, 50 mm to the right, does not see the leftmost f*B/Z columns of the image: 40.5 px
// at 0.5 m with the mode's 404.6 px, 60 px with a calibrated fx of 600 px (disparities are counted
// in the output's pixels, so the band follows the image's fx).
TEST(CameraDepth, MidGreyPlaneHasNoInvalidPixelsBeyondTheLeftBand) {
  CameraSettings s;
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.5, 2.0, 0.5f));
  Rng rng(2);
  for (const double fx : {s.intrinsics.fx, 600.0}) {
    s.intrinsics.fx = s.intrinsics.fy = fx;
    EXPECT_EQ(stereoFocalPx(s), fx);
    RgbdCamera cam(s, sharedContext());
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    const double band_px = fx * s.depth.baseline_m / 0.5;
    int invalid_outside = 0, valid_inside = 0;
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const bool invalid = f.depth_mm[static_cast<std::size_t>(v) * 640 + u] == 0;
        if (u >= band_px + 1 && invalid) ++invalid_outside;
        if (u <= band_px - 1 && !invalid) ++valid_inside;
      }
    EXPECT_EQ(invalid_outside, 0) << "fx " << fx;
    EXPECT_EQ(valid_inside, 0) << "fx " << fx;
    // The noise too: RMS = Z^2 s / (f B) with the image's f (1.03 and 0.73 mm with the rounding).
    const double rms_mm = 0.25 * 0.08 / (fx * 0.05) * 1000, with_rounding = std::sqrt(rms_mm * rms_mm + 1.0 / 12);
    EXPECT_NEAR(depthStats(f.depth_mm).sd_mm, with_rounding, 0.05 * with_rounding) << "fx " << fx;
  }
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
  // Band left of the occluder: f*B*(1/0.4 - 1/0.8) = 25.3 px.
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
  EXPECT_NEAR(minRange_m(s), 404.6 * 0.05 / 126, 0.001);  // 0.1606 m
  // Planes inside and outside each limit by 6 noise RMS or more (16 mm at 2 m): all pixels valid,
  // or none. The limits apply to the depth as measured, noise included (below).
  for (double z : {0.15, 0.17, 1.9, 2.1}) {
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(square(1, z, 10.0, 0.5f));
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    const bool inside = z > 0.1606 && z < 2.0;
    EXPECT_EQ(std::count(f.depth_mm.begin(), f.depth_mm.end(), 0), inside ? 0 : 640 * 480) << "plane at " << z << " m";
  }
}

// Where the noise is coarse (subpixel 1 on a 1 mm baseline: 9 mm RMS at 6 cm) no valid pixel
// reads below the minimum range: until 2026-12-25 the range was checked on the true depth and the
// noisy value clamped to 1 mm, so a plane at 6 cm gave thousands of valid 1 mm readings.
TEST(CameraDepth, NoValidDepthBelowTheMinimumRangeAsMeasured) {
  CameraSettings s;
  s.depth.stereo_occlusion = false;
  s.depth.subpixel = 1.0;
  s.depth.baseline_m = 0.001;
  s.depth.min_range_m = 0.05;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.06, 1.0, 0.5f));
  Rng rng(6);
  const CameraFrameMsg f = cam.capture(scene, 0, rng);
  int valid = 0, below = 0;
  for (const std::uint16_t mm : f.depth_mm) valid += mm != 0, below += mm != 0 && mm < 50;
  EXPECT_GT(valid, 100'000) << "the plane above the minimum range";
  EXPECT_LT(valid, 640 * 480) << "some readings fall below it";
  EXPECT_EQ(below, 0);
}

// A wide edge band takes the far side of real steps only: on a tilted plane alone (no step) it
// changes nothing. Until 2026-12-25 each pixel was compared with the one a band away, so the
// plane's own slope over 16 px (7 % at 60 deg) counted as a step and emptied it.
TEST(CameraDepth, AWideEdgeBandLeavesATiltedPlaneAlone) {
  RenderScene scene = frontLitScene();
  RenderMesh m = square(1, 0.6, 0.3, 0.5f);
  m.X_WM.linear() = Eigen::AngleAxisd(60 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.meshes.push_back(m);
  std::vector<std::uint16_t> depth[2];
  for (const int band : {1, 16}) {
    CameraSettings s;
    s.depth.stereo_occlusion = false;
    s.depth.edge_band_px = band;
    RgbdCamera cam(s, sharedContext());
    Rng rng(7);
    depth[band == 16] = cam.capture(scene, 0, rng).depth_mm;
  }
  EXPECT_GT(std::count_if(depth[0].begin(), depth[0].end(), [](std::uint16_t v) { return v != 0; }), 20'000);
  EXPECT_EQ(depth[0], depth[1]);
}

// The weak-return dropout is a ramp, not a threshold: a grey plane whose IR return lies between
// dark_return_lo and dark_return_hi loses the fraction (hi - return) / (hi - lo) of its pixels, at
// random. Measured in the image's centre, where the plane faces the camera (|cos i| > 0.99).
TEST(CameraDepth, WeakReturnLosesTheRampsFractionOfPixels) {
  CameraSettings s;
  s.depth.stereo_occlusion = false;
  RgbdCamera cam(s, sharedContext());
  Rng rng(9);
  for (const float albedo : {0.045f, 0.055f, 0.07f}) {
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(square(1, 0.5, 2.0, albedo));
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    int lost = 0, n = 0;
    for (int v = 200; v < 280; ++v)
      for (int u = 280; u < 360; ++u, ++n) lost += f.depth_mm[static_cast<std::size_t>(v) * 640 + u] == 0;
    const double ret = std::round(albedo * 255) / 255;  // albedo and cos i are stored as bytes
    const double expected = (s.depth.dark_return_hi - ret) / (s.depth.dark_return_hi - s.depth.dark_return_lo);
    std::printf("albedo %.3f: lost %.3f of the centre's pixels (ramp %.3f)\n", albedo, lost / double(n), expected);
    EXPECT_NEAR(lost / double(n), expected, 0.04) << "albedo " << albedo;  // 6400 pixels: sd of the fraction < 0.007
  }
}

// The specular rule alone: a bright glossy plane (IR return 1.0 * (1 - 0.6) = 0.4, far above the
// dark ramp) loses its depth where the view meets it within 12 deg of its normal, keeps it between
// 12 and 70 deg, and keeps it everywhere once its specular weight is below the threshold.
TEST(CameraDepth, SpecularRuleRemovesTheMirrorSpotOnly) {
  CameraSettings s;
  s.depth.stereo_occlusion = false;
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(square(1, 0.5, 2.0, 1.0f));
  scene.meshes[0].specular = 0.6f;
  const double f_px = stereoFocalPx(s);
  const auto count = [&](const CameraFrameMsg& f, double lo_deg, double hi_deg) {
    int valid = 0, n = 0;  // over the pixels whose view ray meets the plane at lo..hi deg
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const double deg = std::atan(std::hypot(u - 319.5, v - 239.5) / f_px) * 180 / M_PI;
        if (deg < lo_deg || deg > hi_deg) continue;
        ++n;
        valid += f.depth_mm[static_cast<std::size_t>(v) * 640 + u] != 0;
      }
    return std::make_pair(valid, n);
  };
  RgbdCamera glossy(s, sharedContext());
  Rng rng(10);
  const CameraFrameMsg f = glossy.capture(scene, 0, rng);
  const auto spot = count(f, 0, 11.5), ring = count(f, 12.5, 40);
  ASSERT_GT(spot.second, 1000);
  EXPECT_EQ(spot.first, 0);
  EXPECT_EQ(ring.first, ring.second);
  s.depth.specular_threshold = 0.7;  // the plane's 0.6 is below it now
  RgbdCamera tolerant(s, sharedContext());
  const CameraFrameMsg g = tolerant.capture(scene, 0, rng);
  EXPECT_EQ(std::count(g.depth_mm.begin(), g.depth_mm.end(), 0), 0);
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

// The rules below each survived a deliberate mutation (a constant changed by 20 %, a factor
// dropped) against the earlier tests, which checked them only through the model's own parameter
// and pixel functions or with tolerances wider than the change; these pin each one to its setting.
namespace {
// Lost fraction over hit pixels, and the dark-ramp prediction from the render's own material bytes.
struct RampCheck {
  double lost = 0, predicted = 0, n = 0;
};
RampCheck rampCheck(const CameraFrameMsg& f, const RenderOutput& gt, const CameraSettings& s) {
  RampCheck c;
  const double lo = s.depth.dark_return_lo, hi = s.depth.dark_return_hi;
  for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
    if (gt.depth_m[i] <= 0) continue;
    const std::uint8_t* m = &gt.material[4 * i];
    const double ret = m[0] / 255.0 * (1 - m[1] / 255.0) * (m[2] / 255.0);
    c.predicted += std::clamp((hi - ret) / (hi - lo), 0.0, 1.0);
    c.lost += f.depth_mm[i] == 0;
    c.n += 1;
  }
  c.lost /= c.n;
  c.predicted /= c.n;
  return c;
}

// The ramp check of one mesh before the front-lit backdrop, stereo occlusion off.
RampCheck rampOfMesh(CameraSettings s, const RenderMesh& mesh, std::uint64_t seed) {
  s.depth.stereo_occlusion = false;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  scene.meshes.push_back(mesh);
  Rng rng(seed);
  const CameraFrameMsg f = cam.capture(scene, 0, rng);
  return rampCheck(f, cam.groundTruth(), s);
}
}  // namespace

// A step just above edge_discontinuity (0.03) loses the far row beside it, one just below none.
TEST(CameraDepth, EdgeDiscontinuityThreshold) {
  for (const double rel : {0.034, 0.026}) {
    CameraSettings s;
    s.depth.stereo_occlusion = false;
    RgbdCamera cam(s, sharedContext());
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(square(1, 1.0, 3.0, 0.5f));
    scene.meshes.push_back(square(2, 1.0 * (1 - rel), 2.0, 0.5f, 0, 2.0));  // lower half of the image, nearer
    Rng rng(21);
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    const auto& z = cam.groundTruth().depth_m;
    int adj = 0, adj_lost = 0, other_lost = 0;
    for (int v = 1; v < 479; ++v)
      for (int u = 0; u < 640; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * 640 + u;
        const bool far = z[i] > 0.999f;
        const bool next_to_near = z[i + 640] < 0.99f;
        if (far && next_to_near) { ++adj; adj_lost += f.depth_mm[i] == 0; }
        else other_lost += f.depth_mm[i] == 0;
      }
    std::printf("edge rel %.3f: %d of %d far pixels beside the step lost, %d others\n", rel, adj_lost, adj, other_lost);
    ASSERT_GT(adj, 600);
    EXPECT_EQ(adj_lost, rel > s.depth.edge_discontinuity ? adj : 0) << rel;
    EXPECT_EQ(other_lost, 0) << rel;
  }
}

// The weak-return ramp between dark_return_lo and _hi, as configured, not as the defaults.
TEST(CameraDepth, DarkRampFollowsConfiguredLoAndHi) {
  CameraSettings s;
  s.depth.dark_return_lo = 0.10;
  s.depth.dark_return_hi = 0.20;
  const RampCheck c = rampOfMesh(s, square(1, 0.5, 2.0, 0.15f), 22);
  std::printf("lo/hi 0.1/0.2: lost %.3f, ramp %.3f\n", c.lost, c.predicted);
  ASSERT_GT(c.predicted, 0.3);
  EXPECT_NEAR(c.lost, c.predicted, 0.02);
}

// The IR return is albedo x (1 - specular) x cos(incidence): each factor counts.
TEST(CameraDepth, WeakReturnIncludesTheSpecularFactor) {
  RenderMesh m = square(1, 0.5, 2.0, 0.1f);
  m.specular = 0.4f;  // below the specular rule's threshold
  const RampCheck c = rampOfMesh(CameraSettings{}, m, 23);
  std::printf("albedo 0.1, specular 0.4: lost %.3f, ramp %.3f\n", c.lost, c.predicted);
  ASSERT_GT(c.predicted, 0.25);
  EXPECT_NEAR(c.lost, c.predicted, 0.02);
}

TEST(CameraDepth, WeakReturnIncludesTheIncidence) {
  RenderMesh m = square(1, 0.6, 0.3, 0.12f);
  m.X_WM.linear() = Eigen::AngleAxisd(60 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const RampCheck c = rampOfMesh(CameraSettings{}, m, 24);
  std::printf("tilted dark plane: %.0f px, lost %.3f, ramp %.3f\n", c.n, c.lost, c.predicted);
  ASSERT_GT(c.predicted, 0.2);
  EXPECT_NEAR(c.lost, c.predicted, 0.02);
}

// A glossy surface loses depth beyond specular_grazing_deg (70) and keeps it below.
TEST(CameraDepth, GrazingSpecularLosesDepth) {
  CameraSettings s;
  s.depth.stereo_occlusion = false;
  RgbdCamera cam(s, sharedContext());
  RenderScene scene = frontLitScene();
  RenderMesh m = square(1, 0.8, 0.3, 1.0f);
  m.specular = 0.6f;
  m.X_WM.linear() = Eigen::AngleAxisd(72 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.meshes.push_back(m);
  Rng rng(25);
  const CameraFrameMsg f = cam.capture(scene, 0, rng);
  const auto& gt = cam.groundTruth();
  int beyond = 0, beyond_valid = 0, inside = 0, inside_lost = 0;
  for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
    if (gt.depth_m[i] <= 0) continue;
    const double deg = std::acos(gt.material[4 * i + 2] / 255.0) * 180 / M_PI;
    if (deg > 71 && deg < 77) { ++beyond; beyond_valid += f.depth_mm[i] != 0; }
    if (deg > 50 && deg < 69) { ++inside; inside_lost += f.depth_mm[i] == 0; }
  }
  std::printf("grazing: %d/%d valid beyond 71 deg, %d/%d lost at 50-69 deg\n", beyond_valid, beyond, inside_lost, inside);
  ASSERT_GT(beyond, 1000);
  ASSERT_GT(inside, 1000);
  EXPECT_EQ(beyond_valid, 0);
  EXPECT_EQ(inside_lost, 0);
}

// specular_threshold is inclusive and taken from the settings.
TEST(CameraDepth, SpecularThresholdIsInclusiveAndWhereConfigured) {
  const auto centreValid = [](double threshold, float specular) {
    CameraSettings s;
    s.depth.stereo_occlusion = false;
    s.depth.specular_threshold = threshold;
    RgbdCamera cam(s, sharedContext());
    RenderScene scene = frontLitScene();
    scene.meshes.push_back(square(1, 0.6, 2.0, 1.0f));
    scene.meshes[0].specular = specular;
    Rng rng(26);
    const CameraFrameMsg f = cam.capture(scene, 0, rng);
    int valid = 0;
    for (int v = 230; v < 250; ++v)
      for (int u = 310; u < 330; ++u) valid += f.depth_mm[static_cast<std::size_t>(v) * 640 + u] != 0;
    return valid;
  };
  EXPECT_EQ(centreValid(0.6, 0.6f), 0);    // specular == threshold: can saturate
  EXPECT_EQ(centreValid(0.5, 0.55f), 0);   // just above the default threshold
  EXPECT_EQ(centreValid(0.6, 0.55f), 400); // just below a raised one
}
