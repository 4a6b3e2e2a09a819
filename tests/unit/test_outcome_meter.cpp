// OutcomeMeter's verdict: a trial that never reached the hold fails with that reason, and one
// whose object fell off the table says so after it (the runner ends the trial at the fall).
#include <gtest/gtest.h>

#include "sim/grasp_scene.h"
#include "sim/outcome_meter.h"

using namespace twin;

TEST(OutcomeMeter, AFallOffTheTableIsAddedToTheFailuresReason) {
  const GraspPlan plan;
  const ResolvedObject object;  // no damage rule
  EpisodeSummary plain, fell;
  OutcomeMeter(0.03).finish(plan, object, plain);
  EXPECT_FALSE(plain.success);
  EXPECT_EQ(plain.failure_reason, "never reached the hold");
  OutcomeMeter meter(0.03);
  meter.objectFellOffTable(6.909);
  meter.finish(plan, object, fell);
  EXPECT_FALSE(fell.success);
  EXPECT_FALSE(fell.sim_failure);
  EXPECT_EQ(fell.failure_reason, "never reached the hold; the object fell off the table at t = 6.909 s");
}
