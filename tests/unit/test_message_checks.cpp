// A sensor message with a NaN or an infinity is named by its field (core/message_checks.h), so that
// the closed loop ends the trial as a simulation failure instead of handing it to the controller.
#include <gtest/gtest.h>

#include <limits>

#include "core/message_checks.h"

using namespace twin;

TEST(MessageChecks, EveryFieldOfAWrenchAndATactileFrameIsChecked) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  WrenchMsg w;
  EXPECT_EQ(nonFiniteField(w), "");
  w.force_S_N.y() = nan;
  EXPECT_EQ(nonFiniteField(w), "force_S_N");
  w = WrenchMsg{};
  w.torque_S_Nm.z() = -inf;
  EXPECT_EQ(nonFiniteField(w), "torque_S_Nm");

  TactileMsg t;
  t.markers.assign(63, Eigen::Vector4f(10, 20, 0.5f, -0.5f));
  EXPECT_EQ(nonFiniteField(t), "");
  const auto with = [&](auto change) {
    TactileMsg m = t;
    change(m);
    return nonFiniteField(m);
  };
  EXPECT_EQ(with([&](TactileMsg& m) { m.contact_area_mm2 = nan; }), "contact_area_mm2");
  EXPECT_EQ(with([&](TactileMsg& m) { m.normal_force_estimate_N = inf; }), "normal_force_estimate_N");
  EXPECT_EQ(with([&](TactileMsg& m) { m.max_indentation_mm = nan; }), "max_indentation_mm");
  EXPECT_EQ(with([&](TactileMsg& m) { m.slip_indicator = nan; }), "slip_indicator");
  EXPECT_EQ(with([&](TactileMsg& m) { m.contact_centroid_mm.x() = nan; }), "contact_centroid_mm");
  EXPECT_EQ(with([&](TactileMsg& m) { m.mean_shear_mm.y() = inf; }), "mean_shear_mm");
  EXPECT_EQ(with([&](TactileMsg& m) { m.markers[40].w() = std::numeric_limits<float>::quiet_NaN(); }), "markers");
}
