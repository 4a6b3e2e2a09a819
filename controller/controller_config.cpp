#include "controller/controller_config.h"

#include <cmath>

#include "core/error.h"

namespace twin {

ControllerConfig loadControllerConfig(const ConfigNode& n) {
  n.allowOnly({"catalog", "annotations", "fusion_latency_ms", "fusion_period_ms", "perception_frames",
               "pregrasp_height_m", "move_speed_m_s", "approach_speed_m_s", "lift_speed_m_s", "lift_margin_m",
               "transport_offset_m", "stiffness_free", "contact_stiffness_min_scale", "squeeze_fraction",
               "hold_safety_factor", "min_grip_force_N", "max_grip_force_N", "contact_force_N",
               "grip_integral_gain_per_s", "slip_gain", "slip_failure_score", "regrasp", "classical_grip_force_N",
               "vision_squeeze_m", "vision_grip_force_N", "shape_inertia"});
  ControllerConfig c;
  c.catalog_path = n.text("catalog", "");
  c.annotation_path = n.text("annotations", "");
  c.fusion_latency_us = fromMilliseconds(n.numberIn("fusion_latency_ms", 8.0, 0.0, 1000.0));
  c.fusion_period_us = fromMilliseconds(n.numberIn("fusion_period_ms", 8.0, 2.0, 1000.0));
  c.perception_frames = static_cast<int>(n.integer("perception_frames", 3, 1, 100));
  c.pregrasp_height_m = n.numberIn("pregrasp_height_m", c.pregrasp_height_m, 0.02, 0.5);
  c.move_speed_m_s = n.numberIn("move_speed_m_s", c.move_speed_m_s, 0.01, 1.0);
  c.approach_speed_m_s = n.numberIn("approach_speed_m_s", c.approach_speed_m_s, 0.005, 0.5);
  c.lift_speed_m_s = n.numberIn("lift_speed_m_s", c.lift_speed_m_s, 0.005, 0.5);
  c.lift_margin_m = n.numberIn("lift_margin_m", c.lift_margin_m, 0.0, 0.1);
  // Finite is not enough for these two (a fuzz of the section): a stiffness of 1e308 made the
  // impedance law's torques infinite, and a 1e308 m offset was taken as a transport target.
  if (n.has("transport_offset_m")) {
    const auto v = n.vector("transport_offset_m", 3);
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(v[i]) <= 1.0)) n.fail("transport_offset_m", "expected each component in [-1, 1] m (the arm reaches 0.85 m)");
    c.transport_offset_m = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (n.has("stiffness_free")) {
    const auto v = n.vector("stiffness_free", 6);  // [rx, ry, rz (N m/rad), x, y, z (N/m)]
    for (int i = 0; i < 6; ++i) {
      const double hi = i < 3 ? 1e3 : 1e4;
      if (!(v[i] >= 0 && v[i] <= hi))
        n.fail("stiffness_free", "expected rx, ry, rz in [0, 1000] N m/rad and x, y, z in [0, 1e4] N/m (default 20, 20, 11, "
                                 "400, 400, 300)");
      c.free_space_gains.K(i) = v[i];
    }
  }
  c.contact_stiffness_min_scale = n.numberIn("contact_stiffness_min_scale", c.contact_stiffness_min_scale, 0.0, 1.0);
  c.squeeze_fraction = n.numberIn("squeeze_fraction", c.squeeze_fraction, 0.0, 1.0);
  c.hold_safety_factor = n.numberIn("hold_safety_factor", c.hold_safety_factor, 1.0, 10.0);
  c.min_grip_force_N = n.numberIn("min_grip_force_N", c.min_grip_force_N, 0.0, 50.0);
  c.max_grip_force_N = n.numberIn("max_grip_force_N", c.max_grip_force_N, 0.1, 235.0);
  // The limit wins over the floor in f_d = min(max(..., min), limit): a floor above the limit
  // would be silently ignored.
  if (c.min_grip_force_N > c.max_grip_force_N)
    n.fail("min_grip_force_N", "expected at most max_grip_force_N (" + numberForMessage(c.max_grip_force_N) + " N), found " +
                                   numberForMessage(c.min_grip_force_N) + " N");
  c.contact_force_N = n.numberIn("contact_force_N", c.contact_force_N, 0.05, 20.0);
  c.grip.integral_gain_per_s = n.numberIn("grip_integral_gain_per_s", c.grip.integral_gain_per_s, 0.0, 100.0);
  c.grip.slip_gain = n.numberIn("slip_gain", c.grip.slip_gain, 0.0, 10.0);
  c.slip_failure_score = n.numberIn("slip_failure_score", c.slip_failure_score, 0.5, 100.0);
  c.state_machine.regrasp_enabled = n.boolean("regrasp", true);
  c.classical_grip_force_N = n.numberIn("classical_grip_force_N", c.classical_grip_force_N, 0.1, 235.0);
  c.vision_squeeze_m = n.numberIn("vision_squeeze_m", c.vision_squeeze_m, 0.0, 0.04);
  c.vision_grip_force_N = n.numberIn("vision_grip_force_N", c.vision_grip_force_N, 0.1, 235.0);
  c.impedance.shape_inertia = n.boolean("shape_inertia", true);
  return c;
}

}  // namespace twin
