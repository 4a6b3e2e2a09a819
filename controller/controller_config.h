#pragma once
// Settings of the adaptive grasping stack and its baselines: typed, with documented defaults.
// The paper's inputs (M, D, latencies, dimensions) are defaults here; everything else is our
// engineering choice and says so in docs/controller.md.
#include <memory>
#include <string>

#include "controller/grasp_state_machine.h"
#include "controller/grip_force_regulator.h"
#include "controller/impedance_law.h"
#include "controller/rgbd_perception.h"
#include "controller/semantic_prior_table.h"
#include "controller/tactile_slip_detector.h"
#include "controller/tactile_visual_alignment.h"
#include "core/config.h"

namespace twin {

struct ControllerConfig {
  // --- semantic prior: a table built by the app, or the catalog (+ optional annotations) to read.
  std::shared_ptr<const SemanticPriorTable> prior_table;  ///< wins over catalog_path when set
  std::string catalog_path;      ///< assets/objects/catalog.yaml; required by semantic methods without prior_table
  std::string annotation_path;   ///< optional overlay (twin-semantic-annotations-v1)
  // --- robot
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< robot base in W
  std::string tcp_frame = "tcp", sensor_frame = "flange";   ///< F/T sensor frame S = flange
  // --- timing (paper inputs)
  TimeUs control_period_us = 2000;
  TimeUs fusion_latency_us = 8000;   ///< Phi(s) usable this long after its inputs
  TimeUs fusion_period_us = 8000;    ///< a new fusion every period (pipelined with the latency)
  // --- perception
  PerceptionSettings perception;
  GraspGeometry grasp_geometry;
  int perception_frames = 3;         ///< consecutive detections averaged before planning
  // --- motion (reference trajectory)
  double pregrasp_height_m = 0.10;
  double move_speed_m_s = 0.15, approach_speed_m_s = 0.04, lift_speed_m_s = 0.05, rot_speed_rad_s = 0.8;
  double lift_margin_m = 0.01;       ///< lift task height + this (in-hand sag)
  double retreat_height_m = 0.08;
  double place_clearance_m = 0.002;  ///< place the tcp this much above the grasp height
  Eigen::Vector3d transport_offset_m = Eigen::Vector3d::Zero();  ///< moved during hold/transport
  double at_target_tolerance_m = 0.01;
  // --- impedance
  ImpedanceGains free_space_gains;   ///< M, D (paper), K free space (ours)
  ImpedanceSettings impedance;
  double contact_stiffness_min_scale = 0.3;  ///< K scale in contact at beta = 1 (most fragile)
  Vector6d semantic_wrench_limits = (Vector6d() << 0.05, 0.05, 0.05, 1.0, 1.0, 1.0).finished();  ///< |beta P Phi| bound (N m; N)
  // --- grip force
  GripForceSettings grip;
  SlipDetectorSettings slip;
  AlignmentSettings alignment;
  double nominal_contact_area_m2 = 3.0e-4;  ///< contact area before the pads measure one
  double squeeze_fraction = 0.25;    ///< target strain = fraction x the delta band's lower edge
  double hold_safety_factor = 2.0;   ///< f_hold = factor m g / (2 mu)
  double min_grip_force_N = 0.5, max_grip_force_N = 40.0;
  double contact_force_N = 0.5;      ///< closing force until both pads touch
  /// The step of the gripper's force reading (its status byte, sensors/gripper_status.h), which
  /// the controller knows as part of its hardware: a reading is the force to within half a step, so
  /// the comparisons with it allow that much (0: an exact reading). Set by the trial, not the YAML.
  double gripper_force_step_N = 0;
  double close_speed_m_s = 0.02;
  double force_settle_tolerance = 0.1, force_settle_s = 0.1;
  double slip_failure_score = 2.0, slip_failure_s = 0.1;  ///< sustained slip that counts as failure
  double regrasp_force_increase = 0.3;  ///< f_d x (1 + this) after a regrasp
  double open_loop_ramp_s = 0.5;     ///< no_tactile: force ramp to the prior's f_d
  // --- baselines
  double classical_grip_force_N = 5.0;   ///< impedance baseline: constant force target
  double vision_squeeze_m = 0.004;       ///< vision_only: close to width minus this
  double vision_grip_force_N = 10.0;     ///< vision_only: fixed force
  // --- state machine (hold_s comes from the GraspTask)
  StateMachineSettings state_machine;
};

/// Reads the `controller:` map of a scenario (keys listed in docs/controller.md; every key
/// optional, unknown keys rejected).
ControllerConfig loadControllerConfig(const ConfigNode& node);

}  // namespace twin
