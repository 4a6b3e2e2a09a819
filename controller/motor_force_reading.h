#pragma once
// The squeeze as the gripper's status reads it from the finger motors (sensors/gripper_status.h):
// in whole steps of its CURRENT byte (0.92 N by default), rounded to the nearest, so a reading r
// stands for any true force within half a step of it. The controller's comparisons with such a
// reading allow that half step; a comparison without it can wait for what the reading can never
// show (a 1.3 N squeeze reads 0.92 N, never 0.9 x 1.3 = 1.17 N).
#include <algorithm>
#include <cmath>

namespace twin {

/// Whether the squeeze read as `reading_N` (known to within `half_step_N`) may be at least
/// `threshold_N`. A zero reading never is: it is no squeeze to act on, whatever the threshold.
inline bool mayReachForce(double reading_N, double half_step_N, double threshold_N) {
  return reading_N > 0 && reading_N + half_step_N >= threshold_N;
}

/// Whether the squeeze read as `reading_N` may be within `tolerance_N` of `target_N`: the
/// tolerance, or half a step where that is wider.
inline bool mayBeNearForce(double reading_N, double half_step_N, double target_N, double tolerance_N) {
  return std::abs(reading_N - target_N) <= std::max(tolerance_N, half_step_N);
}

}  // namespace twin
