// AdaptiveGraspController's sensing side: what each 2 ms update takes in before it decides (camera
// frames through perception and the visual encoder, the F/T filter bank, the pads' slip and force,
// the fusion pipeline with its latency), the force targets from the prior and the estimates, and
// the observations the grasp state machine steps on. The decisions are in
// adaptive_grasp_controller.cpp.
#include "controller/adaptive_grasp_controller.h"

#include <algorithm>
#include <cmath>

#include "controller/motor_force_reading.h"

namespace twin {

void AdaptiveGraspController::handleFrame(const CameraFrameMsg& frame) {
  const bool perceiving = sm_.state() == GraspState::kPerceive;
  if (perceiving) {
    const PerceivedObject& seen = perception_.process(frame, task_.table_height_m);
    if (seen.valid) {
      // Average the consecutive detections (axes sign-aligned: an axis and its negative agree).
      if (detections_ == 0) {
        object_ = seen;
      } else {
        const double w = 1.0 / (detections_ + 1);
        const Eigen::Vector2d axis = seen.major_axis_W.dot(object_.major_axis_W) < 0 ? Eigen::Vector2d(-seen.major_axis_W) : seen.major_axis_W;
        object_.p_WO_m += w * (seen.p_WO_m - object_.p_WO_m);
        object_.size_m += w * (seen.size_m - object_.size_m);
        object_.top_z_m += w * (seen.top_z_m - object_.top_z_m);
        object_.major_axis_W = (object_.major_axis_W + w * (axis - object_.major_axis_W)).normalized();
        object_.u_min = seen.u_min, object_.u_max = seen.u_max, object_.v_min = seen.v_min, object_.v_max = seen.v_max;
        object_.num_points = seen.num_points;
      }
      ++detections_;
    }
  }
  if (!flags_.fusion) return;
  // The feature grid covers a square around the object (1.5 x its pixel box), or the image centre.
  const CameraIntrinsics& in = frame.intrinsics;
  if (object_.valid) {
    const int side = std::max(64, static_cast<int>(1.5 * std::max(object_.u_max - object_.u_min, object_.v_max - object_.v_min)));
    roi_ = ImageRoi{(object_.u_min + object_.u_max - side) / 2, (object_.v_min + object_.v_max - side) / 2, side};
  } else {
    const int side = std::min(in.width_px, in.height_px);
    roi_ = ImageRoi{(in.width_px - side) / 2, (in.height_px - side) / 2, side};
  }
  roi_intrinsics_ = in;
  roi_X_WC_ = frame.X_WC;
  visual_encoder_->encode(frame, roi_, VisualContext{task_.table_height_m}, tokens_);
  have_visual_ = true;
}

void AdaptiveGraspController::ingest(const SensorInbox& inbox) {
  if (flags_.use_ft) {
    for (const WrenchMsg& w : inbox.wrenches) ft_.update(w, X_WS_.linear());
  }
  if (flags_.use_gelsight) {
    for (const TactileMsg& t : inbox.tactile) {
      if (t.finger < 0 || t.finger > 1) continue;
      pad_msg_[t.finger] = t;  // reuses the vectors' capacity after the first message
      has_pad_[t.finger] = true;
      slip_.update(t);
    }
  }
  for (const CameraFrameMsg& f : inbox.frames) handleFrame(f);
}

void AdaptiveGraspController::runFusion(TimeUs now_us) {
  // A code fused now with no latency is the one used now; every code is used once it is due.
  if (flags_.fusion && now_us >= next_fusion_us_) fuseNow(now_us);
  if (fused_delay_.release(now_us, z_)) have_z_ = true;
}

void AdaptiveGraspController::fuseNow(TimeUs now_us) {
  next_fusion_us_ = now_us + config_.fusion_period_us;
  TactileInputs inputs;
  for (int f = 0; f < 2; ++f) inputs.pad[f] = (flags_.use_gelsight && has_pad_[f]) ? &pad_msg_[f] : nullptr;
  inputs.ft = flags_.use_ft ? &ft_ : nullptr;
  tactile_encoder_->encode(inputs, tactile_code_);
  if (have_visual_) {
    PadContact pads[2];
    for (int f = 0; f < 2; ++f) {
      if (!inputs.pad[f]) continue;
      pads[f].in_contact = inputs.pad[f]->in_contact;
      pads[f].centroid_mm = inputs.pad[f]->contact_centroid_mm;
      pads[f].area_mm2 = inputs.pad[f]->contact_area_mm2;
    }
    contactMask(X_WT_, width_m_, pads, roi_intrinsics_, roi_X_WC_, roi_, mask_);
    alignment_.align(tokens_, tactile_code_, mask_, f_vis_);
  } else {
    f_vis_.setZero();
  }
  fusion_.fuse(f_vis_, tactile_code_, s_, phi_, fused_delay_.queue(now_us));
}

void AdaptiveGraspController::computeForceTargets() {
  const double w0 = stiffness_.hasContact() ? stiffness_.contactWidth() : std::max(grasp_.width_m, 0.01);
  const bool sensed = flags_.use_gelsight;
  const double k = sensed ? stiffness_.stiffness() : expectedStiffness_N_m(prior_.youngs_modulus_Pa, config_.nominal_contact_area_m2, w0);
  const StrainBand band = allowedCompressiveStrain(prior_.tolerance);
  // Target strain: a fraction of the band's lower edge, the strain the object is declared to survive
  // for certain. The band's top is the damage limit (f_limit below), never a target: the prior's
  // stiffness can be off by the catalog's 2-4x spread, and under a force target the strain scales
  // with 1/k. For very_low objects (lower edge 0) the hold force alone sets f_d.
  const double strain = config_.squeeze_fraction * band.lo;
  const double f_squeeze = k * strain * w0;
  // Mass: measured after lift-off; before that, the perceived box volume half-filled at the
  // nominal density (a deliberately rough guess that only sets a floor on the force).
  const double volume = object_.valid ? object_.size_m.prod() : 1e-4;
  const double mass = mass_est_kg_ > 0 ? mass_est_kg_ : 0.5 * volume * prior_.density_kg_m3;
  const double f_hold = config_.hold_safety_factor * mass * kGravity / (2 * std::max(prior_.friction, 0.05));
  double area = config_.nominal_contact_area_m2;
  if (sensed) {
    double a = 0;
    int n = 0;
    for (int f = 0; f < 2; ++f) {
      if (has_pad_[f] && pad_msg_[f].in_contact) a += pad_msg_[f].contact_area_mm2 * 1e-6, ++n;
    }
    if (n > 0 && a > 0) area = a / n;
  }
  double limit = std::min(config_.max_grip_force_N, k * band.hi * w0);
  if (prior_.contact_pressure_limit_kPa > 0) limit = std::min(limit, prior_.contact_pressure_limit_kPa * 1e3 * area);
  f_limit_ = std::max(limit, config_.grip.min_force_N);
  const double bias = 1.0 + config_.regrasp_force_increase * sm_.regrasps();
  f_d_ = std::min(bias * std::max({f_squeeze, f_hold, config_.min_grip_force_N}), f_limit_);
}

Vector6d AdaptiveGraspController::externalWrench_W() const {
  Vector6d F = Vector6d::Zero();
  if (!flags_.use_ft || !ft_.tared()) return F;
  const Vector6d w_S = ft_.taredWrench_S(0);
  const Eigen::Matrix3d& R = X_WS_.linear();
  const Eigen::Vector3d f_W = R * w_S.head<3>();
  const Eigen::Vector3d m_flange_W = R * w_S.tail<3>();
  F.head<3>() = m_flange_W + (X_WS_.translation() - X_WT_.translation()).cross(f_W);  // moment about the tcp
  F.tail<3>() = f_W;
  return F;
}

GraspObservations AdaptiveGraspController::observe(TimeUs now_us, const SensorInbox& inbox, double) {
  GraspObservations o;
  const GraspState s = sm_.state();
  o.object_perceived = detections_ >= config_.perception_frames && object_.valid;
  const TrajectorySample ref = traj_.sample(now_us);
  o.at_target = ref.done && last_out_.x_e.tail<3>().norm() < config_.at_target_tolerance_m;
  const double open_w = std::min(kOpenWidth_m - 0.003, std::max(grasp_.width_m, stiffness_.contactWidth()) + 0.015);
  o.gripper_open = width_m_ >= open_w;
  bool pad_contact[2] = {false, false};
  if (flags_.use_gelsight) {
    for (int f = 0; f < 2; ++f) pad_contact[f] = has_pad_[f] && pad_msg_[f].in_contact;
    o.contact_any = pad_contact[0] || pad_contact[1];
    o.contact_both = pad_contact[0] && pad_contact[1];
  } else {
    // Without pads: the finger motors' effort (the gripper's status) shows contact: a reading above
    // zero that, within its half step, reaches 0.8 of the closing force (a 1.2 N close reads 0.92 N).
    const bool pressing =
        mayReachForce(inbox.joints.gripper_force_N, 0.5 * config_.gripper_force_step_N, 0.8 * config_.contact_force_N) &&
        width_m_ < kOpenWidth_m - 0.002;
    o.contact_any = o.contact_both = (s == GraspState::kContact || holdsObject(s)) && pressing;
  }
  if (o.contact_both) contact_seen_ = true;
  // Lost contact: both pads off for 50 ms, or (without pads) fingers closed on nothing.
  if (holdsObject(s) && contact_seen_) {
    const bool none = flags_.use_gelsight ? !(pad_contact[0] || pad_contact[1]) : width_m_ < 0.002;
    if (none) {
      if (no_contact_since_us_ < 0) no_contact_since_us_ = now_us;
    } else {
      no_contact_since_us_ = -1;
    }
    o.contact_lost = none && now_us - no_contact_since_us_ >= 50000;
  }
  // Slip failure: sustained slip beyond the limit while lifting or holding.
  diag_.slip_score = flags_.use_gelsight ? slip_.score() : 0.0;
  if ((s == GraspState::kLift || s == GraspState::kHoldTransport) && diag_.slip_score > config_.slip_failure_score) {
    if (slip_since_us_ < 0) slip_since_us_ = now_us;
    o.slip_failure = toSeconds(now_us - slip_since_us_) >= config_.slip_failure_s;
  } else {
    slip_since_us_ = -1;
  }
  // Force settled at f_d.
  // Read by the motors (no pads, or a dead LED channel), the force is known to half a step only.
  const double measured = diag_.f_measured_N;
  const double half_step = diag_.f_measured_by_motors ? 0.5 * config_.gripper_force_step_N : 0.0;
  bool settled = false;
  switch (flags_.grip) {
    case MethodFlags::Grip::kTactileLoop:
      settled = o.contact_both && mayBeNearForce(measured, half_step, grip_.target(),
                                                 config_.force_settle_tolerance * std::max(grip_.target(), 0.1));
      break;
    case MethodFlags::Grip::kOpenLoopSchedule:
      settled = toSeconds(now_us - sm_.stateEntered_us()) >= config_.open_loop_ramp_s;
      break;
    case MethodFlags::Grip::kConstantForce:
      settled = mayReachForce(measured, half_step, 0.9 * config_.classical_grip_force_N);
      break;
    case MethodFlags::Grip::kVisionWidth:
      settled = width_m_ <= std::max(0.0, object_.size_m.y() - config_.vision_squeeze_m) + 0.0005 ||
                mayReachForce(measured, half_step, 0.9 * config_.vision_grip_force_N);
      break;
  }
  if (s == GraspState::kLoad && settled) {
    if (settle_since_us_ < 0) settle_since_us_ = now_us;
    o.force_reached = toSeconds(now_us - settle_since_us_) >= config_.force_settle_s;
  } else {
    settle_since_us_ = -1;
  }
  // Placed: the table takes the load back (F/T) once the descent is under way.
  o.placed = s == GraspState::kPlace && flags_.use_ft && payload_N_ > 0.2 &&
             payloadWeight_N(ft_, X_WS_.linear()) < 0.3 * payload_N_ && toSeconds(now_us - sm_.stateEntered_us()) > 0.3;
  return o;
}

}  // namespace twin
