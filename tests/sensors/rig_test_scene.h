#pragma once
// What the sensor rig's tests (test_sensor_rig*.cpp) share: the default scenario, its scene with
// the arm at the scripted grasp's home configuration, and the links the wrist sensor carries.
#include <string>

#include "core/config.h"
#include "sim/grasp_scene.h"
#include "sim/scripted_grasp.h"

namespace twin::rig_test {

inline const std::string kDefault = std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml";

/// The links below the flange: what the wrist sensor carries.
inline const char* const kGripperLinks[] = {"gripper_body", "left_finger", "right_finger", "left_pad", "right_pad"};

/// The default scenario's scene with the arm at the scripted grasp's home configuration.
struct HomeScene {
  Scenario scenario = loadScenario(kDefault);
  GraspScene scene{scenario};
  Vector6d q = ScriptedGrasp(scene.kinematics(), scenario.grasp, scene.objectStartPose()).homeConfiguration();
  HomeScene() { scene.robot().setArmState(q); }
};

}  // namespace twin::rig_test
