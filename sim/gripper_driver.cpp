#include "sim/gripper_driver.h"

#include <algorithm>

#include "sim/robot_multibody.h"

namespace twin {

namespace {
// Motor force cap while regulating: well above any commanded grip force so that the servo never
// saturates (a saturated motor has no damping left), but within the 2F-85's 235 N.
constexpr double kServoForceCap_N = 120.0;
constexpr double kOpenSpeed_m_s = 0.1;
}  // namespace

GripperDriver::GripperDriver(RobotMultibody& robot) : robot_(robot) {}

void GripperDriver::close(double force_N, double max_speed_m_s) {
  const Eigen::Vector2d q = robot_.fingerPositions();
  if (!closing_) {
    for (int f = 0; f < 2; ++f) {
      finger_[f].target_m = q[f];
      finger_[f].filtered_force_N = 0;
      finger_[f].approach_until_contact = true;
      finger_[f].in_contact = false;
      finger_[f].approach_elapsed_s = 0;
    }
  }
  closing_ = true;
  holding_ = false;
  started_ = true;
  force_N_ = force_N;
  for (auto& f : finger_) f.max_speed_m_s = max_speed_m_s;
}

void GripperDriver::open() {
  closing_ = false;
  holding_ = false;
  started_ = true;
}

void GripperDriver::hold() {
  if (!holding_) hold_target_m_ = robot_.fingerPositions();
  closing_ = false;
  holding_ = true;
  started_ = true;
}

void GripperDriver::update(double dt_s) {
  if (!started_) return;
  if (holding_) {
    robot_.commandFingers(hold_target_m_, kServoForceCap_N);
  } else if (closing_) {
    const Eigen::Vector2d push = robot_.fingerForces();
    Eigen::Vector2d target;
    for (int f = 0; f < 2; ++f) target[f] = finger_[f].update(push[f], force_N_, dt_s);
    robot_.commandFingers(target, kServoForceCap_N);
  } else {
    // Open at a limited speed from wherever the fingers are: the target leads the fingers by a few
    // steps of travel, which the position servo (gain 0.3 per step) turns into about that speed.
    constexpr double kLeadSteps = 4;
    const Eigen::Vector2d q = robot_.fingerPositions();
    Eigen::Vector2d target;
    for (int f = 0; f < 2; ++f) target[f] = std::max(0.0, q[f] - kOpenSpeed_m_s * dt_s * kLeadSteps);
    robot_.commandFingers(target, kServoForceCap_N);
  }
}

}  // namespace twin
