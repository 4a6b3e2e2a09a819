#pragma once
// A scenario: everything one trial needs, loaded and validated from YAML before anything runs.
// Units SI; the world frame W is the robot's base mount on the table top (z up, table top z = 0).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/config_overrides.h"
#include "core/time.h"
#include "sim/physics_settings.h"
#include "sim/soft_material.h"

namespace twin {

struct ObjectSpec {
  /// A catalog category (assets/objects/catalog.yaml): when set, geometry, material and damage rule
  /// come from the catalog and shape/size/material below are ignored.
  std::string category;
  /// A catalog overlay (twin-catalog-overlay-v1, written by `twin calibrate fit`) applied to the catalog
  /// before `category` is looked up: the calibrated E and damage threshold replace the catalog's
  /// (sim/catalog_overlay_loader.h). Absolute; the scenario key `object.catalog_overlay` is resolved
  /// against the scenario file's folder. Empty: the catalog as it is.
  std::string catalog_overlay;
  bool vary = false;                                  ///< draw this trial's object from the category's ranges by the seed
  /// An object described here (no `category`) is judged for damage by this catalog category's
  /// declared rule and nominal thresholds; empty: no damage evaluation.
  std::string damage_like;
  std::string name = "foam_ball";
  std::string shape = "sphere";                       ///< sphere | ellipsoid | box
  Eigen::Vector3d size_m{0.065, 0.065, 0.065};        ///< full extents along object x, y, z
  double cell_size_m = 0.013;                         ///< target tet edge length
  Eigen::Vector2d position_xy_m{-0.45, -0.13};        ///< where it rests on the table (W)
  double yaw_rad = 0;
  SoftMaterial material;
};

struct GraspPlan {
  double pregrasp_height_m = 0.10;   ///< tcp above the grasp point before the approach
  double move_s = 1.0;               ///< joint-space move from the home pose to the pre-grasp
  double approach_s = 1.0;           ///< Cartesian descent to the grasp point
  double grasp_force_N = 3.0;        ///< squeeze each finger regulates to
  double close_speed_m_s = 0.05;     ///< finger closing speed limit
  double close_s = 1.0;              ///< time allowed to close and load
  double lift_height_m = 0.10;
  double lift_s = 1.0;
  double hold_s = 2.0;
  double place_s = 1.0;
  double release_s = 0.5;
  double max_slip_m = 0.005;         ///< success requires slip in the hand below this during the hold
  bool auto_grip_force = false;      ///< grasp_force_N from the object's weight: 3 m g / (2 mu), in [0.3, 30] N
};

struct Scenario {
  std::string source_file;
  std::string name = "scenario";     ///< without `name`: the file's stem
  std::uint64_t seed = 1;
  /// Fields changed on the command line ("grasp.grasp_force_N=5", core/config_overrides.h), in
  /// order; the summary records them, since the file alone no longer gives the trial.
  std::vector<std::string> overrides;
  PhysicsSettings physics;
  bool auto_substeps = true;         ///< substeps from the object's stable step (sim/stable_step.h)
  std::string robot_urdf;            ///< absolute path
  double table_friction = 0.6;
  ObjectSpec object;
  GraspPlan grasp;
  double trace_rate_hz = 100;
  /// The `sensors:` section, parsed by the sensor rig (sensors/rig/sensor_rig_config.h) when the
  /// sensors are emulated; sim/ does not know the sensor models.
  std::optional<ConfigNode> sensors;
  /// The `controller:` section: settings of the closed-loop controller (`twin run --method`),
  /// parsed by the trial runner (apps/trial/closed_loop_trial.h); sim/ does not know the controller.
  std::optional<ConfigNode> controller;
  /// Episode length implied by the plan (s).
  double durationSeconds() const;
};

struct ObjectCatalog;  // sim/object_catalog.h
/// The catalog `object.category` is resolved against: assets/objects/catalog.yaml with
/// object.catalog_overlay applied when set. Defined in sim/scenario.cpp.
ObjectCatalog loadObjectCatalogFor(const ObjectSpec& object);

/// Loads and validates a scenario file; errors name the file, the field and what was expected.
Scenario loadScenario(const std::string& path);
/// Same with fields changed first (`option` names where they came from in errors, e.g. "--set").
Scenario loadScenario(const std::string& path, const std::vector<ConfigOverride>& overrides, const std::string& option);
/// Same from an already parsed root node (for tests and embedded scenarios).
Scenario parseScenario(const ConfigNode& root);

}  // namespace twin
