#include "controller/learned_policy.h"

#include "core/error.h"

namespace twin {

LearnedPolicyController::LearnedPolicyController(std::unique_ptr<LearnedGraspPolicy> policy,
                                                 const RobotDescription& robot, const ControllerConfig& config)
    : policy_(std::move(policy)),
      config_(config),
      kin_(robot, config.tcp_frame, config.X_WB),
      impedance_(kin_, config.impedance),
      tokens_(Eigen::MatrixXd::Zero(kVisualTokens, kVisualChannels)),
      code_(Eigen::VectorXd::Zero(kTactileDim)) {
  if (!policy_) throw InputError("", "policy", "a learned policy plug-in is required (got none)");
  if (!kin_.hasFrame(config.sensor_frame)) {
    throw InputError(robot.source_path, "sensor_frame", "the F/T frame '" + config.sensor_frame + "' is not on the arm chain");
  }
  const SubtreeMass tool = subtreeMass(robot, config.sensor_frame);  // weight removed at every orientation
  ft_.setToolGravity(tool.mass_kg, tool.com_m);
}

void LearnedPolicyController::reset(const GraspTask& task) {
  task_ = task;
  policy_->reset(task);
  impedance_.reset();
  ft_.reset();
  has_pad_[0] = has_pad_[1] = has_visual_ = done_ = false;
  last_us_ = -1;
}

ControlCommand LearnedPolicyController::update(TimeUs now_us, const SensorInbox& inbox) {
  const double dt = last_us_ < 0 ? toSeconds(config_.control_period_us) : toSeconds(now_us - last_us_);
  last_us_ = now_us;
  PolicyObservation obs;
  for (int i = 0; i < 6; ++i) obs.q(i) = inbox.joints.q_rad[i], obs.qd(i) = inbox.joints.dq_rad_s[i];
  const Eigen::Matrix3d R_WS = kin_.framePose(obs.q, config_.sensor_frame).linear();
  for (const WrenchMsg& w : inbox.wrenches) ft_.update(w, R_WS);
  for (const TactileMsg& t : inbox.tactile) {
    if (t.finger == 0 || t.finger == 1) pads_[t.finger] = t, has_pad_[t.finger] = true;
  }
  for (const CameraFrameMsg& f : inbox.frames) {
    visual_.encode(f, ImageRoi{}, VisualContext{task_.table_height_m}, tokens_);
    has_visual_ = true;
  }
  TactileInputs ti;
  for (int k = 0; k < 2; ++k) ti.pad[k] = has_pad_[k] ? &pads_[k] : nullptr;
  ti.ft = &ft_;
  tactile_.encode(ti, code_);
  obs.now_us = now_us;
  obs.inbox = &inbox;
  obs.X_WT = kin_.tipPose(obs.q);
  obs.visual_tokens = has_visual_ ? &tokens_ : nullptr;
  obs.tactile_code = &code_;
  const PolicyAction a = policy_->act(obs);
  done_ = a.done;
  ImpedanceInput in;
  in.q = obs.q;
  in.qd = obs.qd;
  in.X_WT_ref = a.X_WT_target;
  const ImpedanceOutput out = impedance_.compute(in, config_.free_space_gains, dt);
  ControlCommand cmd;
  for (int i = 0; i < 6; ++i) cmd.tau_Nm[i] = out.tau_Nm(i);
  cmd.gripper = a.gripper;
  return cmd;
}

}  // namespace twin
