#include "controller/wrench_history_encoder.h"

#include <algorithm>
#include <cmath>

namespace twin {

void WrenchHistoryEncoder::reset() {
  has_data_ = tared_ = false;
  prev_us_ = 0;
  for (Vector6d& h : h_) h.setZero();
  tare_.setZero();
}

void WrenchHistoryEncoder::setToolGravity(double mass_kg, const Eigen::Vector3d& com_S_m) {
  tool_mass_kg_ = mass_kg;
  tool_com_S_ = com_S_m;
}

void WrenchHistoryEncoder::update(const WrenchMsg& msg, const Eigen::Matrix3d& R_WS) {
  // The tool's weight pulls the sensor along -z_W; its moment about S acts at the tool's COM.
  constexpr double kGravity_m_s2 = 9.81;
  const Eigen::Vector3d f_tool_S = R_WS.transpose() * Eigen::Vector3d(0, 0, -tool_mass_kg_ * kGravity_m_s2);
  Vector6d x;
  x << msg.force_S_N - f_tool_S, msg.torque_S_Nm - tool_com_S_.cross(f_tool_S);
  if (!has_data_) {
    for (Vector6d& h : h_) h = x;  // start at the first sample, not at zero (no fake transient)
    has_data_ = true;
    prev_us_ = msg.capture_us;
    return;
  }
  const double dt = msg.capture_us > prev_us_ ? toSeconds(msg.capture_us - prev_us_) : 0.0;
  prev_us_ = std::max(prev_us_, msg.capture_us);
  for (int k = 0; k < kNumScales; ++k) {
    const double a = 1.0 - std::exp(-dt / kTimeConstants_s[k]);
    h_[k] += a * (x - h_[k]);
  }
}

void WrenchHistoryEncoder::tare() {
  tare_ = h_[kNumScales - 1];
  tared_ = has_data_;
}

Vector6d WrenchHistoryEncoder::taredWrench_S(int scale) const { return h_[scale] - tare_; }

void WrenchHistoryEncoder::encode(double* code) const {
  Vector6d scale;
  scale << Eigen::Vector3d::Constant(1.0 / kForceScale_N), Eigen::Vector3d::Constant(1.0 / kTorqueScale_Nm);
  int i = 0;
  for (int k = 0; k < kNumScales; ++k) {
    const Vector6d w = taredWrench_S(k).cwiseProduct(scale);
    for (int j = 0; j < 6; ++j) code[i++] = w(j);
  }
  for (int k = 0; k + 1 < kNumScales; ++k) {
    const Vector6d d = (h_[k] - h_[k + 1]).cwiseProduct(scale);
    for (int j = 0; j < 6; ++j) code[i++] = d(j);
  }
  code[i++] = taredWrench_S(0).head<3>().norm() / kForceScale_N;
  code[i++] = taredWrench_S(kNumScales - 1).head<3>().norm() / kForceScale_N;
}

double payloadWeight_N(const WrenchHistoryEncoder& encoder, const Eigen::Matrix3d& R_WS) {
  // The load pulls the flange down: the force it exerts on the sensor points along -z_W.
  return -(R_WS * encoder.taredWrench_S(WrenchHistoryEncoder::kNumScales - 1).head<3>()).z();
}

}  // namespace twin
