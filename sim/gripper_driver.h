#pragma once
// The gripper's firmware: each finger closes at its full speed until its motor force reaches half
// the commanded grip force (object detected), then regulates the force (sim/force_admittance.h,
// approach_until_contact); opening drives both fingers to
// the open stop. Runs every physics step, as a real gripper's servo loop runs faster than the arm's.
#include <Eigen/Core>

#include "sim/force_admittance.h"

namespace twin {

class RobotMultibody;

class GripperDriver {
 public:
  explicit GripperDriver(RobotMultibody& robot);
  /// Regulate each finger's squeeze to force_N (N), closing at up to max_speed_m_s.
  void close(double force_N, double max_speed_m_s);
  void open();
  /// Keep the fingers where they are (position hold, force capped as when closing).
  void hold();
  /// One physics step of the firmware (dt_s = the physics step).
  void update(double dt_s);
  double commandedForce() const { return closing_ ? force_N_ : 0.0; }
  bool closing() const { return closing_; }

 private:
  RobotMultibody& robot_;
  ForceAdmittance finger_[2];
  bool closing_ = false;
  bool holding_ = false;
  Eigen::Vector2d hold_target_m_ = Eigen::Vector2d::Zero();
  bool started_ = false;
  double force_N_ = 0;
};

}  // namespace twin
