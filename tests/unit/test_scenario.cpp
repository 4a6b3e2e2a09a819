#include <gtest/gtest.h>

#include "core/config.h"
#include "core/error.h"
#include "sim/grasp_scene.h"
#include "sim/scenario.h"

using namespace twin;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(ConfigNode::loadString(yaml, "scn.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scenario, DefaultsAreValidAndDurationAddsThePhases) {
  const Scenario s = parseScenario(ConfigNode::loadString("name: x\n", "scn.yaml"));
  EXPECT_EQ(s.physics.step_us, 500);
  EXPECT_TRUE(s.auto_substeps);
  EXPECT_NEAR(s.durationSeconds(), 1.0 + 1.0 + 1.0 + 1.0 + 2.0 + 1.0 + 0.5, 1e-12);
  // Unnamed, a scenario is called after its file (not "default_grasp", which it is not).
  EXPECT_EQ(parseScenario(ConfigNode::loadString("seed: 2\n", "/some/where/my_trial.yaml")).name, "my_trial");
}

TEST(Scenario, BadInputNamesFileFieldAndExpectation) {
  std::string m = errorOf("object:\n  colour: red\n");
  EXPECT_NE(m.find("scn.yaml: field 'object.colour'"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  m = errorOf("physics:\n  rate_hz: 1500\n");
  EXPECT_NE(m.find("physics.rate_hz"), std::string::npos) << m;
  EXPECT_NE(m.find("2 ms"), std::string::npos) << m;
  m = errorOf("object:\n  shape: sphere\n  size_m: [0.05, 0.06, 0.05]\n");
  EXPECT_NE(m.find("object.size_m"), std::string::npos) << m;
  m = errorOf("object:\n  material:\n    poisson_ratio: 0.6\n");
  EXPECT_NE(m.find("object.material.poisson_ratio"), std::string::npos) << m;
  EXPECT_NE(m.find("[0, 0.49]"), std::string::npos) << m;
  m = errorOf("robot:\n  urdf: missing.urdf\n");
  EXPECT_NE(m.find("robot.urdf"), std::string::npos) << m;
  EXPECT_NE(m.find("file not found"), std::string::npos) << m;
  m = errorOf("grasp:\n  grasp_force_N: -1\n");
  EXPECT_NE(m.find("grasp.grasp_force_N"), std::string::npos) << m;
  m = errorOf("physics:\n  rate_hz: 250\n");  // in the old range, but no whole steps in 2 ms
  EXPECT_NE(m.find("[500, 20000]"), std::string::npos) << m;
  m = errorOf("grasp:\n  hold_s: 0\n");  // success is judged over the hold: it must last
  EXPECT_NE(m.find("grasp.hold_s"), std::string::npos) << m;
  EXPECT_NE(m.find("[0.01, 60]"), std::string::npos) << m;
  m = errorOf("physics:\n  substeps: 0\n");
  EXPECT_NE(m.find("physics.substeps"), std::string::npos) << m;
  // A trace period that is not a whole number of physics steps would meet a step only every least
  // common multiple of the two (300 Hz at 2 kHz: one row in 1.67 s); so would one shorter than a step.
  m = errorOf("output:\n  trace_rate_hz: 300\n");
  EXPECT_NE(m.find("output.trace_rate_hz"), std::string::npos) << m;
  EXPECT_NE(m.find("whole number of physics steps of 500 us"), std::string::npos) << m;
  m = errorOf("physics:\n  rate_hz: 1000\noutput:\n  trace_rate_hz: 2000\n");
  EXPECT_NE(m.find("output.trace_rate_hz"), std::string::npos) << m;
  EXPECT_NE(m.find("e.g. 1000, 500"), std::string::npos) << m;
  EXPECT_EQ(errorOf("output:\n  trace_rate_hz: 250\n"), "");
}

// A 0.3 m sphere at the 2 mm cell the range allows would be 3.4 million nodes: the run filled 4 GB
// building it and printed nothing for minutes. The node budget refuses it before anything is built.
TEST(Scenario, AnObjectMeshPastTheNodeBudgetIsRefusedWithACellThatFits) {
  const std::string big = "object:\n  size_m: [0.3, 0.3, 0.3]\n  position_xy_m: [-0.55, -0.13]\n  cell_size_m: ";
  const std::string m = errorOf(big + "0.002\n");
  EXPECT_NE(m.find("object.cell_size_m"), std::string::npos) << m;
  EXPECT_NE(m.find("3442951 nodes"), std::string::npos) << m;  // 151 x 151 x 151
  EXPECT_NE(m.find("more than the 20000"), std::string::npos) << m;
  EXPECT_NE(m.find("at least 0.012 m"), std::string::npos) << m;
  // The suggested cell fits (26 cells, 27^3 = 19683 nodes); the next finer cell that adds a layer does not.
  EXPECT_EQ(errorOf(big + "0.012\n"), "");
  EXPECT_NE(errorOf(big + "0.0115\n").find("21952 nodes"), std::string::npos);  // 27 cells, 28^3
  // A box is counted per axis: 51 x 51 x 4 nodes for this plate (2.5 cells through it round up to 3).
  EXPECT_EQ(errorOf("object:\n  shape: box\n  size_m: [0.1, 0.1, 0.005]\n  cell_size_m: 0.002\n"), "");
  EXPECT_NE(errorOf("object:\n  shape: box\n  size_m: [0.3, 0.3, 0.005]\n  cell_size_m: 0.002\n").find("91204 nodes"),
            std::string::npos);  // 151 x 151 x 4
  // A catalog object brings its own mesh: the described shape's cell is not counted.
  EXPECT_EQ(errorOf("object:\n  category: tomato\n  cell_size_m: 0.002\n  size_m: [0.3, 0.3, 0.3]\n"), "");
}

TEST(Scenario, ShippedScenariosLoad) {
  EXPECT_NO_THROW(loadScenario(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml"));
}

// A custom object can borrow a catalog category's damage rule; a wrong name or a catalog object
// (which has its own rule) is refused with the field named.
TEST(Scenario, DamageLikeBorrowsACategorysRuleAndIsChecked) {
  const Scenario s = parseScenario(ConfigNode::loadString("object:\n  damage_like: foam_ball\n", "scn.yaml"));
  EXPECT_EQ(s.object.damage_like, "foam_ball");
  const ResolvedObject r = resolveObject(s);
  EXPECT_TRUE(r.has_damage_rule);
  EXPECT_EQ(r.damage_rule, DamageRule::permanent_set);
  EXPECT_TRUE(r.damage_thresholds[DamageCriterion::compressive_strain].has_value());
  EXPECT_FALSE(resolveObject(parseScenario(ConfigNode::loadString("name: x\n", "scn.yaml"))).has_damage_rule);
  std::string m = errorOf("object:\n  damage_like: no_such_thing\n");
  EXPECT_NE(m.find("object.damage_like"), std::string::npos) << m;
  m = errorOf("object:\n  category: tomato\n  damage_like: foam_ball\n");
  EXPECT_NE(m.find("object.damage_like"), std::string::npos) << m;
}

// The stable-step check runs when the world takes the body, which does not know the file: the
// scene must still name the scenario file, and print numbers a user can read.
TEST(Scenario, UnstableSubstepsNameTheScenarioFile) {
  const Scenario s = parseScenario(
      ConfigNode::loadString("physics:\n  substeps: 1\nobject:\n  material:\n    youngs_modulus_Pa: 1.0e10\n", "scn.yaml"));
  try {
    GraspScene scene(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scn.yaml: field 'physics.substeps'"), std::string::npos) << m;
    EXPECT_NE(m.find("E = 1e+10 Pa"), std::string::npos) << m;
    EXPECT_NE(m.find("substeps: auto"), std::string::npos) << m;
  }
}

// An object placed partly off the table would fall before the arm moves (a closed-loop run then
// ended in "escaped the workspace"): the scene refuses it, naming the scenario file and the field.
// The check is on the object's footprint, not its centre: a ball whose centre is over the table
// but whose side overhangs the edge is refused too.
TEST(Scenario, ObjectOffTheTableNamesTheScenarioFileAndTheTable) {
  const std::string ball = "object:\n  size_m: [0.065, 0.065, 0.065]\n  cell_size_m: 0.013\n  position_xy_m: ";
  auto sceneError = [&](const std::string& xy) {
    try {
      GraspScene scene(parseScenario(ConfigNode::loadString(ball + xy + "\n", "scn.yaml")));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const std::string xy : {"[-0.95, -0.13]", "[-0.89, 0.0]", "[-0.45, 0.49]", "[-0.45, -1.0e300]"}) {
    const std::string m = sceneError(xy);
    EXPECT_NE(m.find("scn.yaml: field 'object.position_xy_m'"), std::string::npos) << xy << ": " << m;
    EXPECT_NE(m.find("x in [-0.9, -0.2], y in [-0.5, 0.5] m"), std::string::npos) << xy << ": " << m;
  }
  // Inside by a few millimetres at the same edges: accepted.
  EXPECT_EQ(sceneError("[-0.86, 0.0]"), "");
  EXPECT_EQ(sceneError("[-0.45, 0.46]"), "");
}
