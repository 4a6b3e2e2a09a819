#pragma once
// The F/T stream's recurrent encoder and external-load estimate. The paper encodes the wrench
// history with a recurrent network; untrained here, the default is a GRU-style filter bank with
// FIXED weights: each unit is h <- h + a (x - h) with a = 1 - exp(-dt / tau), i.e. a GRU cell whose
// update gate is the constant a, whose reset gate is 1 and whose candidate is the input. Three time
// constants (10, 50, 250 ms) and the differences of neighbouring ones (band-pass: onsets of
// contact, slip bursts, collisions) form a 32-d code. Every sample first has the tool's own weight
// removed at the sensor's current orientation (the tool's mass and centre of mass come from the
// robot model); taring before contact then removes the sensor bias. Taring alone would remove the
// weight only at the tare orientation: any later tilt of the wrist would read as an external load,
// and an impedance law that complies with that phantom load tilts the wrist further (measured: 1°
// to 116° in 4 s of approach before this compensation existed).
#include <Eigen/Core>
#include <array>

#include "core/messages.h"

namespace twin {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class WrenchHistoryEncoder {
 public:
  static constexpr int kNumScales = 3;
  static constexpr int kCodeDim = 32;
  static constexpr std::array<double, kNumScales> kTimeConstants_s = {0.010, 0.050, 0.250};
  static constexpr double kForceScale_N = 5.0;     ///< code = force / this
  static constexpr double kTorqueScale_Nm = 0.5;   ///< code = torque / this

  void reset();
  /// The tool the sensor carries: mass (kg) and centre of mass in S (m). Default: none.
  void setToolGravity(double mass_kg, const Eigen::Vector3d& com_S_m);
  /// One F/T sample (sensor frame S) and the sensor's orientation R_WS when it was taken.
  void update(const WrenchMsg& msg, const Eigen::Matrix3d& R_WS);
  /// Zero the load estimate at the current slow state (call with nothing touching the gripper).
  void tare();
  bool tared() const { return tared_; }
  bool hasData() const { return has_data_; }
  /// Filtered wrench minus tare, [f_S (N); tau_S (N m)], at time-constant index 0..2.
  Vector6d taredWrench_S(int scale) const;
  /// 32-d code: 18 filtered tared wrench components (3 scales), 12 band-pass differences
  /// (scale 0 - 1, scale 1 - 2), |f| at the fastest and slowest scale; scaled by kForceScale_N /
  /// kTorqueScale_Nm.
  void encode(double* code32) const;

 private:
  bool has_data_ = false, tared_ = false;
  TimeUs prev_us_ = 0;
  std::array<Vector6d, kNumScales> h_{};
  Vector6d tare_ = Vector6d::Zero();
  double tool_mass_kg_ = 0;
  Eigen::Vector3d tool_com_S_ = Eigen::Vector3d::Zero();
};

/// The load hanging from the gripper after taring: its weight along -z_W (N) from the slow
/// tared force rotated into W (R_WS: sensor frame orientation, from the flange FK).
double payloadWeight_N(const WrenchHistoryEncoder& encoder, const Eigen::Matrix3d& R_WS);

}  // namespace twin
