// How a closed-loop trial's end is reported. noteTimeLimit: the limit is
// named before the outcome's reason for a failure, and a success keeps an empty failure_reason
// even when the limit caught the controller while placing (it printed "success=true (controller
// did not finish within 16 s (in place); )" before). nonFiniteCommand: the commands the runner
// refuses. noteControllerGaveUp: a failure says why the controller gave up (the outcome's
// reason alone said "never reached the hold" when the camera was off and nothing was perceived).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "apps/trial/closed_loop_trial.h"

using namespace twin;

namespace {
EpisodeSummary ended(bool success, const std::string& reason, const std::string& state) {
  EpisodeSummary s;
  s.success = success;
  s.failure_reason = reason;
  s.final_state = state;
  return s;
}
}  // namespace

TEST(TimeLimitNote, AFailureNamesTheLimitAndKeepsItsOwnReason) {
  EpisodeSummary s = ended(false, "never reached the hold", "perceive");
  noteTimeLimit(s, true, 25);
  EXPECT_EQ(s.failure_reason, "controller did not finish within 25 s (in perceive); never reached the hold");
  s = ended(false, "", "approach");
  noteTimeLimit(s, true, 0.3);
  EXPECT_EQ(s.failure_reason, "controller did not finish within 0.3 s (in approach)");
}

TEST(TimeLimitNote, ASuccessATrialEndedOtherwiseAndASimulationFailureAreLeftAsTheyAre) {
  EpisodeSummary s = ended(true, "", "place");
  noteTimeLimit(s, true, 16);
  EXPECT_EQ(s.failure_reason, "");
  s = ended(false, "object not held by both pads at the end of the hold", "done");
  noteTimeLimit(s, false, 25);  // ended before the limit: the controller finished, or the object fell
  EXPECT_EQ(s.failure_reason, "object not held by both pads at the end of the hold");
  s = ended(false, "node 29 escaped the workspace", "lift");
  s.sim_failure = true;
  noteTimeLimit(s, true, 25);
  EXPECT_EQ(s.failure_reason, "node 29 escaped the workspace");
}

// The runner's check on each command it passes to the robot (a NaN torque stays NaN through the
// effort clamp and blows the arm up a step later).
TEST(NonFiniteCommand, NamesTheJointOrTheGripperAndPassesFiniteCommands) {
  ControlCommand c;
  EXPECT_EQ(nonFiniteCommand(c), "");
  c.tau_Nm[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(nonFiniteCommand(c), "a non-finite torque on joint 2 (inf N m)");
  c.tau_Nm[1] = 1e300;  // finite: the effort clamp takes it
  c.gripper.force_N = std::nan("");
  EXPECT_EQ(nonFiniteCommand(c), "a non-finite grip force or closing speed");
}

namespace {
TransitionLog logEndingIn(GraspState to, const char* reason) {
  TransitionLog log;
  log.push({fromSeconds(0.118), GraspState::kPerceive, GraspState::kPreGrasp, "object perceived"});
  log.push({fromSeconds(3.0), GraspState::kPreGrasp, to, reason});
  return log;
}
}  // namespace

TEST(ControllerGaveUpNote, AFailureSaysWhenAndWhyTheControllerGaveUp) {
  const TransitionLog log = logEndingIn(GraspState::kFailed, "timeout");
  EpisodeSummary s = ended(false, "never reached the hold", "failed");
  noteControllerGaveUp(s, &log);
  EXPECT_EQ(s.failure_reason, "never reached the hold; the controller gave up at t = 3 s (pre_grasp->failed: timeout)");
  s = ended(false, "", "failed");
  noteControllerGaveUp(s, &log);
  EXPECT_EQ(s.failure_reason, "the controller gave up at t = 3 s (pre_grasp->failed: timeout)");
}

TEST(ControllerGaveUpNote, OtherEndingsAreLeftAsTheyAre) {
  const TransitionLog failed = logEndingIn(GraspState::kFailed, "timeout");
  EpisodeSummary s = ended(true, "", "failed");  // held through the hold, then failed while placing
  noteControllerGaveUp(s, &failed);
  EXPECT_EQ(s.failure_reason, "");
  s = ended(false, "node 29 escaped the workspace", "failed");
  s.sim_failure = true;
  noteControllerGaveUp(s, &failed);
  EXPECT_EQ(s.failure_reason, "node 29 escaped the workspace");
  const TransitionLog running = logEndingIn(GraspState::kApproach, "above the grasp");
  s = ended(false, "never reached the hold", "approach");
  noteControllerGaveUp(s, &running);
  EXPECT_EQ(s.failure_reason, "never reached the hold");
  noteControllerGaveUp(s, nullptr);  // a learned policy keeps no transition log
  EXPECT_EQ(s.failure_reason, "never reached the hold");
  const TransitionLog empty;
  noteControllerGaveUp(s, &empty);
  EXPECT_EQ(s.failure_reason, "never reached the hold");
}
