// A scenario's `controller:` section sets the closed-loop controller (loadControllerConfig's keys):
// its values reach the controller's config, its files are found beside the scenario, a mistake is
// an error naming the file, the field and the line, and the fusion latency has one home
// (sensors.timing.fusion.latency_ms), not two.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "apps/trial/closed_loop_trial.h"
#include "core/config.h"
#include "core/error.h"
#include "sim/scenario.h"

using namespace twin;

namespace {

Scenario scenarioWith(const std::string& yaml) {
  return parseScenario(ConfigNode::loadString("name: c\n" + yaml, "/data/trials/scn.yaml"));
}

std::string errorOf(const std::string& yaml) {
  try {
    const Scenario s = scenarioWith(yaml);
    closedLoopControllerConfig(SensorTiming{}, s.controller);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ScenarioControllerSection, ValuesReachTheControllerConfig) {
  const Scenario s = scenarioWith("controller:\n  slip_gain: 0.5\n  perception_frames: 5\n  regrasp: false\n");
  SensorTiming t;
  t.fusion_latency_us = 12'000;
  const ControllerConfig c = closedLoopControllerConfig(t, s.controller);
  EXPECT_DOUBLE_EQ(c.grip.slip_gain, 0.5);
  EXPECT_EQ(c.perception_frames, 5);
  EXPECT_FALSE(c.state_machine.regrasp_enabled);
  EXPECT_EQ(c.fusion_latency_us, 12'000);  // from the sensors' timing
  EXPECT_NE(c.catalog_path.find("assets/objects/catalog.yaml"), std::string::npos) << c.catalog_path;
  // Without a section: the defaults, which the section's own defaults equal.
  const ControllerConfig d = closedLoopControllerConfig(SensorTiming{});
  const ControllerConfig e = closedLoopControllerConfig(SensorTiming{}, scenarioWith("controller:\n  regrasp: true\n").controller);
  EXPECT_EQ(d.perception_frames, e.perception_frames);
  EXPECT_DOUBLE_EQ(d.grip.slip_gain, e.grip.slip_gain);
  EXPECT_EQ(d.fusion_period_us, e.fusion_period_us);
  EXPECT_EQ(d.catalog_path, e.catalog_path);
}

// ... and a file that is not there is an error naming its field, before a run makes any folder
// (until 2026-12-25 it was found missing when the controller started, its message naming neither).
TEST(ScenarioControllerSection, RelativeFilesAreFoundBesideTheScenario) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "twin_controller_files";
  std::filesystem::create_directories(dir / "trials");
  std::ofstream(dir / "trials" / "my_catalog.yaml") << "categories: []\n";
  std::ofstream(dir / "notes.yaml") << "{}\n";
  const std::string notes = (dir / "notes.yaml").string();
  const auto scenario = [&](const std::string& yaml) {
    return parseScenario(ConfigNode::loadString("name: c\n" + yaml, (dir / "trials" / "scn.yaml").string()));
  };
  const ControllerConfig c = closedLoopControllerConfig(
      SensorTiming{}, scenario("controller:\n  catalog: my_catalog.yaml\n  annotations: " + notes + "\n").controller);
  EXPECT_EQ(c.catalog_path, (dir / "trials" / "my_catalog.yaml").string());
  EXPECT_EQ(c.annotation_path, notes);
  try {
    closedLoopControllerConfig(SensorTiming{}, scenario("controller:\n  annotations: notes.yaml\n").controller);
    ADD_FAILURE() << "a missing file was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scn.yaml: field 'controller.annotations': expected a file, found no file at "
                                         "'notes.yaml' (relative to the scenario's folder: "),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ScenarioControllerSection, MistakesNameTheFileFieldAndLine) {
  std::string m = errorOf("controller:\n  slip_gian: 0.5\n");
  EXPECT_NE(m.find("scn.yaml: field 'controller.slip_gian'"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  m = errorOf("controller:\n  slip_gain: 50\n");
  EXPECT_NE(m.find("controller.slip_gain"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 10]"), std::string::npos) << m;
  m = errorOf("controller:\n  fusion_latency_ms: 20\n");
  EXPECT_NE(m.find("controller.fusion_latency_ms"), std::string::npos) << m;
  EXPECT_NE(m.find("sensors.timing.fusion.latency_ms"), std::string::npos) << m;
  EXPECT_EQ(errorOf("controller:\n  slip_gain: 0.5\n"), "");
}

// Finite is not plausible: a free-space stiffness of 1e308 made the impedance torques infinite and
// the arm NaN, and a transport offset of 1e308 m was taken as a target. Both are bounded now.
TEST(ScenarioControllerSection, StiffnessAndTransportOffsetHaveBounds) {
  std::string m = errorOf("controller:\n  stiffness_free: [1.0e308, 20, 11, 400, 400, 300]\n");
  EXPECT_NE(m.find("controller.stiffness_free"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 1000] N m/rad"), std::string::npos) << m;
  m = errorOf("controller:\n  stiffness_free: [20, 20, 11, 400, 400, 2.0e4]\n");
  EXPECT_NE(m.find("[0, 1e4] N/m"), std::string::npos) << m;
  m = errorOf("controller:\n  transport_offset_m: [3.0, 0, 0]\n");
  EXPECT_NE(m.find("controller.transport_offset_m"), std::string::npos) << m;
  EXPECT_NE(m.find("[-1, 1] m"), std::string::npos) << m;
  EXPECT_EQ(errorOf("controller:\n  stiffness_free: [1000, 0, 11, 1.0e4, 400, 0]\n  transport_offset_m: [-1, 0.2, 1]\n"), "");
}

TEST(ScenarioControllerSection, AGripForceFloorAboveTheLimitIsRefused) {
  const std::string m = errorOf("controller:\n  min_grip_force_N: 30\n  max_grip_force_N: 20\n");
  EXPECT_NE(m.find("controller.min_grip_force_N"), std::string::npos) << m;
  EXPECT_NE(m.find("at most max_grip_force_N (20 N), found 30 N"), std::string::npos) << m;
  EXPECT_EQ(errorOf("controller:\n  min_grip_force_N: 20\n  max_grip_force_N: 20\n"), "");
}
