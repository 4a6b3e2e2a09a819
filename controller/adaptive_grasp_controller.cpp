// AdaptiveGraspController's decisions: construction, reset, each state's entry (the reference
// trajectory it starts), the gripper command, the impedance gains per state and the 2 ms update.
// What the update takes in from the sensors is in adaptive_grasp_sensing.cpp.
#include "controller/adaptive_grasp_controller.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace twin {
namespace {
Eigen::Isometry3d raised(const Eigen::Isometry3d& X, double dz) {
  Eigen::Isometry3d out = X;
  out.translation().z() += dz;
  return out;
}
}  // namespace

AdaptiveGraspController::AdaptiveGraspController(const MethodFlags& flags, const RobotDescription& robot,
                                                 const ControllerConfig& config)
    : flags_(flags),
      config_(config),
      kin_(robot, config.tcp_frame, config.X_WB),
      impedance_(kin_, config.impedance),
      perception_(config.perception),
      visual_encoder_(std::make_unique<EngineeredVisualEncoder>()),
      tactile_encoder_(std::make_unique<EngineeredTactileEncoder>()),
      alignment_(config.alignment),
      slip_(config.slip),
      grip_(config.grip),
      tokens_(Eigen::MatrixXd::Zero(kVisualTokens, kVisualChannels)),
      tactile_code_(Eigen::VectorXd::Zero(kTactileDim)),
      mask_(Eigen::VectorXd::Zero(kVisualTokens)),
      f_vis_(Eigen::VectorXd::Zero(kSharedDim)),
      s_(Eigen::VectorXd::Zero(kSemanticEmbeddingDim)),
      phi_(Eigen::VectorXd::Zero(kPhiDim)),
      z_(Eigen::VectorXd::Zero(kSharedDim)),
      fused_delay_(kSharedDim, config.fusion_latency_us, config.fusion_period_us) {
  if (!kin_.hasFrame(config.sensor_frame)) {
    throw InputError(robot.source_path, "sensor_frame", "the F/T frame '" + config.sensor_frame + "' is not on the arm chain");
  }
  // The tool the sensor carries (gripper body, fingers, pads) from the robot model, so its weight is
  // removed at the current orientation (wrench_history_encoder.h says why taring is not enough).
  const SubtreeMass tool = subtreeMass(robot, config.sensor_frame);
  ft_.setToolGravity(tool.mass_kg, tool.com_m);
  if (flags_.use_semantics) {
    if (config.prior_table) {
      table_ = config.prior_table;
    } else if (!config.catalog_path.empty()) {
      auto table = std::make_shared<SemanticPriorTable>(SemanticPriorTable::loadCatalog(config.catalog_path));
      if (!config.annotation_path.empty()) table->applyAnnotationsFile(config.annotation_path);
      table_ = table;
    } else {
      throw InputError("", "controller.catalog", std::string("method '") + flags_.name +
                                                    "' needs the semantic prior: set ControllerConfig::prior_table or catalog_path");
    }
  }
}

void AdaptiveGraspController::reset(const GraspTask& task) {
  task_ = task;
  prior_ = (flags_.use_semantics && table_) ? table_->lookup(task.category) : SemanticPriorTable::categoryAgnostic();
  perception_.reserve(task.camera);
  semanticEmbedding(prior_, s_);
  beta_ = fragilityBeta(prior_.tolerance);
  k_expected_ = expectedStiffness_N_m(prior_.youngs_modulus_Pa, config_.nominal_contact_area_m2, 0.06);
  semanticFeatures(prior_, k_expected_, phi_);
  StateMachineSettings sms = config_.state_machine;
  sms.hold_s = task.hold_s;
  sms.regrasp_enabled = sms.regrasp_enabled && flags_.regrasp;
  sm_.reset(sms, 0);
  ft_.reset();
  slip_.reset();
  grip_.reset(0);
  stiffness_.reset(k_expected_);
  impedance_.reset();
  first_ = true;
  has_pad_[0] = has_pad_[1] = false;
  detections_ = 0;
  object_ = PerceivedObject{};
  grasp_ = GraspCandidate{};
  num_candidates_ = 0;
  have_visual_ = have_z_ = false;
  fused_delay_.clear();
  z_.setZero();
  tokens_.setZero();
  roi_ = ImageRoi{};
  f_d_ = f_limit_ = payload_N_ = mass_est_kg_ = 0;
  settle_since_us_ = slip_since_us_ = no_contact_since_us_ = -1;
  contact_seen_ = false;
  diag_ = ControllerDiagnostics{};
  diag_.beta = beta_;
}

void AdaptiveGraspController::enterState(TimeUs now_us) {
  const TrajectorySample ref = traj_.sample(now_us);
  const Eigen::Isometry3d& X_ref = ref.X_WT;
  const double v = config_.move_speed_m_s, w = config_.rot_speed_rad_s;
  switch (sm_.state()) {
    case GraspState::kPerceive:
      detections_ = 0;
      object_.valid = false;
      traj_.hold(X_ref, now_us);
      break;
    case GraspState::kPreGrasp: {
      const OperationRegion region = flags_.use_semantics ? prior_.region : OperationRegion::kBodyCenter;
      num_candidates_ = graspCandidates(object_, region, task_.table_height_m, X_WT_.linear(), config_.grasp_geometry, candidates_);
      grasp_ = candidates_[0];
      if (!grasp_.feasible && num_candidates_ > 1 && candidates_[1].feasible) grasp_ = candidates_[1];
      X_WT_grasp_ = grasp_.X_WT;
      k_expected_ = expectedStiffness_N_m(prior_.youngs_modulus_Pa, config_.nominal_contact_area_m2, grasp_.width_m);
      stiffness_.reset(k_expected_);
      semanticFeatures(prior_, k_expected_, phi_);
      traj_.moveTo(X_ref, raised(X_WT_grasp_, config_.pregrasp_height_m), now_us, v, w, 1.0);
      break;
    }
    case GraspState::kApproach:
      if (flags_.use_ft) ft_.tare();  // still above the object, nothing touching the gripper
      traj_.moveTo(X_ref, X_WT_grasp_, now_us, config_.approach_speed_m_s, w, 0.5);
      break;
    case GraspState::kContact:
      traj_.hold(X_ref, now_us);
      contact_seen_ = false;
      break;
    case GraspState::kLoad:
      stiffness_.setContactWidth(width_m_);
      computeForceTargets();
      // The loop starts from the force the pads feel now, not from f_d: the first f_d rests on a
      // stiffness estimate from a millimetre of closure, and starting the command there squeezed
      // the default ball to 7.6 N (f_d settled at 1.5 N) before the loop could pull it back.
      grip_.reset(flags_.grip == MethodFlags::Grip::kTactileLoop ? std::max(config_.contact_force_N, diag_.f_measured_N) : 0.0);
      break;
    case GraspState::kLift:
      traj_.moveTo(X_ref, raised(X_ref, task_.lift_height_m + config_.lift_margin_m), now_us, config_.lift_speed_m_s, w, 0.5);
      break;
    case GraspState::kHoldTransport: {
      Eigen::Isometry3d X_goal = X_ref;
      X_goal.translation() += config_.transport_offset_m;
      traj_.moveTo(X_ref, X_goal, now_us, config_.lift_speed_m_s, w, 0.2);
      break;
    }
    case GraspState::kPlace: {
      Eigen::Isometry3d X_goal = X_ref;
      X_goal.translation().z() = X_WT_grasp_.translation().z() + config_.place_clearance_m;
      traj_.moveTo(X_ref, X_goal, now_us, config_.approach_speed_m_s, w, 0.5);
      break;
    }
    case GraspState::kRelease:
      traj_.hold(X_ref, now_us);
      break;
    case GraspState::kRetreat:
    case GraspState::kFailed:
      traj_.moveTo(X_ref, raised(X_ref, config_.retreat_height_m), now_us, config_.approach_speed_m_s, w, 0.5);
      break;
    case GraspState::kRegrasp:
      payload_N_ = mass_est_kg_ = 0;
      traj_.moveTo(X_ref, raised(X_ref, config_.pregrasp_height_m), now_us, config_.approach_speed_m_s, w, 0.5);
      break;
    case GraspState::kDone:
      traj_.hold(X_ref, now_us);
      break;
  }
}

GripperCommand AdaptiveGraspController::gripperCommand(TimeUs now_us, const SensorInbox&, double dt_s) {
  GripperCommand g;
  const GraspState s = sm_.state();
  g.max_speed_m_s = config_.close_speed_m_s;
  if (s == GraspState::kContact) {
    g.mode = GripperCommand::Mode::kClose;
    g.force_N = flags_.grip == MethodFlags::Grip::kVisionWidth ? config_.vision_grip_force_N
                : flags_.grip == MethodFlags::Grip::kConstantForce ? config_.classical_grip_force_N
                                                                   : config_.contact_force_N;
    if (flags_.grip == MethodFlags::Grip::kVisionWidth &&
        width_m_ <= std::max(0.0, object_.size_m.y() - config_.vision_squeeze_m)) {
      g.mode = GripperCommand::Mode::kHold;
    }
    return g;
  }
  if (!holdsObject(s)) {
    g.mode = GripperCommand::Mode::kOpen;
    g.force_N = 0;
    return g;
  }
  g.mode = GripperCommand::Mode::kClose;
  switch (flags_.grip) {
    case MethodFlags::Grip::kTactileLoop:
      // Slip only matters once the object hangs from the pads; while it is squeezed on the table the
      // shear follows the squeeze, and boosting on it drove the load past f_d.
      g.force_N = grip_.update(f_d_, f_limit_, diag_.f_measured_N,
                               (s == GraspState::kLift || s == GraspState::kHoldTransport) ? diag_.slip_score : 0.0, dt_s);
      break;
    case MethodFlags::Grip::kOpenLoopSchedule: {
      const double ramp = std::min(1.0, toSeconds(now_us - sm_.stateEntered_us()) / config_.open_loop_ramp_s);
      g.force_N = s == GraspState::kLoad ? std::max(config_.contact_force_N, ramp * f_d_) : f_d_;
      break;
    }
    case MethodFlags::Grip::kConstantForce:
      g.force_N = config_.classical_grip_force_N;
      break;
    case MethodFlags::Grip::kVisionWidth:
      g.force_N = config_.vision_grip_force_N;
      if (width_m_ <= std::max(0.0, object_.size_m.y() - config_.vision_squeeze_m)) g.mode = GripperCommand::Mode::kHold;
      break;
  }
  return g;
}

ImpedanceGains AdaptiveGraspController::gainsFor(GraspState s) const {
  ImpedanceGains gains = config_.free_space_gains;
  if (!flags_.adaptive_impedance) return gains;
  // While the fingers squeeze an object that still rests on the table, a compliant arm lets the
  // object centre itself between the pads instead of being dragged; the more fragile (beta) the
  // object, the softer the arm.
  if (s == GraspState::kContact || s == GraspState::kLoad || s == GraspState::kRelease) {
    const double scale = std::max(config_.contact_stiffness_min_scale, 1.0 - (1.0 - config_.contact_stiffness_min_scale) * beta_);
    gains.K *= scale;
  }
  return gains;
}

ControlCommand AdaptiveGraspController::update(TimeUs now_us, const SensorInbox& inbox) {
  const double dt_s = first_ ? toSeconds(config_.control_period_us) : std::max(1e-6, toSeconds(now_us - last_us_));
  last_us_ = now_us;
  for (int i = 0; i < 6; ++i) q_(i) = inbox.joints.q_rad[i], qd_(i) = inbox.joints.dq_rad_s[i];
  width_m_ = inbox.joints.gripper_width_m;
  gripper_force_N_ = inbox.joints.gripper_force_N;
  X_WT_ = kin_.tipPose(q_);
  X_WS_ = kin_.framePose(q_, config_.sensor_frame);
  if (first_) {
    traj_.hold(X_WT_, now_us);
    StateMachineSettings sms = config_.state_machine;
    sms.hold_s = task_.hold_s;
    sms.regrasp_enabled = sms.regrasp_enabled && flags_.regrasp;
    sm_.reset(sms, now_us);
    next_fusion_us_ = now_us;
    first_ = false;
  }
  ingest(inbox);
  runFusion(now_us);

  // Measured squeeze: the pads' mean normal-force estimate, or the finger motors without pads (or
  // when the pads touch but neither can read depth: a dead LED channel).
  if (flags_.use_gelsight) {
    double f = 0;
    int n = 0, touching = 0;
    for (int k = 0; k < 2; ++k) {
      if (!has_pad_[k] || !pad_msg_[k].in_contact) continue;
      ++touching;
      if (pad_msg_[k].depth_valid) f += pad_msg_[k].normal_force_estimate_N, ++n;
    }
    diag_.f_measured_N = n > 0 ? f / n : (touching > 0 ? gripper_force_N_ : 0.0);
    diag_.f_measured_by_motors = n == 0 && touching > 0;
  } else {
    diag_.f_measured_N = gripper_force_N_;
    diag_.f_measured_by_motors = true;
  }
  const GraspState s = sm_.state();
  if (holdsObject(s)) {
    if (flags_.use_gelsight) stiffness_.update(width_m_, diag_.f_measured_N);
    // Payload: the object's weight once it is off the table (F/T, tared above the object).
    if (flags_.use_ft && (s == GraspState::kLift || s == GraspState::kHoldTransport) &&
        X_WT_.translation().z() > X_WT_grasp_.translation().z() + 0.02) {
      payload_N_ = std::max(0.0, payloadWeight_N(ft_, X_WS_.linear()));
      mass_est_kg_ = payload_N_ / kGravity;
    }
    computeForceTargets();
  }

  const GraspObservations obs = observe(now_us, inbox, dt_s);
  sm_.step(now_us, obs);
  if (sm_.justEntered()) enterState(now_us);

  // Impedance law toward the reference.
  const TrajectorySample ref = traj_.sample(now_us);
  ImpedanceInput in;
  in.q = q_;
  in.qd = qd_;
  in.X_WT_ref = ref.X_WT;
  in.V_ref = ref.V;
  in.A_ref = ref.A;
  in.F_ext = externalWrench_W();
  diag_.F_ext = in.F_ext;
  // f_d: the payload we expect to carry (so the arm does not sag under it) plus the bounded
  // semantic term beta P Phi.
  if (flags_.use_ft && payload_N_ > 0 && (sm_.state() == GraspState::kLift || sm_.state() == GraspState::kHoldTransport)) {
    in.f_d.tail<3>() = Eigen::Vector3d(0, 0, -payload_N_);
  }
  diag_.semantic_wrench.setZero();
  if (flags_.fusion && have_z_) {
    diag_.semantic_wrench = beta_ * fusion_.wrench(z_, config_.semantic_wrench_limits);
    in.f_d += diag_.semantic_wrench;
  }
  const ImpedanceGains gains = gainsFor(sm_.state());
  last_out_ = impedance_.compute(in, gains, dt_s);

  ControlCommand cmd;
  for (int i = 0; i < 6; ++i) cmd.tau_Nm[i] = last_out_.tau_Nm(i);
  cmd.gripper = gripperCommand(now_us, inbox, dt_s);

  // Eq. (4) at the current pose for the trace: the chosen grasp is the semantic contact pose.
  if (grasp_.feasible || num_candidates_ > 0) {
    SemanticContactPose pose{X_WT_grasp_, 1.0};
    Vector6d grad;
    diag_.fusion_energy = fusionEnergy(X_WT_, &pose, 1, gains.K, &grad);
  }
  diag_.state = sm_.state();
  diag_.f_desired_N = f_d_;
  diag_.f_limit_N = f_limit_;
  diag_.f_command_N = cmd.gripper.force_N;
  diag_.stiffness_N_m = flags_.use_gelsight ? stiffness_.stiffness() : k_expected_;
  diag_.payload_N = payload_N_;
  diag_.fusion_ready = have_z_;
  diag_.x_e = last_out_.x_e;
  diag_.xd_e = last_out_.xd_e;
  diag_.K = gains.K;
  diag_.torque_clamped = last_out_.clamped;
  diag_.object = object_;
  diag_.grasp = grasp_;
  diag_.regrasps = sm_.regrasps();
  return cmd;
}

const TransitionLog* transitionLog(const ControlPolicy& policy) {
  const auto* c = dynamic_cast<const AdaptiveGraspController*>(&policy);
  return c ? &c->transitions() : nullptr;
}

}  // namespace twin
