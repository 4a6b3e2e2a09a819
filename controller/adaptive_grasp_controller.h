#pragma once
// The paper's adaptive grasping stack as a ControlPolicy (and, through MethodFlags, its ablations
// and baselines). Every 2 ms: ingest the delivered messages (F/T filter bank, tactile slip and
// force, perception on camera frames while perceiving, visual tokens), run the fusion pipeline
// every fusion period with its latency (eq. 1), step the grasp state machine, sample the
// reference pose trajectory, evaluate the impedance law (eqs. 2-3) and the grip-force outer loop.
// Sees only the SensorInbox, the GraspTask and the semantic prior. No heap allocation in update()
// once the first frame of each kind has been seen (tests/controller/test_realtime_alloc.cpp).
#include <memory>

#include "controller/cartesian_trajectory.h"
#include "controller/contact_projection.h"
#include "controller/controller_config.h"
#include "controller/engineered_encoders.h"
#include "controller/fused_code_delay.h"
#include "controller/grasp_methods.h"
#include "controller/grasp_state_machine.h"
#include "controller/semantic_fusion.h"
#include "controller/stiffness_estimator.h"
#include "controller/wrench_history_encoder.h"
#include "core/arm_kinematics.h"
#include "core/control_interface.h"

namespace twin {

/// What the runner may log besides stateName() (values of the last update).
struct ControllerDiagnostics {
  GraspState state = GraspState::kPerceive;
  double f_desired_N = 0, f_limit_N = 0, f_command_N = 0, f_measured_N = 0;
  bool f_measured_by_motors = false;  ///< f_measured_N is the gripper's reading (in its steps), not the pads' estimate
  double stiffness_N_m = 0, slip_score = 0, payload_N = 0, beta = 0;
  double fusion_energy = 0;              ///< eq. (4) at the current tcp pose
  bool fusion_ready = false;             ///< Phi(s) available (after the fusion latency)
  Vector6d x_e = Vector6d::Zero();       ///< pose error against the reference [rad; m]
  Vector6d xd_e = Vector6d::Zero();      ///< twist error against the reference [rad/s; m/s]
  Vector6d semantic_wrench = Vector6d::Zero();
  Vector6d F_ext = Vector6d::Zero();     ///< external wrench at the tcp from the tared F/T, world frame [N m; N]
  Vector6d K = Vector6d::Zero();         ///< stiffness in use
  bool torque_clamped = false;
  PerceivedObject object;
  GraspCandidate grasp;
  int regrasps = 0;
};

class AdaptiveGraspController final : public ControlPolicy {
 public:
  /// `robot` must outlive nothing: the kinematics are copied out of it. Throws InputError when a
  /// semantic method has neither config.prior_table nor config.catalog_path.
  AdaptiveGraspController(const MethodFlags& flags, const RobotDescription& robot, const ControllerConfig& config);

  void reset(const GraspTask& task) override;
  ControlCommand update(TimeUs now_us, const SensorInbox& inbox) override;
  const char* stateName() const override { return graspStateName(sm_.state()); }
  bool finished() const override { return sm_.finished(); }

  const MethodFlags& method() const { return flags_; }
  const TransitionLog& transitions() const { return sm_.log(); }
  const ControllerDiagnostics& diagnostics() const { return diag_; }
  const SemanticPrior& prior() const { return prior_; }
  /// Replace the default encoders (e.g. by learned ones); call before reset().
  void setVisualEncoder(std::unique_ptr<VisualEncoder> encoder) { visual_encoder_ = std::move(encoder); }
  void setTactileEncoder(std::unique_ptr<TactileEncoder> encoder) { tactile_encoder_ = std::move(encoder); }
  /// The fused code Phi(s) (128) in use, and the latest encoder outputs.
  const Eigen::VectorXd& fusedCode() const { return z_; }
  const Eigen::MatrixXd& visualTokens() const { return tokens_; }
  const Eigen::VectorXd& tactileCode() const { return tactile_code_; }

 private:
  static constexpr double kGravity = 9.81;
  static constexpr double kOpenWidth_m = 0.085;  // docs/robot.md: 85 mm between the pad faces when open

  // Sensing (adaptive_grasp_sensing.cpp).
  void ingest(const SensorInbox& inbox);
  void handleFrame(const CameraFrameMsg& frame);
  void runFusion(TimeUs now_us);
  /// One fusion step (eq. (2)-(4)'s inputs to the fused code), queued for its latency.
  void fuseNow(TimeUs now_us);
  void computeForceTargets();
  GraspObservations observe(TimeUs now_us, const SensorInbox& inbox, double dt_s);
  Vector6d externalWrench_W() const;
  // Decisions (adaptive_grasp_controller.cpp).
  void enterState(TimeUs now_us);
  GripperCommand gripperCommand(TimeUs now_us, const SensorInbox& inbox, double dt_s);
  ImpedanceGains gainsFor(GraspState s) const;

  MethodFlags flags_;
  ControllerConfig config_;
  ArmKinematics kin_;
  ImpedanceLaw impedance_;
  RgbdPerception perception_;
  std::unique_ptr<VisualEncoder> visual_encoder_;
  std::unique_ptr<TactileEncoder> tactile_encoder_;
  TactileVisualAlignment alignment_;
  SemanticFusion fusion_;
  WrenchHistoryEncoder ft_;
  TactileSlipDetector slip_;
  GripForceRegulator grip_;
  StiffnessEstimator stiffness_;
  GraspStateMachine sm_;
  CartesianTrajectory traj_;
  std::shared_ptr<const SemanticPriorTable> table_;

  GraspTask task_;
  SemanticPrior prior_;
  ControllerDiagnostics diag_;
  // Latest state.
  TimeUs last_us_ = 0;
  bool first_ = true;
  Vector6d q_ = Vector6d::Zero(), qd_ = Vector6d::Zero();
  Eigen::Isometry3d X_WT_ = Eigen::Isometry3d::Identity(), X_WS_ = Eigen::Isometry3d::Identity();
  double width_m_ = 0, gripper_force_N_ = 0;
  TactileMsg pad_msg_[2];
  bool has_pad_[2] = {false, false};
  // Perception.
  int detections_ = 0;
  PerceivedObject object_;
  GraspCandidate grasp_;
  GraspCandidate candidates_[2];
  int num_candidates_ = 0;
  // Fusion.
  Eigen::MatrixXd tokens_;
  Eigen::VectorXd tactile_code_, mask_, f_vis_, s_, phi_, z_;
  FusedCodeDelay fused_delay_;  // the fused codes in flight, each due fusion_latency after its step
  bool have_visual_ = false, have_z_ = false;
  TimeUs next_fusion_us_ = 0;
  ImageRoi roi_;
  CameraIntrinsics roi_intrinsics_;
  Eigen::Isometry3d roi_X_WC_ = Eigen::Isometry3d::Identity();
  // Grasp quantities.
  double k_expected_ = 1000, beta_ = 0, f_d_ = 0, f_limit_ = 0, payload_N_ = 0, mass_est_kg_ = 0;
  TimeUs settle_since_us_ = -1, slip_since_us_ = -1, no_contact_since_us_ = -1;
  bool contact_seen_ = false;
  Eigen::Isometry3d X_WT_grasp_ = Eigen::Isometry3d::Identity();
  ImpedanceOutput last_out_;
};

/// The transition log of a policy made by makeController, or nullptr for another policy.
const TransitionLog* transitionLog(const ControlPolicy& policy);

}  // namespace twin
