// Each documented degradation of the GelSight pad changes the signals as gelsight_model.h says.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "sensors/gelsight_model.h"

using namespace twin;

namespace {

TactileContactInput sphere(double R, double d) {
  return makeHeightFieldMesh(
      [=](double x, double y) {
        const double r2 = x * x + y * y;
        return r2 < R * R ? (R - d) - std::sqrt(R * R - r2) : R;
      },
      -7, 7, -7, 7, 141, 141);
}

GelSightParams withDegradation(const TactileDegradation& d) {
  GelSightParams p;
  p.degradation = d;
  return p;
}

double meanDn(const TactileMsg& m, int c) {
  double s = 0;
  for (std::size_t i = c; i < m.rgb.size(); i += 3) s += m.rgb[i];
  return s / (m.rgb.size() / 3);
}

// Mean over the field of sum_c |I - I_ref| between two frames of the same contact.
double contactContrast(const TactileMsg& m, const TactileMsg& none) {
  double s = 0;
  for (std::size_t i = 0; i < m.rgb.size(); ++i) s += std::abs(int(m.rgb[i]) - int(none.rgb[i]));
  return s / (m.rgb.size() / 3);
}

}  // namespace

TEST(GelSightDegradation, HealthyPadReference) {
  GelSightModel pad(GelSightParams{}, Rng(1));
  const TactileMsg m = pad.sense(0, sphere(10, 0.6));
  EXPECT_TRUE(m.in_contact);
  EXPECT_NEAR(m.max_indentation_mm, 0.6, 0.08);
}

TEST(GelSightDegradation, LedDimmingScalesImageButGainCompensationKeepsDepth) {
  GelSightModel healthy(GelSightParams{}, Rng(2));
  TactileDegradation d;
  d.led_intensity = Eigen::Vector3d(0.4, 0.4, 0.4);
  GelSightModel dim(withDegradation(d), Rng(2));
  const TactileMsg h0 = healthy.sense(0, {}), d0 = dim.sense(0, {});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(meanDn(d0, c) / meanDn(h0, c), 0.4, 0.01);
  EXPECT_FALSE(d0.in_contact);  // the pipeline's gain estimate absorbs the dimming
  EXPECT_NEAR(dim.diagnostics().gain.x(), 0.4, 0.01);
  const TactileMsg h1 = healthy.sense(33'000, sphere(10, 0.6)), d1 = dim.sense(33'000, sphere(10, 0.6));
  // Contact contrast in DN drops with the light; the depth estimate stays unbiased, only noisier.
  const double ratio = contactContrast(d1, d0) / contactContrast(h1, h0);
  std::printf("dimmed: contrast ratio %.2f, depth %.3f vs %.3f, area %.2f vs %.2f\n", ratio, d1.max_indentation_mm,
              h1.max_indentation_mm, d1.contact_area_mm2, h1.contact_area_mm2);
  EXPECT_LT(ratio, 0.75);
  EXPECT_TRUE(d1.in_contact);
  EXPECT_NEAR(d1.max_indentation_mm, h1.max_indentation_mm, 0.1);
  EXPECT_LT(d1.contact_area_mm2, h1.contact_area_mm2);  // the rim falls below the DN threshold
}

// LEDs bright enough to saturate the camera (the documented range reaches 2x): the pad at rest
// still reads no contact, because the gain is estimated from the pixels that did not saturate and
// the background it is compared with saturates where the frame does; a press is still seen.
TEST(GelSightDegradation, LedsThatSaturateTheCameraGiveNoFalseContact) {
  GelSightModel healthy(GelSightParams{}, Rng(2));
  const TactileMsg h1 = healthy.sense(33'000, sphere(10, 0.6));
  for (double led : {1.5, 2.0}) {
    TactileDegradation d;
    d.led_intensity = Eigen::Vector3d(led, led, led);
    GelSightModel bright(withDegradation(d), Rng(2));
    const TactileMsg b0 = bright.sense(0, {});
    int saturated = 0;
    for (std::uint8_t v : b0.rgb) saturated += v == 255;
    EXPECT_GT(saturated, static_cast<int>(b0.rgb.size() / 20)) << led;  // the case this test is about
    for (int k = 1; k <= 3; ++k) EXPECT_FALSE(bright.sense(33'000 * k, {}).in_contact) << led << " frame " << k;
    const TactileMsg b1 = bright.sense(4 * 33'000, sphere(10, 0.6));
    std::printf("LEDs %.1fx: %d of %zu values saturated; press area %.2f vs %.2f mm2, depth %.3f vs %.3f mm\n", led,
                saturated, b0.rgb.size(), b1.contact_area_mm2, h1.contact_area_mm2, b1.max_indentation_mm,
                h1.max_indentation_mm);
    EXPECT_LT(b1.contact_area_mm2, 1.5 * h1.contact_area_mm2) << led;
    // At 1.5x a third of the values saturate and the press is still found; at 2x nearly all do,
    // and the image has little left to show it with (docs/sensors.md, "Degradation").
    if (led == 1.5) {
      EXPECT_TRUE(b1.in_contact);
      EXPECT_GT(b1.contact_area_mm2, 0.5 * h1.contact_area_mm2);
    }
  }
}

// One LED channel dimmed: down to a tenth of its light the pipeline still inverts the shading (the
// depth within 0.1 mm of the healthy pad's); below min_channel_gain (0.08) the channel is noise, and
// the pipeline says it has no depth (until 2026-12-25 a dark red LED read 36 N and 6.9 mm in the
// grasp, on a 4 mm gel), while the contact is still seen.
TEST(GelSightDegradation, ADeadLedChannelLeavesContactButNoDepth) {
  GelSightModel healthy(GelSightParams{}, Rng(2));
  const TactileMsg h = healthy.sense(0, sphere(10, 0.6));
  ASSERT_TRUE(h.depth_valid);
  for (const double red : {0.2, 0.1, 0.05, 0.0}) {
    TactileDegradation d;
    d.led_intensity = Eigen::Vector3d(red, 1, 1);
    GelSightModel pad(withDegradation(d), Rng(2));
    EXPECT_FALSE(pad.sense(0, {}).in_contact) << red;
    const TactileMsg m = pad.sense(33'000, sphere(10, 0.6));
    std::printf("red LED at %.2f: gain %.3f, in contact %d, depth valid %d, depth %.3f mm (healthy %.3f), area %.1f mm2 "
                "(%.1f)\n", red, pad.diagnostics().gain.x(), m.in_contact, m.depth_valid, m.max_indentation_mm,
                h.max_indentation_mm, m.contact_area_mm2, h.contact_area_mm2);
    EXPECT_TRUE(m.in_contact) << red;
    EXPECT_NEAR(m.contact_area_mm2, h.contact_area_mm2, 0.25 * h.contact_area_mm2) << red;
    if (red >= 0.1) {
      EXPECT_TRUE(m.depth_valid) << red;
      EXPECT_NEAR(m.max_indentation_mm, h.max_indentation_mm, 0.1) << red;
    } else {
      EXPECT_FALSE(m.depth_valid) << red;
      EXPECT_EQ(m.max_indentation_mm, 0.0) << red;
      EXPECT_EQ(m.normal_force_estimate_N, 0.0) << red;
    }
  }
}

TEST(GelSightDegradation, GelWearLowersSensitivityAndForce) {
  GelSightModel healthy(GelSightParams{}, Rng(3));
  TactileDegradation d;
  d.gel_sensitivity = 0.6;
  GelSightModel worn(withDegradation(d), Rng(3));
  const TactileMsg h = healthy.sense(0, sphere(10, 0.8)), w = worn.sense(0, sphere(10, 0.8));
  std::printf("worn: force %.3f vs %.3f N, depth %.3f vs %.3f\n", w.normal_force_estimate_N, h.normal_force_estimate_N,
              w.max_indentation_mm, h.max_indentation_mm);
  // att - 1 ~ 2 d / r0 scales by the sensitivity, so the reconstructed depth does too (about).
  EXPECT_NEAR(w.max_indentation_mm / h.max_indentation_mm, 0.6, 0.1);
  EXPECT_LT(w.normal_force_estimate_N, 0.75 * h.normal_force_estimate_N);
  EXPECT_FALSE(worn.sense(33'000, {}).in_contact);
}

TEST(GelSightDegradation, WornPatchesReduceContrastLocallyAndAreSeeded) {
  TactileDegradation d;
  d.worn_patches = 3;
  d.worn_patch_radius_mm = 3.0;
  d.worn_patch_sensitivity = 0.1;
  GelSightModel a(withDegradation(d), Rng(4)), b(withDegradation(d), Rng(4)), healthy(GelSightParams{}, Rng(4));
  // A broad press covering the field's centre: the worn pad shows less of it.
  const auto c = sphere(30, 0.5);
  const TactileMsg ma = a.sense(0, c), mb = b.sense(0, c), mh = healthy.sense(0, c);
  EXPECT_EQ(ma.rgb, mb.rgb);
  std::printf("patches: integral %.3f vs healthy %.3f mm3\n", a.diagnostics().indentation_integral_mm3,
              healthy.diagnostics().indentation_integral_mm3);
  EXPECT_LT(a.diagnostics().indentation_integral_mm3, 0.97 * healthy.diagnostics().indentation_integral_mm3);
  // Locally: of the pressed pixels, those under a patch change and the others keep the healthy
  // pad's values exactly (same seed, same noise); three 3 mm patches cover at most 28 % of the
  // 20.3 x 15.2 mm field. Another seed wears other places.
  GelSightModel other_seed(withDegradation(d), Rng(5)), healthy5(GelSightParams{}, Rng(5));
  const TactileMsg mo = other_seed.sense(0, c), mh5 = healthy5.sense(0, c);
  const auto changed = [](const TactileMsg& worn, const TactileMsg& ok) {
    std::vector<char> out(worn.rgb.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = worn.rgb[3 * i] != ok.rgb[3 * i] || worn.rgb[3 * i + 1] != ok.rgb[3 * i + 1] || worn.rgb[3 * i + 2] != ok.rgb[3 * i + 2];
    return out;
  };
  const std::vector<char> worn4 = changed(ma, mh), worn5 = changed(mo, mh5);
  int pressed = 0, pressed_changed = 0, all_changed = 0, differ = 0;
  for (std::size_t i = 0; i < worn4.size(); ++i) {
    all_changed += worn4[i];
    differ += worn4[i] != worn5[i];
    if (healthy.truth().gel_depth_mm[i] > 0.05f) ++pressed, pressed_changed += worn4[i];
  }
  std::printf("patches: %d of %d pressed pixels changed, %d of %zu in all; seeds 4 and 5 differ on %d\n", pressed_changed,
              pressed, all_changed, worn4.size(), differ);
  EXPECT_GT(pressed_changed, pressed / 10);
  EXPECT_LT(pressed_changed, pressed * 9 / 10);
  EXPECT_LT(all_changed, static_cast<int>(0.28 * worn4.size()));
  EXPECT_GT(differ, all_changed / 4);
}

TEST(GelSightDegradation, BlurSoftensMarkersAndEdges) {
  TactileDegradation d;
  d.blur_sigma_px = 3.0;
  GelSightParams quiet;
  quiet.optics.noise_sigma_dn = 0;
  GelSightParams quiet_blur = quiet;
  quiet_blur.degradation = d;
  GelSightModel sharp(quiet, Rng(5)), blurred(quiet_blur, Rng(5));
  const TactileMsg s = sharp.sense(0, {}), b = blurred.sense(0, {});
  auto darkest = [](const TactileMsg& m) {
    int lo = 765;
    for (std::size_t i = 0; i < m.rgb.size(); i += 3) lo = std::min(lo, m.rgb[i] + m.rgb[i + 1] + m.rgb[i + 2]);
    return lo;
  };
  auto gradient = [](const TactileMsg& m) {
    double g = 0;
    for (std::size_t i = 3; i < m.rgb.size(); ++i) g += std::abs(int(m.rgb[i]) - int(m.rgb[i - 3]));
    return g;
  };
  std::printf("blur: darkest %d vs %d, gradient %.0f vs %.0f\n", darkest(b), darkest(s), gradient(b), gradient(s));
  EXPECT_GT(darkest(b), darkest(s) + 30);  // marker centres wash out
  EXPECT_LT(gradient(b), 0.85 * gradient(s));
  EXPECT_EQ(blurred.diagnostics().markers_lost, 0);  // still trackable at 3 px, at rest
}

// With the sensor's noise, a sheared press through a gel blurred by 1 px (the degraded-sensors
// scenario's) reads as the sharp pad does: no false contact at rest, the markers in the contact
// tracked, the 0.2 mm shear read. From 1.5 px on the dots' blurred rims, lighter than the
// pipeline's marker threshold (dark_ratio), differ from its marker-free background by more than
// the contact threshold and are read as contact: a pad at rest reports 32 mm^2 at 1.5 px and
// 73 mm^2 at 3 px, and a press's mean shear is diluted by the markers outside it (0.03-0.05 mm for
// 0.2). A known limit of this pipeline, documented in docs/sensors.md; this test says so until it
// is lifted.
// Blur spreads the dots beyond the blocks the pipeline sets aside for them; it reads them as
// contact no more, since there a block must also differ from the blurred reference frame (until
// 2026-12-25, from 1.5 px the pad at rest read contact: 73 mm^2 at 3 px).
TEST(GelSightDegradation, BlurKeepsThePadAtRestFreeOfContactAndThePressFound) {
  TactileContactInput press = sphere(10, 0.6);
  press.shear_G_mm.assign(press.vertices_G_mm.size(), Eigen::Vector2f(0.2f, 0.0f));
  const auto run = [&](double blur_px) {
    TactileDegradation d;
    d.blur_sigma_px = blur_px;
    GelSightModel idle(withDegradation(d), Rng(6)), pressed(withDegradation(d), Rng(6));
    const TactileMsg rest = idle.sense(0, {}), m = pressed.sense(33'000, press);
    std::printf("blur %.1f px: at rest in_contact %d, %.1f mm^2; pressed %.1f mm^2, shear %.3f mm, %d markers in contact, "
                "%d lost\n",
                blur_px, rest.in_contact ? 1 : 0, rest.contact_area_mm2, m.contact_area_mm2, m.mean_shear_mm.x(),
                pressed.diagnostics().markers_in_contact, pressed.diagnostics().markers_lost);
    return std::make_pair(rest, std::make_pair(m, pressed.diagnostics()));
  };
  const auto sharp = run(0.0), one = run(1.0);
  EXPECT_FALSE(one.first.in_contact);
  EXPECT_NEAR(one.second.first.contact_area_mm2, sharp.second.first.contact_area_mm2, 0.05 * sharp.second.first.contact_area_mm2);
  EXPECT_NEAR(one.second.first.mean_shear_mm.x(), 0.2, 0.02);
  EXPECT_GE(one.second.second.markers_in_contact, 6);
  EXPECT_EQ(one.second.second.markers_lost, 0);
  // Wider blur: never contact at rest; the press found, its area grown by what the blur smears.
  for (const double blur : {3.0, 6.0, 10.0}) {
    const auto b = run(blur);
    EXPECT_FALSE(b.first.in_contact) << blur;
    EXPECT_EQ(b.first.contact_area_mm2, 0.0) << blur;
    EXPECT_TRUE(b.second.first.in_contact) << blur;
    EXPECT_GT(b.second.first.contact_area_mm2, 0.8 * sharp.second.first.contact_area_mm2) << blur;
    EXPECT_LT(b.second.first.contact_area_mm2, 1.6 * sharp.second.first.contact_area_mm2) << blur;
  }
}

// Dead pixels are learned from the reference frame and corrected from their neighbours before the
// pipeline reads a frame (dead_pixel_map.h). Until 2026-12-25 they were read as dark dots: from a
// few percent their no-data blocks joined into holes that the mask filled, and a press's area grew
// by half at 5 % (the whole field at 30 %).
TEST(GelSightDegradation, DeadPixelsAreBlackAtTheSetFractionAndIgnored) {
  GelSightModel healthy(GelSightParams{}, Rng(6));
  const TactileMsg h = healthy.sense(33'000, sphere(10, 0.6));
  for (double fraction : {0.01, 0.05, 0.2}) {
    TactileDegradation d;
    d.dead_pixel_fraction = fraction;
    GelSightModel pad(withDegradation(d), Rng(6));
    const TactileMsg m = pad.sense(0, {});
    int black = 0;
    for (std::size_t i = 0; i < m.rgb.size(); i += 3) black += m.rgb[i] == 0 && m.rgb[i + 1] == 0 && m.rgb[i + 2] == 0;
    EXPECT_EQ(black, static_cast<int>(std::llround(fraction * 320 * 240)));  // the delivered image keeps them
    EXPECT_FALSE(m.in_contact) << fraction;
    const TactileMsg c = pad.sense(33'000, sphere(10, 0.6));
    std::printf("dead pixels %.0f %%: area %.2f vs %.2f mm2, depth %.3f vs %.3f mm, force %.3f vs %.3f N\n", 100 * fraction,
                c.contact_area_mm2, h.contact_area_mm2, c.max_indentation_mm, h.max_indentation_mm,
                c.normal_force_estimate_N, h.normal_force_estimate_N);
    const double tol = 0.02;  // measured within 0.4 % at 1, 5 and 20 %
    EXPECT_NEAR(c.contact_area_mm2 / h.contact_area_mm2, 1.0, tol) << fraction;
    EXPECT_NEAR(c.max_indentation_mm, h.max_indentation_mm, 0.05) << fraction;
    EXPECT_NEAR(c.normal_force_estimate_N / h.normal_force_estimate_N, 1.0, tol) << fraction;
  }
}

TEST(GelSightDegradation, RecalibrationOffsetShiftsReconstructedDepth) {
  TactileDegradation d;
  d.recalibration_depth_offset_mm = 0.1;
  GelSightModel off(withDegradation(d), Rng(7)), healthy(GelSightParams{}, Rng(7));
  const TactileMsg o = off.sense(0, sphere(10, 0.6)), h = healthy.sense(0, sphere(10, 0.6));
  EXPECT_NEAR(o.max_indentation_mm - h.max_indentation_mm, 0.1, 0.01);
  // The integral grows by offset * mask area (the offset acts after detection), less the
  // marker-covered blocks, which carry no photometric depth (about 10 % of a patch).
  const double gain = off.diagnostics().indentation_integral_mm3 - healthy.diagnostics().indentation_integral_mm3;
  EXPECT_GT(gain, 0.8 * 0.1 * h.contact_area_mm2);
  EXPECT_LE(gain, 0.1 * h.contact_area_mm2 + 0.05);
  EXPECT_FALSE(off.sense(33'000, {}).in_contact);
  // A negative offset lowers every depth by as much, but none below 0 (no depth can be negative):
  // the maximum drops by 0.1 mm, and the integral by less than the +0.1 mm offset added, since
  // the rim shallower than 0.1 mm reads 0 instead of less (measured: 3.47 against 4.12 mm^3).
  d.recalibration_depth_offset_mm = -0.1;
  GelSightModel under(withDegradation(d), Rng(7));
  const TactileMsg u = under.sense(0, sphere(10, 0.6));
  EXPECT_NEAR(h.max_indentation_mm - u.max_indentation_mm, 0.1, 0.01);
  const double loss = healthy.diagnostics().indentation_integral_mm3 - under.diagnostics().indentation_integral_mm3;
  std::printf("recalibration offset +-0.1 mm: integral +%.3f / -%.3f mm^3 (0.1 mm x area %.3f)\n", gain, loss,
              0.1 * h.contact_area_mm2);
  EXPECT_GT(loss, 0.5 * gain);
  EXPECT_LT(loss, 0.95 * gain);
}
