// The scene's lights come from the scenario (`sensors.lights`): parsed with field names in errors,
// passed unchanged into the camera's scene, and their direction changes the image as the shading
// model says (a light that travels up leaves the table top, whose normal is +z, unlit).
#include <gtest/gtest.h>

#include <cmath>

#include "core/config.h"
#include "core/error.h"
#include "core/rng.h"
#include "sensors/rgbd_camera.h"
#include "sensors/rig/scene_render.h"
#include "sensors/rig/sensor_rig_config.h"
#include "sim/grasp_scene.h"
#include "sim/scenario.h"

using namespace twin;

namespace {

const std::string kDefault = std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml";

SensorRigSettings load(const std::string& yaml) {
  return loadSensorRigSettings(ConfigNode::loadString(yaml, "s.yaml").map("sensors"), 500);
}

std::string error(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double meanLinear(const std::vector<std::uint8_t>& rgb) {
  double sum = 0;
  for (std::uint8_t v : rgb) {
    const double c = v / 255.0;
    sum += c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  return sum / static_cast<double>(rgb.size());
}

}  // namespace

TEST(SceneLights, ParsedFromTheScenarioWithFieldNamesInErrors) {
  const SensorRigSettings d = load("sensors: {}\n");
  ASSERT_EQ(d.lights.size(), defaultSceneLights().size());
  const SensorRigSettings s = load(
      "sensors:\n  lights:\n"
      "    - {kind: directional, direction: [0, 0, -2], intensity: 0.7}\n"
      "    - {kind: point, position_m: [0.1, 0.2, 0.3], intensity: 0.05, colour: [1.0, 0.5, 0.25]}\n");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].kind, sensors::Light::Kind::Directional);
  EXPECT_EQ(s.lights[0].vector_W, Eigen::Vector3d(0, 0, -2));
  EXPECT_FLOAT_EQ(s.lights[0].intensity, 0.7f);
  EXPECT_EQ(s.lights[1].kind, sensors::Light::Kind::Point);
  EXPECT_EQ(s.lights[1].vector_W, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.lights[1].colour, Eigen::Vector3f(1.0f, 0.5f, 0.25f));
  EXPECT_TRUE(load("sensors:\n  lights: []\n").lights.empty());  // ambient light only

  const std::string five = "sensors:\n  lights:\n"
                           "    - {direction: [0, 0, -1]}\n    - {direction: [0, 0, -1]}\n    - {direction: [0, 0, -1]}\n"
                           "    - {direction: [0, 0, -1]}\n    - {direction: [0, 0, -1]}\n";
  EXPECT_NE(error(five).find("at most 4 lights"), std::string::npos) << error(five);
  EXPECT_NE(error("sensors:\n  lights:\n    - {direction: [0, 0, 0]}\n").find("sensors.lights[0]"), std::string::npos);
  EXPECT_NE(error("sensors:\n  lights:\n    - {kind: spot, direction: [0, 0, -1]}\n").find("sensors.lights[0]"),
            std::string::npos);
  EXPECT_NE(error("sensors:\n  lights:\n    - {kind: point, direction: [0, 0, -1]}\n").find("position_m"),
            std::string::npos);
  EXPECT_NE(error("sensors:\n  lights:\n    - {direction: [0, 0, -1], colour: [2, 1, 1]}\n").find("colour"),
            std::string::npos);
  EXPECT_NE(error("sensors:\n  lights:\n    - {direction: [0, 0, -1], brightness: 1}\n").find("brightness"),
            std::string::npos);
}

TEST(SceneLights, DirectionChangesTheCameraImageAsTheShadingModelSays) {
  const Scenario scenario = loadScenario(kDefault);
  GraspScene scene(scenario);
  const SensorRigSettings down = load("sensors:\n  lights:\n    - {direction: [0, 0, -1], intensity: 1.0}\n");
  const SensorRigSettings up = load("sensors:\n  lights:\n    - {direction: [0, 0, 1], intensity: 1.0}\n");
  SensorRigSettings quiet = down;
  quiet.camera.rgb.enabled = false;  // noise-free images: the comparison is of the shading alone
  sensors::RgbdCamera camera(quiet.camera);
  Rng rng(3);
  SceneRender lit_from_above(scene, down.lights, {}), lit_from_below(scene, up.lights, {});
  const sensors::RenderScene& a = lit_from_above.update(scene);
  ASSERT_EQ(a.lights.size(), 1u);
  EXPECT_EQ(a.lights[0].vector_W, Eigen::Vector3d(0, 0, -1));  // passed through unchanged
  const double above = meanLinear(camera.capture(a, 0, rng).rgb);
  const double below = meanLinear(camera.capture(lit_from_below.update(scene), 0, rng).rgb);
  std::printf("mean linear RGB: light travelling down %.4f, travelling up %.4f\n", above, below);
  // The table fills most of the view: from above it gets ambient + diffuse, from below (n.l < 0)
  // ambient alone, which is 0.15 of the albedo against 1.15 straight down.
  EXPECT_LT(below, 0.5 * above);
}
