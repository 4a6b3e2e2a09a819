// A closed-loop trial is a pure function of its scenario and seed (DESIGN.md), although the camera
// and the pads are synthesised on worker threads and llvmpipe rasterises on threads of its own:
// the rig hands each measurement over at its capture tick and waits for it at its delivery tick,
// never for "whatever is ready". So two runs of the same trial, the second with the whole process
// squeezed onto one core (the workers then finish at other wall-clock moments relative to the
// physics thread), must write the same trace byte for byte. The trial runs to t = 9 s, through
// perception, approach, contact and the start of the lift, so the camera, the pads and the wrist
// F/T have all fed the controller.
#include <gtest/gtest.h>
#include <sched.h>

#include <sstream>
#include <string>

#include "apps/trial/closed_loop_trial.h"
#include "sim/scenario.h"

using namespace twin;

namespace {

/// Restores the process's CPU set when it goes out of scope.
class OneCoreForThisScope {
 public:
  OneCoreForThisScope() {
    if (sched_getaffinity(0, sizeof(saved_), &saved_) != 0) return;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (!CPU_ISSET(cpu, &saved_)) continue;
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      pinned_ = sched_setaffinity(0, sizeof(one), &one) == 0;
      return;
    }
  }
  ~OneCoreForThisScope() {
    if (pinned_) sched_setaffinity(0, sizeof(saved_), &saved_);
  }
  bool pinned() const { return pinned_; }

 private:
  cpu_set_t saved_{};
  bool pinned_ = false;
};

std::string traceOf(const Scenario& s, const ClosedLoopOptions& o, EpisodeSummary& summary) {
  std::ostringstream trace;
  summary = runClosedLoopEpisode(s, o, trace);
  return trace.str();
}

}  // namespace

TEST(ClosedLoopDeterminism, SameSeedGivesTheSameTraceWhateverTheThreadsTiming) {
  const Scenario s = loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml");
  ClosedLoopOptions o;
  o.method = "full";
  o.max_duration_s = 9.0;
  EpisodeSummary first, second;
  const std::string a = traceOf(s, o, first);
  std::string b;
  {
    OneCoreForThisScope one_core;
    ASSERT_TRUE(one_core.pinned()) << "could not pin the test to one core";
    b = traceOf(s, o, second);
  }
  ASSERT_FALSE(first.sim_failure) << first.failure_reason;
  // The trial must have got past contact, or the pads' and the F/T's messages were never used.
  EXPECT_NE(a.find(",lift,"), std::string::npos) << "the trial never reached the lift by t = 9 s";
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the closed-loop trace differs between two runs of the same scenario and seed";
  EXPECT_EQ(first.final_state, second.final_state);
}
