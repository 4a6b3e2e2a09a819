#include "sim/scripted_grasp.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace twin {
namespace {

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10 + x * (-15 + 6 * x));  // quintic: zero velocity and acceleration at both ends
}

Eigen::Isometry3d raised(const Eigen::Isometry3d& X, double dz) {
  Eigen::Isometry3d Y = X;
  Y.translation().z() += dz;
  return Y;
}

// Joint-space bandwidth of the PD loop: gains are scaled by the diagonal of the mass matrix so that
// every joint responds at about this natural frequency and damping ratio.
constexpr double kNaturalFrequency_rad_s = 2 * M_PI * 8.0;
constexpr double kDampingRatio = 0.9;

}  // namespace

const char* phaseName(GraspPhase p) {
  switch (p) {
    case GraspPhase::kMove: return "move";
    case GraspPhase::kApproach: return "approach";
    case GraspPhase::kClose: return "close";
    case GraspPhase::kLift: return "lift";
    case GraspPhase::kHold: return "hold";
    case GraspPhase::kPlace: return "place";
    case GraspPhase::kRelease: return "release";
    case GraspPhase::kDone: return "done";
  }
  return "?";
}

ScriptedGrasp::ScriptedGrasp(const ArmKinematics& kinematics, const GraspPlan& plan, const Eigen::Isometry3d& X_WO)
    : kin_(kinematics), plan_(plan) {
  // Tool z points down (approach), tool y (finger closing) along the object's y axis.
  const Eigen::Matrix3d R_WO = X_WO.linear();
  const Eigen::Vector3d z_T = -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y_T = R_WO.col(1);
  X_WT_grasp_ = Eigen::Isometry3d::Identity();
  X_WT_grasp_.linear().col(0) = y_T.cross(z_T);
  X_WT_grasp_.linear().col(1) = y_T;
  X_WT_grasp_.linear().col(2) = z_T;
  X_WT_grasp_.translation() = X_WO.translation();
  // A conventional elbow-up, wrist-down seed for the UR5e in the base frame used here.
  Vector6d seed;
  seed << 0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0;
  q_pre_ = solveIk(raised(X_WT_grasp_, plan.pregrasp_height_m), seed);
  q_home_ = solveIk(raised(X_WT_grasp_, plan.pregrasp_height_m + 0.08), q_pre_);
  q_desired_prev_ = q_home_;
  X_WT_planned_ = kin_.tipPose(q_home_);
}

Vector6d ScriptedGrasp::solveIk(const Eigen::Isometry3d& X_WT, const Vector6d& seed) const {
  const IkResult r = kin_.inverseKinematics(X_WT, seed);
  if (!r.success)
    throw InputError("", "object.position_xy_m",
                     "the grasp pose at (" + numberForMessage(X_WT.translation().x()) + ", " +
                         numberForMessage(X_WT.translation().y()) + ", " + numberForMessage(X_WT.translation().z()) +
                         ") m is out of the arm's reach (IK residual " + numberForMessage(r.position_error_m) + " m)");
  return r.q;
}

double ScriptedGrasp::phaseStart(GraspPhase p) const {
  const double d[] = {plan_.move_s, plan_.approach_s, plan_.close_s, plan_.lift_s,
                      plan_.hold_s, plan_.place_s,    plan_.release_s};
  double t = 0;
  for (int i = 0; i < static_cast<int>(p) && i < 7; ++i) t += d[i];
  return t;
}

ArmCommand ScriptedGrasp::update(double t_s, const Vector6d& q, const Vector6d& dq) {
  // Which phase, and how far into it.
  int k = 0;
  while (k < 7 && t_s >= phaseStart(static_cast<GraspPhase>(k + 1))) ++k;
  phase_ = static_cast<GraspPhase>(k);
  const double start = phaseStart(phase_);
  const double length = phaseStart(static_cast<GraspPhase>(std::min(k + 1, 7))) - start;
  const double s = length > 0 ? smoothstep((t_s - start) / length) : 1.0;

  ArmCommand cmd;
  Vector6d q_d = q_desired_prev_;
  const Eigen::Isometry3d X_lift = raised(X_WT_grasp_, plan_.lift_height_m);
  switch (phase_) {
    case GraspPhase::kMove:
      q_d = q_home_ + s * (q_pre_ - q_home_);
      break;
    case GraspPhase::kApproach:
      q_d = solveIk(raised(X_WT_grasp_, (1 - s) * plan_.pregrasp_height_m), q_desired_prev_);
      break;
    case GraspPhase::kClose: q_d = q_desired_prev_; break;
    case GraspPhase::kLift: q_d = solveIk(raised(X_WT_grasp_, s * plan_.lift_height_m), q_desired_prev_); break;
    case GraspPhase::kHold: q_d = q_desired_prev_; break;
    case GraspPhase::kPlace: q_d = solveIk(raised(X_lift, -s * plan_.lift_height_m), q_desired_prev_); break;
    case GraspPhase::kRelease:
    case GraspPhase::kDone: q_d = q_desired_prev_; break;
  }
  cmd.gripper_close = phase_ >= GraspPhase::kClose && phase_ <= GraspPhase::kPlace;
  cmd.grip_force_N = plan_.grasp_force_N;
  cmd.close_speed_m_s = plan_.close_speed_m_s;

  const double dt = have_prev_ ? t_s - t_prev_ : 0.0;
  const Vector6d dq_d = dt > 0 ? Vector6d((q_d - q_desired_prev_) / dt) : Vector6d::Zero();
  const Eigen::Vector3d g_W(0, 0, -9.81);
  const Matrix6d M = kin_.massMatrix(q);
  Vector6d tau = kin_.gravityTorques(q, g_W) + kin_.coriolisTorques(q, dq);
  for (int i = 0; i < 6; ++i) {
    const double m = M(i, i);
    const double kp = m * kNaturalFrequency_rad_s * kNaturalFrequency_rad_s;
    const double kd = 2 * kDampingRatio * m * kNaturalFrequency_rad_s;
    tau[i] += kp * (q_d[i] - q[i]) + kd * (dq_d[i] - dq[i]);
  }
  cmd.tau_Nm = tau;
  cmd.q_desired = q_d;
  X_WT_planned_ = kin_.tipPose(q_d);
  q_desired_prev_ = q_d;
  t_prev_ = t_s;
  have_prev_ = true;
  return cmd;
}

}  // namespace twin
