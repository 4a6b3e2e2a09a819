#pragma once
// The scenario's `sensors:` section: timing, camera_enabled, camera (pose, intrinsics, depth and RGB models,
// light level and colour temperature), lights (the scene's lights: kind, direction or position,
// colour, intensity; at most 4), tactile pads (gel, optics, pipeline, degradation) and the wrist F/T
// (preset, age), and the gripper status's resolutions (gripper: {width_resolution_mm: 0.333,
// force_resolution_N: 0.92}, sensors/gripper_status.h). Unknown keys and bad values are errors
// naming the file and the field.
//
//   sensors:
//     lights:                     # replaces the default key and fill lights (defaultSceneLights)
//       - {kind: directional, direction: [0.3, 0.4, -1.0], intensity: 0.9}   # the way it travels, W
//       - {kind: point, position_m: [-0.4, 0.2, 0.5], intensity: 0.05, colour: [1.0, 0.8, 0.6]}
#include "core/config.h"
#include "sensors/rig/sensor_rig.h"
#include "sim/scenario.h"

namespace twin {

/// Defaults for everything absent; the camera looks at the default object from defaultCameraPose()
/// unless `camera.position_m` is given. `step_us` is the physics step (rates must fit it).
SensorRigSettings loadSensorRigSettings(const ConfigNode& sensors, TimeUs step_us);
/// All defaults (no `sensors:` section).
SensorRigSettings defaultSensorRigSettings();
/// The settings a run of `scenario` emulates its sensors with: its `sensors:` section read by
/// loadSensorRigSettings, or the defaults. Either way the timing must fit the scenario's physics
/// step: InputError (naming the file and sensors.timing or physics.rate_hz) when it does not.
SensorRigSettings sensorRigSettingsFor(const Scenario& scenario);

}  // namespace twin
