// The paper's stack and its baselines in closed loop against the simulator, through the emulated
// sensors only. Every method must run to its end without a simulation failure, perceive the ball
// from the camera and bring the tcp over it; the baselines' outcomes are measured and printed, not
// asserted. The full method's specs are asserted with bounds from what the twin achieved when this
// test was written (README, "Controller specs"), so a regression shows: on the default foam ball it
// lifted 10.7 cm with 0.08 mm slip, 0.91 mm / 0.52 deg RMS tracking error and 1.8 N force error.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "apps/trial/closed_loop_trial.h"
#include "core/config_overrides.h"
#include "core/error.h"
#include "sim/scenario.h"

using namespace twin;

class ClosedLoop : public ::testing::TestWithParam<const char*> {};

TEST_P(ClosedLoop, MethodPerceivesTheBallAndReachesItWithoutSimulationFailure) {
  const Scenario s = loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml");
  ClosedLoopOptions o;
  o.method = GetParam();
  o.max_duration_s = 30.0;
  std::ostringstream trace;
  const EpisodeSummary r = runClosedLoopEpisode(s, o, trace);
  EXPECT_FALSE(r.sim_failure) << r.failure_reason;
  EXPECT_EQ(r.method, GetParam());
  EXPECT_FALSE(r.final_state.empty());
  // The closest the tcp came to the ball's true centre in the horizontal plane.
  std::istringstream in(trace.str());
  std::string row;
  std::getline(in, row);  // header
  double closest = 1e9;
  bool left_perceive = false;
  // Without pads the measured squeeze is the gripper's status (sensors/gripper_status.h), never the
  // simulator's finger force: whole steps of 235 N / 255 (the trace prints 6 digits).
  const std::string method = GetParam();
  const bool reads_motors = method == "no_tactile" || method == "impedance" || method == "vision_only";
  const double step_N = 235.0 / 255;
  int off_step = 0, pressed = 0;
  while (std::getline(in, row)) {
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    left_perceive = left_perceive || f[1] != "perceive";
    const double measured = std::stod(f[19]);  // f_measured_N
    if (reads_motors && measured != 0) {
      ++pressed;
      off_step += std::abs(measured / step_N - std::round(measured / step_N)) > 1e-4;
    }
    const double dx = std::stod(f[8]) - s.object.position_xy_m.x(), dy = std::stod(f[9]) - s.object.position_xy_m.y();
    closest = std::min(closest, std::hypot(dx, dy));
  }
  EXPECT_TRUE(left_perceive) << "the controller never perceived the object";
  if (reads_motors) {
    EXPECT_GT(pressed, 100) << "the fingers never pressed";
    EXPECT_EQ(off_step, 0) << "a measured force between the gripper status's steps: the simulator's own?";
  }
  EXPECT_LT(closest, 0.01) << "the tcp never came within 1 cm of the ball (horizontally)";
  std::cout << GetParam() << ": final state " << r.final_state << ", success " << r.success << ", closest "
            << closest * 1e3 << " mm, pose error " << r.pose_error_mm << " mm / " << r.pose_error_deg
            << " deg, velocity error " << r.velocity_error_mm_s << " mm/s, force error " << r.force_error_N
            << " N, max indentation " << r.max_indentation_mm << " mm, peak pressure " << r.peak_contact_pressure_kPa
            << " kPa, wall " << r.wall_time_s << " s\n";
  if (std::string(GetParam()) == "full") {
    EXPECT_TRUE(r.success) << r.failure_reason;
    EXPECT_EQ(r.final_state, "done");
    EXPECT_GE(r.lift_height_m, 0.10);
    EXPECT_LT(r.slip_m, 0.002);
    EXPECT_LT(r.pose_error_mm, 2.0);
    EXPECT_LT(r.pose_error_deg, 1.5);
    EXPECT_LT(r.force_error_N, 3.0);
    EXPECT_GT(r.force_error_N, 0.0);  // measured against the pads' true force, so never exactly zero
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ClosedLoop,
                         ::testing::Values("full", "no_tactile", "no_semantic", "impedance", "vision_only"));

// The impedance baseline waits for 0.9 of its constant force in the gripper's reading, in steps of
// 0.92 N: 1.3 N reads 0.92 N, under 1.17 N, and until 2026-12-25 its load timed out after 3 s
// (reading without the half step the reading stands for, controller/motor_force_reading.h).
TEST(ClosedLoopGripperReading, AConstantForceBetweenStepsIsReachedByTheImpedanceBaseline) {
  const Scenario s = loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml",
                                  {parseConfigOverride("controller.classical_grip_force_N=1.3", "--set")}, "--set");
  ClosedLoopOptions o;
  o.method = "impedance";
  o.max_duration_s = 10.5;
  std::ostringstream trace;
  const EpisodeSummary r = runClosedLoopEpisode(s, o, trace);
  EXPECT_FALSE(r.sim_failure) << r.failure_reason;
  EXPECT_NE(trace.str().find("load->lift: grip force at f_d"), std::string::npos) << "load did not settle";
  EXPECT_EQ(trace.str().find("load->lift: timeout"), std::string::npos);
}

// A method without pads sees contact only as a non-zero reading: a closing force under half a step
// never gives one, and the trial would only time out. It is an input error naming the field.
TEST(ClosedLoopGripperReading, AForceTheReadingCannotShowIsAnInputError) {
  ControllerConfig c;
  const auto message = [&](const char* method, double step_N) -> std::string {
    try {
      checkForcesReadable(c, method, step_N, "s.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message("no_tactile", 235.0 / 255), "");  // 0.5 N closes against a 0.46 N half step
  EXPECT_NE(message("no_tactile", 1.2).find("s.yaml: field 'controller.contact_force_N'"), std::string::npos);
  EXPECT_NE(message("vision_only", 1.2).find("expected at least 0.6 N, found 0.5 (its default: set it, or a finer "
                                             "sensors.gripper.force_resolution_N)"),
            std::string::npos);
  EXPECT_EQ(message("full", 1.2), "") << "the full method sees contact in its pads";
  c.classical_grip_force_N = 0.3;
  EXPECT_NE(message("impedance", 235.0 / 255).find("field 'controller.classical_grip_force_N'"), std::string::npos);
  EXPECT_EQ(message("no_tactile", 235.0 / 255), "") << "only the impedance baseline waits for it";
}
