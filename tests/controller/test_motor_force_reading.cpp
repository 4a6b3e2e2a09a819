// The controller's comparisons with a squeeze read in the gripper status's steps
// (controller/motor_force_reading.h): a reading stands for any force within half a step of it.
#include <gtest/gtest.h>

#include "controller/motor_force_reading.h"

using namespace twin;

namespace {
constexpr double kStep_N = 235.0 / 255;  // the 2F-85's CURRENT byte, sensors/gripper_status.h
constexpr double kHalf_N = 0.5 * kStep_N;
}  // namespace

TEST(MotorForceReading, AReadingMayReachWhatItsHalfStepReaches) {
  // A 1.2 N close reads one step, 0.92 N: it may be 0.8 x 1.2 = 0.96 N (counts as pressing).
  EXPECT_TRUE(mayReachForce(kStep_N, kHalf_N, 0.8 * 1.2));
  EXPECT_FALSE(mayReachForce(kStep_N, 0.0, 0.8 * 1.2)) << "read as exact, it falls short";
  // A 1.3 N squeeze reads 0.92 N, which may be 0.9 x 1.3 = 1.17 N; 2 N reads 1.84 N, not 0.9 x 3 N.
  EXPECT_TRUE(mayReachForce(kStep_N, kHalf_N, 0.9 * 1.3));
  EXPECT_FALSE(mayReachForce(2 * kStep_N, kHalf_N, 0.9 * 3.0));
  // A zero reading is no squeeze, whatever the threshold below its half step.
  EXPECT_FALSE(mayReachForce(0.0, kHalf_N, 0.4));
  EXPECT_TRUE(mayReachForce(0.4, 0.0, 0.4)) << "an exact reading at the threshold reaches it";
}

TEST(MotorForceReading, AReadingMayBeNearATargetWithinItsHalfStepOrTheTolerance) {
  EXPECT_TRUE(mayBeNearForce(2 * kStep_N, kHalf_N, 2.2, 0.22));    // 1.84 N read for 2.2 N: within 0.46 N
  EXPECT_FALSE(mayBeNearForce(2 * kStep_N, 0.0, 2.2, 0.22));       // exact: 0.36 N off, beyond 10 %
  EXPECT_FALSE(mayBeNearForce(2 * kStep_N, kHalf_N, 2.4, 0.24));   // 0.56 N off: beyond both
  EXPECT_TRUE(mayBeNearForce(10.0, kHalf_N, 10.9, 1.09)) << "where the tolerance is wider, it holds";
}
