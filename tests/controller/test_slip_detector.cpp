// The tactile slip detector: a steady (even high) slip indicator from a static squeeze is no slip,
// a rise of the indicator is, and so is shear that keeps moving while the normal force is steady.
#include <gtest/gtest.h>

#include "controller/tactile_slip_detector.h"

namespace twin {
namespace {

TactileMsg frame(TimeUs t, double indicator, double shear_x_mm, double force_N, int markers = 30, int grid = 63) {
  TactileMsg m;
  m.markers.resize(grid);  // the default 7 x 9 grid
  m.finger = 0;
  m.capture_us = t;
  m.in_contact = true;
  m.slip_indicator = indicator;
  m.slip_markers = markers;
  m.mean_shear_mm = Eigen::Vector2d(shear_x_mm, 0);
  m.normal_force_estimate_N = force_N;
  return m;
}

constexpr TimeUs kFrame_us = 33000;  // 30 Hz

TEST(TactileSlipDetector, AHighButSteadyIndicatorIsNoSlipAndARiseIs) {
  TactileSlipDetector d;
  TimeUs t = 0;
  // A soft object squeezed: the non-rigid spreading field keeps the indicator at 0.9 (3 s).
  for (int i = 0; i < 90; ++i, t += kFrame_us) d.update(frame(t, 0.9, 0.2, 3.0));
  EXPECT_LT(d.score(), 0.1);
  EXPECT_FALSE(d.slipping());
  // Partial slip spreads: the indicator climbs back toward 1 over a few frames... from a lower level.
  TactileSlipDetector e;
  t = 0;
  for (int i = 0; i < 90; ++i, t += kFrame_us) e.update(frame(t, 0.3, 0.2, 3.0));
  for (int i = 0; i < 3; ++i, t += kFrame_us) e.update(frame(t, 0.9, 0.2, 3.0));
  EXPECT_GT(e.score(), 1.0);
}

TEST(TactileSlipDetector, ShearThatKeepsMovingAtSteadyForceIsSlipButNotWhileTheForceChanges) {
  TactileSlipDetector steady, loading;
  TimeUs t = 0;
  double shear = 0;
  for (int i = 0; i < 30; ++i, t += kFrame_us, shear += 0.005 * 33) {  // 5 mm/s
    steady.update(frame(t, 0.2, shear, 3.0));
    loading.update(frame(t, 0.2, shear, 3.0 + 0.33 * i));  // 10 N/s: shear follows the force
  }
  EXPECT_GT(steady.score(), 1.0);
  EXPECT_LT(loading.score(), 1.0);
}

TEST(TactileSlipDetector, ANewContactStartsANewBaseline) {
  TactileSlipDetector d;
  TimeUs t = 0;
  for (int i = 0; i < 60; ++i, t += kFrame_us) d.update(frame(t, 0.1, 0, 2.0));
  TactileMsg off = frame(t, 0, 0, 0);
  off.in_contact = false;
  d.update(off);
  t += kFrame_us;
  for (int i = 0; i < 60; ++i, t += kFrame_us) d.update(frame(t, 0.8, 0, 2.0));
  EXPECT_LT(d.score(), 0.1);
}

// The first touch holds a handful of markers, whose fraction reads 0 (or 1/3, 2/3): the baseline
// starts with the first frame that holds enough of them, so the soft object's steady non-rigid
// spread seen after it is no slip (it read as a rise from the first touch's 0: score 1.9 here).
TEST(TactileSlipDetector, TheBaselineStartsWithEnoughMarkersAndFewMarkersScoreNothing) {
  TactileSlipDetector d;
  TimeUs t = 0;
  d.update(frame(t, 0.0, 0, 0.3, 2));
  t += kFrame_us;
  d.update(frame(t, 0.67, 0, 0.3, 3));  // a third, then two thirds, of three markers: not slip
  EXPECT_EQ(d.score(), 0.0);
  for (int i = 0; i < 10; ++i) d.update(frame(t += kFrame_us, 0.67, 0, 1.0));
  EXPECT_LT(d.score(), 0.1);
  // With enough markers from the start the same rise is scored, as in the tests above.
  TactileSlipDetector e;
  t = 0;
  e.update(frame(t, 0.0, 0, 0.3, 12));
  for (int i = 0; i < 10; ++i) e.update(frame(t += kFrame_us, 0.67, 0, 1.0));
  EXPECT_GT(e.score(), 1.0);
  // A sparse grid (3 x 5) never holds 10 markers in a contact: a quarter of it is enough there.
  TactileSlipDetector sparse;
  t = 0;
  sparse.update(frame(t, 0.0, 0, 0.3, 4, 15));
  for (int i = 0; i < 10; ++i) sparse.update(frame(t += kFrame_us, 0.75, 0, 1.0, 4, 15));
  EXPECT_GT(sparse.score(), 1.0);
}

}  // namespace
}  // namespace twin
