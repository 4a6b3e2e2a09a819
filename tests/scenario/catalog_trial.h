#pragma once
// A short squeeze-and-lift of one catalog category with the scripted grasp (shared by the quick
// and the full catalog tests).
#include <sstream>
#include <string>

#include "sim/episode.h"
#include "sim/scenario.h"
#include "sim/urdf_loader.h"

namespace twin::catalog_trial {

/// The gripper's stroke per finger (85 mm opening): the close phase lasts long enough for the fingers
/// to travel all of it at the closing speed, so that even the narrowest object is reached.
constexpr double kFingerStroke_m = 0.0425;

/// Phases shortened (3.05 s in all at the default 50 mm/s closing speed): what is tested is that the
/// object simulates stably through contact, squeeze, lift, hold and release, and what the damage
/// rule says. The fingers close at `close_speed_m_s` until they meet the object (a 2F-85 closes at
/// 20-150 mm/s), then regulate the grip force.
inline Scenario catalogScenario(const std::string& category, double grip_force_N, double lift_m = 0.05,
                                double close_speed_m_s = 0.05) {
  Scenario s;
  s.name = "catalog_" + category;
  s.robot_urdf = defaultRobotUrdfPath();
  s.object.category = category;
  s.object.name = category;
  s.grasp.move_s = 0.2;
  s.grasp.approach_s = 0.5;
  s.grasp.close_speed_m_s = close_speed_m_s;
  s.grasp.close_s = 0.1 + kFingerStroke_m / close_speed_m_s;
  s.grasp.lift_s = 0.5;
  s.grasp.hold_s = 0.4;
  s.grasp.place_s = 0.3;
  s.grasp.release_s = 0.2;
  s.grasp.lift_height_m = lift_m;
  s.grasp.auto_grip_force = grip_force_N <= 0;
  if (grip_force_N > 0) s.grasp.grasp_force_N = grip_force_N;
  s.trace_rate_hz = 50;
  return s;
}

inline EpisodeSummary runCatalogTrial(const Scenario& s) {
  std::ostringstream trace;
  return runScriptedEpisode(s, trace);
}

}  // namespace twin::catalog_trial
