#pragma once
// One trial of a grasp controller in closed loop (tick order in docs/physics.md): every physics
// step the sensors sample the scene and deliver after their latencies into the controller's inbox;
// every 2 ms the controller updates on what was delivered, and its command reaches the actuators
// after the controller latency (3.5 ms). The controller sees sensor messages and its task only;
// the evaluator (OutcomeMeter) alone sees ground truth.
#include <optional>
#include <ostream>
#include <string>

#include "controller/controller_config.h"
#include "controller/grasp_state_machine.h"
#include "core/control_interface.h"
#include "core/config.h"
#include "sensors/sensor_timing.h"
#include "sim/episode.h"
#include "sim/scenario.h"

namespace twin {

class MessageSink;

struct ClosedLoopOptions {
  std::string method = "full";        ///< full | no_tactile | no_semantic | impedance | vision_only
  double max_duration_s = 25.0;       ///< the trial ends here if the controller has not finished
  MessageSink* dump = nullptr;        ///< also receives every delivered message (image dumps)
};

/// The controller's settings for a closed-loop trial: the scenario's `controller:` section if it has
/// one (loadControllerConfig's keys, docs/controller.md; relative files against the scenario's
/// folder; not fusion_latency_ms, which is sensors.timing.fusion.latency_ms), its period and fusion
/// latency from sensors.timing, and its semantic prior from the shipped catalog unless the section
/// names another. InputError (file, field, line) for a bad section.
ControllerConfig closedLoopControllerConfig(const SensorTiming& timing,
                                            const std::optional<ConfigNode>& section = std::nullopt);

/// InputError (naming `scenario_file` and the controller's field) when `method` waits for a squeeze
/// that the gripper's status (steps of `force_step_N`, rounded) can never show: a method without
/// pads detects contact by a non-zero reading, which a closing force (controller.contact_force_N)
/// under half a step never gives; the impedance baseline waits for its constant force
/// (controller.classical_grip_force_N) the same way. Without this, such a trial only times out.
/// `section`: the scenario's controller section, to say whether the force was set or is the default.
void checkForcesReadable(const ControllerConfig& config, const std::string& method, double force_step_N,
                         const std::string& scenario_file, const std::optional<ConfigNode>& section = std::nullopt);

/// Runs the scenario's object and sensors with the chosen controller. The summary adds the
/// method, pose_error_mm / pose_error_deg (RMS tcp tracking error against the controller's
/// reference from load to place), velocity_error_mm_s (RMS tcp speed error, same window) and force_error_N (mean |pad force - f_d| in the hold);
/// each is NaN (null in summary.json) when the trial ended before its window.
EpisodeSummary runClosedLoopEpisode(const Scenario& scenario, const ClosedLoopOptions& options, std::ostream& trace,
                                    std::ostream* progress = nullptr);

/// What in a controller's command is not a finite number ("" if all is): the arm's torques, the
/// grip force and the closing speed. The runner ends a trial on such a command as a simulation
/// failure, with this as its cause.
std::string nonFiniteCommand(const ControlCommand& command);

/// States in sum.failure_reason, before the outcome's own reason, that the time limit stopped the
/// trial (`stopped_by_limit`: the controller had not finished when the limit came; a trial that
/// ended otherwise, e.g. with the object fallen off the table, was not). Not for a simulation
/// failure (its reason says what broke) nor for a success: a trial that held the object through
/// the hold succeeded even if the limit caught the controller while placing it (sum.final_state
/// says where it stopped).
void noteTimeLimit(EpisodeSummary& sum, bool stopped_by_limit, double max_duration_s);

/// Appends to a failure's sum.failure_reason why the controller gave up, when its last recorded
/// transition ended in `failed` ("never reached the hold; the controller gave up at t = 3 s
/// (perceive->failed: timeout: no object perceived)"): the outcome's reason says what the trial
/// lacked, this says why. Not for a success or a simulation failure, nor for a controller without
/// a transition log (null) or one that did not end in `failed`.
void noteControllerGaveUp(EpisodeSummary& sum, const TransitionLog* log);

}  // namespace twin
