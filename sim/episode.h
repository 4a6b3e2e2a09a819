#pragma once
// One trial from scenario to outcome: builds the scene, runs the tick (docs/physics.md, "The world and its tick") with the
// scripted grasp, records a deterministic trace and measures the outcome from ground truth.
#include <ostream>
#include <string>
#include <vector>

#include "sim/scenario.h"

namespace twin {

struct EpisodeSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;  ///< the scenario's fields changed on the command line (Scenario::overrides)
  bool success = false;
  bool sim_failure = false;
  /// Ended early by Ctrl-C or SIGTERM (core/interrupt.h): not a trial result, so nothing reports it as one.
  bool interrupted = false;
  std::string failure_reason;     ///< why the simulation failed (blow-up), or why the grasp did not succeed
  double sim_time_s = 0;
  double wall_time_s = 0;         ///< not part of the trace: it varies run to run
  double real_time_factor = 0;    ///< sim_time_s / wall_time_s
  double lift_height_m = 0;       ///< rise of the object's centre of mass at the end of the hold (NaN: never held)
  double slip_m = 0;              ///< largest motion of the object in the tcp frame during the hold (NaN: never held)
  double peak_contact_pressure_kPa = 0;
  double mean_contact_pressure_kPa = 0;  ///< pad normal force over contact patch area, averaged over the hold
  double max_indentation_mm = 0;
  double max_principal_strain = 0;
  double max_tensile_strain = 0;
  double max_von_mises_kPa = 0;   ///< largest small-strain von Mises stress estimate over tets and time
  double max_compressive_strain = 0;
  double grasp_force_N = 0;       ///< the grip force the plan commanded
  bool damage_evaluated = false;  ///< true for catalog objects, which declare a damage rule
  bool damaged = false;
  std::string damage_rule;        ///< "rule:criterion" that fired, or the rule when none did
  double damage_margin = 0;       ///< largest measured value / threshold of the rule's criteria
  // Closed-loop trials of a grasp controller (empty method: the scripted grasp). The errors are
  // NaN when the trial ended before their window.
  std::string method;
  double pose_error_mm = 0;       ///< RMS tcp position error against the controller's reference, contact to release
  double pose_error_deg = 0;      ///< RMS tcp orientation error, same window
  double velocity_error_mm_s = 0; ///< RMS tcp linear velocity error against the reference, same window
  double force_error_N = 0;       ///< mean |pad normal force - f_d| per finger during the hold
  std::string final_state;        ///< the controller's state when the trial ended
  int regrasps = 0;
  double min_volume_ratio = 1;
  double mean_grip_force_N = 0;   ///< pad normal force per finger, averaged over the hold
  int object_nodes = 0;
  int substeps = 1;
  double physics_rate_hz = 0;
  std::string bullet_version;
  /// The camera's GL renderer and EGL platform when the sensors ran with the camera on
  /// (SensorRig::rendererName), else empty. Traces are bit-identical on the same renderer; another
  /// driver rasterises edges differently, so a closed loop that sees depth images can take another
  /// path there.
  std::string camera_renderer;
  std::string toJson() const;
};

class GraspScene;

/// Something that watches the scene after every physics step (the sensor rig): it reads the scene
/// (never changes it) at the step's end time.
class StepListener {
 public:
  virtual ~StepListener() = default;
  /// Called once after the scene is built, before the first step.
  virtual void start(const GraspScene& scene) = 0;
  virtual void afterStep(const GraspScene& scene, TimeUs now_us) = 0;
  /// Called once at the end (also after a simulation failure).
  virtual void finish(const GraspScene& scene) = 0;
};

/// Fills what describes the trial rather than its outcome: scenario, seed, object nodes, substeps,
/// physics rate and Bullet version.
void describeTrial(const Scenario& scenario, const GraspScene& scene, EpisodeSummary& summary);

/// Runs the scenario; writes CSV rows at the scenario's trace rate to `trace` (header first).
/// Progress lines go to `progress` when given; `listener` sees every step when given.
EpisodeSummary runScriptedEpisode(const Scenario& scenario, std::ostream& trace, std::ostream* progress = nullptr,
                                  StepListener* listener = nullptr);

}  // namespace twin
