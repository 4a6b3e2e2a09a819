// OutcomeMeter's verdict: a trial that never reached the hold fails with that reason, one whose
// object fell off the table says so after it, and a blow-up is a simulation failure (endsTrial
// tells the runner to stop at either).
#include <gtest/gtest.h>

#include <cmath>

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
  // Nothing was lifted or slipped in a hold that never came: not measured (NaN, null), not 0.
  EXPECT_TRUE(std::isnan(plain.lift_height_m));
  EXPECT_TRUE(std::isnan(plain.slip_m));
  OutcomeMeter meter(0.03);
  EXPECT_FALSE(meter.endsTrial({}, 6.9085, fell));  // a healthy step
  EXPECT_TRUE(meter.endsTrial({"", true}, 6.909, fell));
  meter.finish(plan, object, fell);
  EXPECT_FALSE(fell.success);
  EXPECT_FALSE(fell.sim_failure);
  EXPECT_EQ(fell.failure_reason, "never reached the hold; the object fell off the table at t = 6.909 s");
}

TEST(OutcomeMeter, ABlowUpEndsTheTrialAsASimulationFailure) {
  EpisodeSummary sum;
  OutcomeMeter meter(0.03);
  EXPECT_TRUE(meter.endsTrial({"node 13 escaped the workspace", false}, 3.2675, sum));
  meter.finish(GraspPlan{}, ResolvedObject{}, sum);
  EXPECT_TRUE(sum.sim_failure);
  EXPECT_FALSE(sum.success);
  EXPECT_EQ(sum.failure_reason, "simulation failure at t = 3.267500 s: node 13 escaped the workspace");
}
