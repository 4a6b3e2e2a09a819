// A pad's load is carried by its whole face, of which the tactile field images a part
// (sensors/field_load_share.h): a field smaller than the contact is pressed under the share of the
// load that falls inside it, so it shows the same imprint as a field that holds the whole contact,
// and a contact inside the field keeps the whole load, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sensors/field_load_share.h"
#include "sensors/gelsight_model.h"

using namespace twin;

namespace {

constexpr double kK = 0.05;  // N/mm^3: the default gel, 0.2 MPa / 4 mm
const Eigen::Vector2d kPadFaceHalf(10.375, 12.625);

// A 30 mm radius surface (a ball, a fruit) over the whole pad face, under load_N.
TactileContactInput sphereOverThePad(double load_N, const Eigen::Vector2d& window) {
  const double R = 30;
  TactileContactInput in = makeHeightFieldMesh([&](double x, double y) { return (x * x + y * y) / (2 * R); }, -13, 13,
                                               -13, 13, 131, 131);
  in.normal_load_N = load_N;
  in.load_window_half_mm = window;
  return in;
}

GelSightParams fieldOf(int width_px, int height_px) {
  GelSightParams p;
  p.grid.width_px = width_px;
  p.grid.height_px = height_px;
  return p;
}

const GelSightTruth& pressed(GelSightModel& pad, const TactileContactInput& in) {
  pad.sense(0, in);
  return pad.truth();
}

}  // namespace

TEST(FieldLoadShare, AFieldSmallerThanTheContactShowsTheSameImprintAsOneThatHoldsIt) {
  // 5 N on R 30 mm: contact radius sqrt(2 R delta) = 7.9 mm with delta = sqrt(F / (pi R k)) = 1.03 mm.
  const double F = 5.0;
  const TactileContactInput in = sphereOverThePad(F, kPadFaceHalf);
  GelSightModel whole_pad(fieldOf(320, 320), Rng(7));  // 20.3 x 20.3 mm: the whole contact
  const GelSightTruth& whole = pressed(whole_pad, in);
  EXPECT_DOUBLE_EQ(whole.field_load_N, F);  // the contact ends inside the field
  EXPECT_NEAR(whole.approach_mm, std::sqrt(F / (M_PI * 30 * kK)), 0.02);
  // Fields inside the contact: 10.1 x 7.6 mm, its sides on the coarse cells' edges, and 9.8 x 7.5
  // mm, whose sides cut through coarse cells (weighted by their overlap).
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{154, 118}}) {
    SCOPED_TRACE(std::to_string(w) + " x " + std::to_string(h));
    GelSightModel small_pad(fieldOf(w, h), Rng(7));
    const GelSightTruth& small = pressed(small_pad, in);
    // The small field's load: what the whole field's gel carries over the small field's pixels.
    const int du = (320 - w) / 2, dv = (320 - h) / 2;
    const double A = fieldOf(w, h).grid.mm_per_px * fieldOf(w, h).grid.mm_per_px;
    double inside = 0, worst = 0, peak = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const double d_whole = whole.depth_mm[(v + dv) * 320 + u + du], d_small = small.depth_mm[v * w + u];
        inside += d_whole;
        worst = std::max(worst, std::abs(d_small - d_whole));
        peak = std::max(peak, d_whole);
      }
    std::printf("%d x %d field: load %.4f of %.4f N inside, approach %.4f mm (whole field %.4f), largest depth "
                "difference %.4f of %.4f mm\n",
                w, h, small.field_load_N, kK * inside * A, small.approach_mm, whole.approach_mm, worst, peak);
    EXPECT_NEAR(small.field_load_N, kK * inside * A, 0.01 * kK * inside * A);
    EXPECT_LT(small.field_load_N, 0.7 * F);  // measured 0.62 F at 160 x 120: the pressure peaks at the centre
    EXPECT_NEAR(small.approach_mm, whole.approach_mm, 0.01 * whole.approach_mm);
    EXPECT_LT(worst, 0.01 * peak);
  }
  // Given no wider window, the small field carries the whole load and sinks far deeper.
  GelSightModel no_window(fieldOf(160, 120), Rng(7));
  EXPECT_GT(pressed(no_window, sphereOverThePad(F, Eigen::Vector2d::Zero())).approach_mm, 1.3 * whole.approach_mm);
}

TEST(FieldLoadShare, ASecondContactOnThePadsMarginTakesItsShareOfTheLoad) {
  // A ball (R 10 mm) at the field's centre and a bump (R 3 mm) at y = 11.5 mm, outside the default
  // field's 7.6 mm half-height but on the pad: 2 N between them. The field's imprint never reaches
  // its edge; its load is still only what falls inside it.
  TactileContactInput in = makeHeightFieldMesh(
      [](double x, double y) { return std::min((x * x + y * y) / 20.0, (x * x + (y - 11.5) * (y - 11.5)) / 6.0); }, -13, 13,
      -13, 13, 261, 261);
  in.normal_load_N = 2.0;
  in.load_window_half_mm = kPadFaceHalf;
  GelSightModel pad(GelSightParams{}, Rng(7));
  const double field_load = pressed(pad, in).field_load_N;
  FieldLoadShareScratch scratch;
  const double share = fieldLoadShare(GelSightParams{}.grid, in, kPadFaceHalf, 4.0, kK, scratch);
  std::printf("two contacts: the field carries %.4f of 2 N (share %.4f)\n", field_load, share);
  EXPECT_NEAR(field_load, share * 2.0, 1e-6);  // the model rasterises only up to its own approach: rounding
  EXPECT_LT(field_load, 0.9 * 2.0);
  // The bump alone, at y = 12 mm: under the whole load (approach 2.1 mm) it does not reach the
  // field, whose edge is 3.2 mm off its surface: the field carries nothing.
  TactileContactInput bump = makeHeightFieldMesh([](double x, double y) { return (x * x + (y - 12) * (y - 12)) / 6.0; },
                                                 -13, 13, -13, 13, 261, 261);
  bump.normal_load_N = 2.0;
  bump.load_window_half_mm = kPadFaceHalf;
  EXPECT_EQ(pressed(pad, bump).field_load_N, 0.0);
  EXPECT_TRUE(pad.truth().contact_box.empty());
}

TEST(FieldLoadShare, AContactInsideTheFieldKeepsTheWholeLoadBitForBit) {
  // 2 N: contact radius 6.2 mm, inside the default 20.3 x 15.2 mm field.
  GelSightModel with_window(GelSightParams{}, Rng(7)), without(GelSightParams{}, Rng(7));
  const GelSightTruth& a = pressed(with_window, sphereOverThePad(2.0, kPadFaceHalf));
  const GelSightTruth& b = pressed(without, sphereOverThePad(2.0, Eigen::Vector2d::Zero()));
  EXPECT_EQ(a.field_load_N, 2.0);
  EXPECT_TRUE(a.depth_mm == b.depth_mm);
}

TEST(FieldLoadShare, TheShareIsThePressureInsideTheFieldOnTheCoarseGel) {
  // A flat 16 x 16 mm punch on a 10.1 x 7.6 mm field, pressed evenly: the share is the areas' ratio.
  TactileContactInput in = makeHeightFieldMesh(
      [](double x, double y) { return std::abs(x) < 8 && std::abs(y) < 8 ? 0.0 : 20.0; }, -13, 13, -13, 13, 261, 261);
  in.normal_load_N = 1.0;
  const TactileGrid field = fieldOf(160, 120).grid;
  FieldLoadShareScratch scratch;
  const double share = fieldLoadShare(field, in, kPadFaceHalf, 4.0, kK, scratch);
  // The mesh's samples are 0.1 mm apart: the flat face ends at 7.9 mm, where the next sample is
  // 20 mm off, so the face that presses is 15.8 mm square.
  const double expected = field.widthMm() * field.heightMm() / (15.8 * 15.8);
  std::printf("flat punch: share %.4f, areas' ratio %.4f\n", share, expected);
  // Measured 0.3122 for 0.3091: the face's edge falls within a 0.25 mm coarse cell (62 cells, 15.7
  // mm); a contact whose pressure fades at its edge, as a curved one's does, is shared far closer
  // (the spheres above: within 0.1 %).
  EXPECT_NEAR(share, expected, 0.02 * expected);
  // Nothing within the gel's reach: the field keeps the load (there is no pressure to share).
  for (Eigen::Vector3f& p : in.vertices_G_mm) p.z() += 10.f;
  EXPECT_EQ(fieldLoadShare(field, in, kPadFaceHalf, 4.0, kK, scratch), 1.0);
}

// An elastic gel's share is the thin layer's estimate (sensors/field_load_share.h): as a contact
// slides out over the field's edge, the load inside the field and the pipeline's force estimate
// must fall smoothly, with no step where the share switches on (the contact's rim reaching the
// field's border), since a slip or force loop would read a step as an event. Measured: 0.040 N at
// the switch against 0.019 N the step after (the coarse thin-layer press touches wider than the
// elastic layer, so ~1 % of its load already lies outside when the share starts), the estimate
// 0.044 against 0.025 N; a step of 3 % of the load at the switch fails.
TEST(FieldLoadShare, AnElasticGelsShareFallsSmoothlyAsTheContactLeavesTheField) {
  const double F = 2.0, R = 30;
  GelSightParams p;
  p.gel.contact_model = GelContactModel::kElasticLayer;
  GelSightModel pad(p, Rng(5));
  std::vector<double> load, estimate;
  TimeUs t = 0;
  for (double cy = 1.0; cy <= 5.0 + 1e-9; cy += 0.25) {  // the field's top edge is at 7.6 mm
    TactileContactInput in = makeHeightFieldMesh(
        [&](double x, double y) { return (x * x + (y - cy) * (y - cy)) / (2 * R); }, -13, 13, -13, 13, 131, 131);
    in.normal_load_N = F;
    in.load_window_half_mm = kPadFaceHalf;
    const TactileMsg m = pad.sense(t += 33'000, in);
    ASSERT_TRUE(pad.truth().solver_converged) << cy;
    std::printf("centre %.2f mm: field load %.4f N, estimate %.4f N, area %.1f mm^2\n", cy, pad.truth().field_load_N,
                m.normal_force_estimate_N, m.contact_area_mm2);
    load.push_back(pad.truth().field_load_N);
    estimate.push_back(m.normal_force_estimate_N);
  }
  const auto first_shared = std::find_if(load.begin(), load.end(), [&](double l) { return l < F; });
  ASSERT_NE(first_shared, load.begin()) << "the contact must start inside the field";
  ASSERT_LT(first_shared - load.begin() + 1, static_cast<long>(load.size())) << "and leave it with steps to spare";
  const std::size_t k = static_cast<std::size_t>(first_shared - load.begin());
  for (std::size_t i = 1; i < load.size(); ++i) {
    EXPECT_LE(load[i], load[i - 1] + 1e-9) << i;  // never more inside as more leaves
    EXPECT_LT(load[i - 1] - load[i], 0.05 * F) << i;
    EXPECT_LT(std::abs(estimate[i - 1] - estimate[i]), 0.05 * F) << i;
  }
  EXPECT_LT((load[k - 1] - load[k]) - (load[k] - load[k + 1]), 0.03 * F);
  EXPECT_LT((estimate[k - 1] - estimate[k]) - (estimate[k] - estimate[k + 1]), 0.03 * F);
  EXPECT_LT(load.back(), 0.9 * F);
}
