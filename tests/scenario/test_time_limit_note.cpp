// What a closed-loop summary says when the time limit ends a trial (noteTimeLimit): the limit is
// named before the outcome's reason for a failure, and a success keeps an empty failure_reason
// even when the limit caught the controller while placing (it printed "success=true (controller
// did not finish within 16 s (in place); )" before).
#include <gtest/gtest.h>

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
  noteTimeLimit(s, false, 25);
  EXPECT_EQ(s.failure_reason, "controller did not finish within 25 s (in perceive); never reached the hold");
  s = ended(false, "", "approach");
  noteTimeLimit(s, false, 0.3);
  EXPECT_EQ(s.failure_reason, "controller did not finish within 0.3 s (in approach)");
}

TEST(TimeLimitNote, ASuccessAFinishedControllerAndASimulationFailureAreLeftAsTheyAre) {
  EpisodeSummary s = ended(true, "", "place");
  noteTimeLimit(s, false, 16);
  EXPECT_EQ(s.failure_reason, "");
  s = ended(false, "object not held by both pads at the end of the hold", "done");
  noteTimeLimit(s, true, 25);
  EXPECT_EQ(s.failure_reason, "object not held by both pads at the end of the hold");
  s = ended(false, "node 29 escaped the workspace", "lift");
  s.sim_failure = true;
  noteTimeLimit(s, false, 25);
  EXPECT_EQ(s.failure_reason, "node 29 escaped the workspace");
}
