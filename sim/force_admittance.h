#pragma once
// Force regulation of a position-servoed prismatic actuator, the way a 2F-85-class gripper's
// firmware closes: move at up to a set speed until the measured force reaches the set force, then
// hold it. Why not just cap the motor force: a saturated Bullet joint motor has no damping left,
// and a pad pressed into foam by a saturated motor bounced by ±15 mm at 0.5 m/s without settling
// (measured); the same pad under this loop settled to the set force within 0.1 N and stood still.
//
// With `approach_until_contact`, the actuator first moves at its full speed and switches to the
// force loop once the filtered push reaches half the set force, as a 2F-85 closes at its set speed
// (20-150 mm/s) until it detects the object. Without it, the force loop's speed is proportional to
// the force error from the start: at a 0.3 N set force that is 3 mm/s, and the fingers of a
// 2.7 s scripted grasp never reached a 50 mm foam brick (measured).
#include <algorithm>

namespace twin {

struct ForceAdmittance {
  double gain_m_per_s_N = 0.01;  ///< closing speed per newton of force error
  double max_speed_m_s = 0.05;   ///< speed limit while closing or opening
  double filter = 0.1;           ///< first-order smoothing of the (noisy, step-to-step) motor force reading
  double filtered_force_N = 0;
  double target_m = 0;           ///< position target handed to the servo
  bool approach_until_contact = false;
  /// The first 10 ms of a close are not read for contact: accelerating the finger to full speed
  /// takes a push of ~1.8 N for a few steps (measured), which is not an object.
  double contact_blank_s = 0.01;
  double approach_elapsed_s = 0;
  bool in_contact = false;       ///< latched once the filtered push reached half the set force

  /// One step: returns the new position target. `push_N` is the measured actuator force along the
  /// closing direction, `dt_s` the step.
  double update(double push_N, double desired_N, double dt_s) {
    filtered_force_N += filter * (push_N - filtered_force_N);
    approach_elapsed_s += dt_s;
    if (approach_elapsed_s >= contact_blank_s && filtered_force_N >= 0.5 * desired_N) in_contact = true;
    const double v = approach_until_contact && !in_contact
                         ? max_speed_m_s
                         : std::clamp(gain_m_per_s_N * (desired_N - filtered_force_N), -max_speed_m_s, max_speed_m_s);
    target_m += v * dt_s;
    return target_m;
  }
};

}  // namespace twin
