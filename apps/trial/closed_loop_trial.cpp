#include "apps/trial/closed_loop_trial.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <utility>

#include "apps/trial/inbox_sink.h"
#include "controller/adaptive_grasp_controller.h"
#include "controller/controller_factory.h"
#include "controller/grasp_methods.h"
#include "core/control_interface.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "sensors/delay_line.h"
#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#include "sim/grasp_scene.h"
#include "sim/gripper_driver.h"
#include "sim/ground_truth_observer.h"
#include "sim/outcome_meter.h"

namespace twin {
namespace {

// Seconds as a user wrote them ("2", "25.5"), not std::to_string's "2.000000".
std::string formatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

/// A conventional UR home, elbow up and tool down, chosen without knowing where the object is.
Vector6d homeConfiguration() {
  Vector6d q;
  q << 0, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0;
  return q;
}

/// The arm's encoders at this tick (the UR's 500 Hz interface runs at the controller's 2 ms); the
/// gripper as its status stream last delivered it (sensors/gripper_status.h).
JointStateMsg readJoints(const RobotMultibody& robot, const Vector6d& tau, TimeUs t, const GripperStatus& gripper) {
  JointStateMsg j;
  j.capture_us = t;
  const Vector6d q = robot.armPositions(), dq = robot.armVelocities();
  for (int i = 0; i < 6; ++i) j.q_rad[i] = q[i], j.dq_rad_s[i] = dq[i], j.tau_Nm[i] = tau[i];
  j.gripper_width_m = gripper.width_m;
  j.gripper_force_N = gripper.force_N;
  return j;
}

/// The gripper's true state, which only its status sensor reads.
void sampleGripper(GripperStatusSensor& status, const RobotMultibody& robot, TimeUs now_us) {
  const Eigen::Vector2d f = robot.fingerPositions(), force = robot.fingerForces();
  // docs/robot.md: 85 mm open, each finger closes 42.5 mm; the squeeze is the fingers' mean.
  status.afterStep(now_us, kGripperStroke_m - f.sum(), 0.5 * (force[0] + force[1]));
}

/// "from->to: reason", with commas replaced so the text stays one CSV cell.
std::string transitionText(const TransitionRecord& r) {
  std::string s = std::string(graspStateName(r.from)) + "->" + graspStateName(r.to) + ": " + r.reason;
  for (char& c : s)
    if (c == ',') c = ';';
  return s;
}

}  // namespace

ControllerConfig closedLoopControllerConfig(const SensorTiming& timing, const std::optional<ConfigNode>& section) {
  ControllerConfig config;
  if (section) {
    // One place for each delay of the 41.5 ms budget: the fusion's is in the sensors' timing.
    if (section->has("fusion_latency_ms"))
      section->fail("fusion_latency_ms", "in a scenario the fusion latency is sensors.timing.fusion.latency_ms");
    config = loadControllerConfig(*section);
    // Files named in the section are found beside the scenario, as its other paths are.
    // Checked here, before a run makes its folders: a file that is not there is named by its field.
    const std::filesystem::path folder = std::filesystem::path(section->file()).parent_path();
    for (const auto& [path, key] : {std::pair{&config.catalog_path, "catalog"}, std::pair{&config.annotation_path, "annotations"}}) {
      if (path->empty()) continue;
      const std::string written = *path;
      if (std::filesystem::path(*path).is_relative()) *path = (folder / *path).string();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(*path, ec))
        section->fail(key, "expected a file, found no file at " + textForMessage(written) +
                               (written == *path ? std::string() : " (relative to the scenario's folder: " + *path + ")"));
    }
  }
  // The scenario's controller timing (sensors.timing.controller and .fusion) is the controller's.
  config.control_period_us = timing.controller_period_us;
  config.fusion_latency_us = timing.fusion_latency_us;
  // The controller reads its prior from the same catalog file as the simulator (through its own
  // reader: controller/ cannot include sim/, whose catalog types share names with its labels).
  if (config.catalog_path.empty()) config.catalog_path = std::string(TWIN_ASSETS_DIR) + "/objects/catalog.yaml";
  return config;
}

void checkForcesReadable(const ControllerConfig& config, const std::string& method, double force_step_N,
                         const std::string& scenario_file, const std::optional<ConfigNode>& section) {
  const MethodFlags flags = methodFlags(method);
  const double half_step = 0.5 * force_step_N;
  const auto check = [&](const char* field, double force_N, const char* what) {
    if (force_N >= half_step) return;
    std::ostringstream s;
    s << "the method '" << method << "' " << what << " in the gripper's force reading, which is in steps of "
      << force_step_N << " N (sensors.gripper.force_resolution_N) and reads 0 below half a step; expected at least "
      << half_step << " N, found " << force_N
      << (section && section->has(field) ? "" : " (its default: set it, or a finer sensors.gripper.force_resolution_N)");
    throw InputError(scenario_file, std::string("controller.") + field, s.str());
  };
  if (!flags.use_gelsight) check("contact_force_N", config.contact_force_N, "sees contact only as a squeeze");
  if (flags.grip == MethodFlags::Grip::kConstantForce)
    check("classical_grip_force_N", config.classical_grip_force_N, "waits for its constant squeeze");
}

EpisodeSummary runClosedLoopEpisode(const Scenario& scenario, const ClosedLoopOptions& options, std::ostream& trace,
                                    std::ostream* progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  GraspScene scene(scenario);
  PhysicsWorld& world = scene.world();
  RobotMultibody& robot = scene.robot();
  robot.setArmState(homeConfiguration());
  GripperDriver gripper(robot);
  GroundTruthObserver observer(scene.object(), scene.pad(0), scene.pad(1), scene.table());

  const SensorRigSettings sensors = sensorRigSettingsFor(scenario);
  InboxSink sink(options.dump);
  SensorRig rig(sensors, scenario.seed, sink);
  rig.start(scene);
  const SensorTiming& timing = sensors.timing;
  GripperStatusSensor gripper_status(sensors.gripper, timing.gripper_period_us, timing.gripper_phase_us,
                                     timing.gripper_latency_us);
  sampleGripper(gripper_status, robot, world.time());

  ControllerConfig config = closedLoopControllerConfig(sensors.timing, scenario.controller);
  config.gripper_force_step_N = sensors.gripper.force_resolution_N;
  checkForcesReadable(config, options.method, config.gripper_force_step_N, scenario.source_file, scenario.controller);
  std::unique_ptr<ControlPolicy> controller = makeController(options.method, scene.description(), config);
  GraspTask task;
  task.category = scenario.object.category.empty() ? scenario.object.name : scenario.object.category;
  task.lift_height_m = scenario.grasp.lift_height_m;
  task.hold_s = scenario.grasp.hold_s;
  task.X_WCam = sensors.camera.X_WC;
  task.camera = sensors.camera.intrinsics;
  controller->reset(task);
  const auto* adaptive = dynamic_cast<const AdaptiveGraspController*>(controller.get());

  EpisodeSummary sum;
  describeTrial(scenario, scene, sum);
  sum.method = options.method;
  sum.camera_renderer = rig.rendererName();
  trace << "t_s,state,q1,q2,q3,q4,q5,q6,tcp_x,tcp_y,tcp_z,finger_l_m,finger_r_m,pad_force_l_N,pad_force_r_N,"
           "obj_x,obj_y,obj_z,f_desired_N,f_measured_N,f_command_N,finger_motor_force_N,pose_err_mm,"
           "ref_err_x_mm,ref_err_y_mm,ref_err_z_mm,ref_err_deg,f_ext_x_N,f_ext_y_N,f_ext_z_N,slip_score,transition\n";

  DelayLine<ControlCommand> command_line(sensors.timing.controller_latency_us);
  // Until the first command arrives (one controller latency after the first update), the arm's own
  // firmware holds it against gravity where it stands, as a real arm does before it is commanded;
  // under zero torques it would fall, and the F/T would read a falling tool (near 0 N), not its weight.
  ControlCommand active;
  const Vector6d hold_tau = scene.kinematics().gravityTorques(homeConfiguration());
  for (int i = 0; i < 6; ++i) active.tau_Nm[i] = hold_tau[i];
  Vector6d tau = Vector6d::Zero();
  OutcomeMeter outcome(scene.object().centreOfMass().z());
  const TimeUs end_us = fromSeconds(options.max_duration_s);
  const TimeUs trace_period_us = std::max<TimeUs>(world.settings().step_us, fromSeconds(1.0 / scenario.trace_rate_hz));
  double pose_sq_mm = 0, pose_sq_deg = 0, vel_sq = 0, force_err = 0;
  int pose_n = 0, force_n = 0, transitions_logged = 0;
  char line[1024];
  while (world.time() < end_us && !controller->finished()) {
    const TimeUs t = world.time();
    if (t % config.control_period_us == 0) {
      sink.inbox.joints = readJoints(robot, tau, t, gripper_status.latest());
      command_line.push(controller->update(t, sink.inbox), t);
      sink.clear();
    }
    bool arrived = false;
    command_line.popDue(t, [&](ControlCommand&& c, TimeUs) { active = c, arrived = true; });
    // A NaN or infinite torque (from a controller's infinite gain, say) stays NaN through the
    // effort clamp and blows the arm up a step later: the same simulation failure, reported one
    // step earlier with its cause instead of as the NaN pose it leads to. Checked once per command,
    // when it arrives, not at every physics step that holds it.
    if (const std::string bad = arrived ? nonFiniteCommand(active) : std::string(); !bad.empty()) {
      sum.sim_failure = true;
      sum.failure_reason = "simulation failure at t = " + formatSeconds(toSeconds(t)) + " s: the controller commanded " + bad;
      break;
    }
    for (int i = 0; i < 6; ++i) tau[i] = active.tau_Nm[i];
    tau = robot.applyArmTorques(tau);
    switch (active.gripper.mode) {
      case GripperCommand::Mode::kClose: gripper.close(active.gripper.force_N, active.gripper.max_speed_m_s); break;
      case GripperCommand::Mode::kHold: gripper.hold(); break;
      case GripperCommand::Mode::kOpen: gripper.open(); break;
    }
    gripper.update(world.stepSeconds());
    world.step();
    rig.afterStep(scene, world.time());
    sampleGripper(gripper_status, robot, world.time());
    if (outcome.endsTrial(observer.checkStep(), toSeconds(world.time()), sum)) break;  // a blow-up or a fall off the table
    // Checked after the physics, whose own NaN a 0 ms latency delivers in the same step: a sensor
    // model's own NaN, before the controller reads it.
    if (!sink.nonFinite().empty()) {
      sum.sim_failure = true;
      sum.failure_reason = "simulation failure: " + sink.nonFinite();
      break;
    }
    if (interruptRequested()) {  // Ctrl-C: the caller writes out what the trial has produced so far
      sum.interrupted = true;
      break;
    }
    const std::string state = controller->stateName();
    const bool in_hold = state == "hold_transport";
    const bool in_contact_window = state == "load" || state == "lift" || in_hold || state == "place";
    // Every state transition gets its own trace row ("from->to: reason"), whatever the trace rate.
    std::string transitions;
    if (const TransitionLog* log = transitionLog(*controller); log && log->total() > transitions_logged) {
      const int fresh = std::min(log->total() - transitions_logged, log->size());
      for (int i = log->size() - fresh; i < log->size(); ++i) {
        const TransitionRecord& r = log->at(i);
        transitions += (transitions.empty() ? "" : " | ") + transitionText(r);
        if (progress) *progress << "  t = " << toSeconds(r.t_us) << " s: " << transitionText(r) << std::endl;
      }
      transitions_logged = log->total();
    }
    const bool trace_due = world.time() % trace_period_us == 0;
    const bool trace_row = trace_due || !transitions.empty();
    if (!trace_row && !in_hold) continue;
    const GroundTruthSample gt = observer.sample(toSeconds(world.time()), world.nodeContacts(), trace_due);
    const Eigen::Isometry3d X_WT = robot.linkPose("tcp");
    if (trace_due || in_hold) outcome.add(gt, X_WT, in_hold, trace_due);  // the evaluator's own schedule
    double f_d = 0, f_meas = 0, pose_err = 0;
    Eigen::Vector3d ref_err_mm = Eigen::Vector3d::Zero(), f_ext = Eigen::Vector3d::Zero();
    double ref_err_deg = 0, slip_score = 0, f_cmd = 0;
    if (adaptive) {
      const ControllerDiagnostics& d = adaptive->diagnostics();
      f_d = d.f_desired_N;
      f_meas = d.f_measured_N;
      pose_err = d.x_e.tail<3>().norm() * 1e3;
      ref_err_mm = d.x_e.tail<3>() * 1e3;
      ref_err_deg = d.x_e.head<3>().norm() * 180.0 / M_PI;
      slip_score = d.slip_score;
      f_cmd = d.f_command_N;
      f_ext = d.F_ext.tail<3>();
      if (in_contact_window && trace_due) {
        pose_sq_mm += pose_err * pose_err;
        pose_sq_deg += std::pow(d.x_e.head<3>().norm() * 180.0 / M_PI, 2);
        vel_sq += std::pow(d.xd_e.tail<3>().norm() * 1e3, 2);
        ++pose_n;
      }
      if (in_hold) {
        for (const auto& f : gt.finger) force_err += std::abs(f.force_W.norm() - f_d) / 2;
        ++force_n;
      }
    }
    if (trace_row) {
      const Vector6d q = robot.armPositions();
      const Eigen::Vector2d fq = robot.fingerPositions();
      std::snprintf(line, sizeof line,
                    "%.4f,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.6g,%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%s\n",
                    toSeconds(world.time()), state.c_str(), q[0], q[1], q[2], q[3], q[4], q[5], X_WT.translation().x(),
                    X_WT.translation().y(), X_WT.translation().z(), fq[0], fq[1], gt.finger[0].force_W.norm(),
                    gt.finger[1].force_W.norm(), gt.com_W.x(), gt.com_W.y(), gt.com_W.z(), f_d, f_meas, f_cmd, 0.5 * robot.fingerForces().sum(), pose_err,
                    ref_err_mm.x(), ref_err_mm.y(), ref_err_mm.z(), ref_err_deg, f_ext.x(), f_ext.y(), f_ext.z(), slip_score, transitions.c_str());
      trace << line;
      if (progress && world.time() % fromSeconds(1.0) == 0)
        *progress << "  t = " << toSeconds(world.time()) << " s, " << options.method << " controller in " << state
                  << std::endl;
    }
  }
  rig.finish(scene);
  sum.final_state = controller->stateName();
  if (adaptive) sum.regrasps = adaptive->diagnostics().regrasps;
  // A window the trial never reached has no error, not a perfect one: NaN, written as null.
  const double none = std::numeric_limits<double>::quiet_NaN();
  sum.pose_error_mm = pose_n ? std::sqrt(pose_sq_mm / pose_n) : none;
  sum.pose_error_deg = pose_n ? std::sqrt(pose_sq_deg / pose_n) : none;
  sum.velocity_error_mm_s = pose_n ? std::sqrt(vel_sq / pose_n) : none;
  sum.force_error_N = force_n ? force_err / force_n : none;
  sum.sim_time_s = toSeconds(world.time());
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  sum.real_time_factor = sum.wall_time_s > 0 ? sum.sim_time_s / sum.wall_time_s : 0;
  outcome.finish(scenario.grasp, scene.resolvedObject(), sum);
  noteTimeLimit(sum, !controller->finished() && world.time() >= end_us, options.max_duration_s);
  noteControllerGaveUp(sum, transitionLog(*controller));
  return sum;
}

std::string nonFiniteCommand(const ControlCommand& c) {
  for (std::size_t i = 0; i < c.tau_Nm.size(); ++i)
    if (!std::isfinite(c.tau_Nm[i]))
      return "a non-finite torque on joint " + std::to_string(i + 1) + " (" + numberForMessage(c.tau_Nm[i]) + " N m)";
  if (!std::isfinite(c.gripper.force_N) || !std::isfinite(c.gripper.max_speed_m_s))
    return "a non-finite grip force or closing speed";
  return "";
}

void noteTimeLimit(EpisodeSummary& sum, bool stopped_by_limit, double max_duration_s) {
  if (sum.sim_failure || sum.success || !stopped_by_limit) return;
  sum.failure_reason = "controller did not finish within " + formatSeconds(max_duration_s) + " s (in " + sum.final_state +
                       ")" + (sum.failure_reason.empty() ? "" : "; " + sum.failure_reason);
}

void noteControllerGaveUp(EpisodeSummary& sum, const TransitionLog* log) {
  if (sum.success || sum.sim_failure || !log || log->size() == 0) return;
  const TransitionRecord& last = log->at(log->size() - 1);
  if (last.to != GraspState::kFailed) return;
  sum.failure_reason += (sum.failure_reason.empty() ? "" : "; ") + std::string("the controller gave up at t = ") +
                        formatSeconds(toSeconds(last.t_us)) + " s (" + transitionText(last) + ")";
}

}  // namespace twin
