#include "sim/episode.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "core/interrupt.h"
#include "core/json_writer.h"
#include "sim/bullet_version.h"
#include "sim/grasp_scene.h"
#include "sim/gripper_driver.h"
#include "sim/ground_truth_observer.h"
#include "sim/outcome_meter.h"
#include "sim/scripted_grasp.h"

namespace twin {
namespace {

constexpr TimeUs kControlPeriod_us = 2000;  // the UR e-Series real-time interface and the paper's 2 ms cycle

void writeTraceHeader(std::ostream& out) {
  out << "t_s,phase,q1,q2,q3,q4,q5,q6,tcp_x,tcp_y,tcp_z,tcp_err_mm,finger_l_m,finger_r_m,motor_force_l_N,"
         "motor_force_r_N,pad_force_l_N,pad_force_r_N,contact_nodes_l,contact_nodes_r,obj_x,obj_y,obj_z,"
         "obj_ke_J,peak_pressure_kPa,indentation_mm,max_strain,volume_ratio\n";
}

}  // namespace

std::string EpisodeSummary::toJson() const {
  JsonObject j;
  j.add("scenario", scenario).add("seed", static_cast<unsigned long long>(seed));
  if (!overrides.empty()) j.add("overrides", overrides);  // absent when the file alone gives the trial
  j.add("success", success);
  j.add("sim_failure", sim_failure).add("failure_reason", failure_reason).add("sim_time_s", sim_time_s);
  j.add("wall_time_s", wall_time_s).add("real_time_factor", real_time_factor).add("lift_height_m", lift_height_m);
  j.add("slip_m", slip_m).add("peak_contact_pressure_kPa", peak_contact_pressure_kPa);
  j.add("mean_contact_pressure_kPa", mean_contact_pressure_kPa).add("max_indentation_mm", max_indentation_mm);
  j.add("max_principal_strain", max_principal_strain).add("min_volume_ratio", min_volume_ratio);
  j.add("mean_grip_force_N", mean_grip_force_N).add("object_nodes", object_nodes).add("substeps", substeps);
  j.add("physics_rate_hz", physics_rate_hz).add("bullet_version", bullet_version);
  if (!camera_renderer.empty()) j.add("camera_renderer", camera_renderer);  // absent when the camera did not run
  // The scripted plan's commanded grip force; a controller (--method) chooses its own, in the trace.
  if (method.empty()) j.add("grasp_force_N", grasp_force_N);
  j.add("max_compressive_strain", max_compressive_strain);
  j.add("max_von_mises_kPa", max_von_mises_kPa);
  if (damage_evaluated) j.add("damaged", damaged).add("damage_rule", damage_rule).add("damage_margin", damage_margin);
  if (!method.empty()) {
    j.add("method", method).add("pose_error_mm", pose_error_mm).add("pose_error_deg", pose_error_deg);
    j.add("velocity_error_mm_s", velocity_error_mm_s);
    j.add("force_error_N", force_error_N).add("final_state", final_state).add("regrasps", regrasps);
  }
  return j.str() + "\n";
}

void describeTrial(const Scenario& scenario, const GraspScene& scene, EpisodeSummary& sum) {
  sum.scenario = scenario.name;
  sum.seed = scenario.seed;
  sum.overrides = scenario.overrides;
  sum.object_nodes = scene.object().nodeCount();
  sum.substeps = scene.world().settings().substeps;
  sum.physics_rate_hz = 1.0 / scene.world().stepSeconds();
  sum.bullet_version = bulletVersionString();
}

EpisodeSummary runScriptedEpisode(const Scenario& scenario, std::ostream& trace, std::ostream* progress,
                                  StepListener* listener) {
  const auto wall_start = std::chrono::steady_clock::now();
  GraspScene scene(scenario);
  PhysicsWorld& world = scene.world();
  RobotMultibody& robot = scene.robot();
  GraspPlan plan = scenario.grasp;
  if (plan.auto_grip_force) {
    // Three times the squeeze that friction needs to carry the weight on two pads.
    const double mu = scene.resolvedObject().material.friction * RobotMultibodyOptions{}.pad_friction;
    plan.grasp_force_N = std::clamp(3.0 * scene.object().totalMass() * 9.81 / (2.0 * mu), 0.3, 30.0);
  }
  ScriptedGrasp grasp(scene.kinematics(), plan, scene.graspPose());
  GripperDriver gripper(robot);
  GroundTruthObserver observer(scene.object(), scene.pad(0), scene.pad(1), scene.table());
  robot.setArmState(grasp.homeConfiguration());
  if (listener) listener->start(scene);

  EpisodeSummary sum;
  describeTrial(scenario, scene, sum);

  const TimeUs end_us = fromSeconds(scenario.durationSeconds());
  const TimeUs trace_period_us = std::max<TimeUs>(world.settings().step_us, fromSeconds(1.0 / scenario.trace_rate_hz));
  const double hold_start = grasp.phaseStart(GraspPhase::kHold);
  const double hold_end = grasp.phaseStart(GraspPhase::kPlace);
  const double z0 = scene.object().centreOfMass().z();
  writeTraceHeader(trace);

  ArmCommand cmd;
  OutcomeMeter outcome(z0);
  char line[1024];
  while (world.time() < end_us) {
    const TimeUs t = world.time();
    const double t_s = toSeconds(t);
    // (2) Control every 2 ms on the current joint state; zero-order hold between updates.
    if (t % kControlPeriod_us == 0) {
      cmd = grasp.update(t_s, robot.armPositions(), robot.armVelocities());
      if (cmd.gripper_close) gripper.close(cmd.grip_force_N, cmd.close_speed_m_s);
      else if (grasp.phase() >= GraspPhase::kRelease) gripper.open();
    }
    // (3) Actuation: joint torques are cleared by Bullet after every step, so apply them each step.
    robot.applyArmTorques(cmd.tau_Nm);
    gripper.update(world.stepSeconds());
    // (4) One physics step.
    world.step();
    // (5) Sensors sample the new state; then ground truth.
    if (listener) listener->afterStep(scene, world.time());
    if (outcome.endsTrial(observer.checkStep(), toSeconds(world.time()), sum)) break;  // a blow-up or a fall off the table
    if (interruptRequested()) {  // Ctrl-C: the caller writes out what the trial has produced so far
      sum.interrupted = true;
      break;
    }
    const bool trace_due = world.time() % trace_period_us == 0;
    const double now_s = toSeconds(world.time());
    const bool in_hold = now_s > hold_start && now_s <= hold_end;
    if (!trace_due && !in_hold) continue;
    const GroundTruthSample gt = observer.sample(now_s, world.nodeContacts(), trace_due);
    const Eigen::Isometry3d X_WT = robot.linkPose("tcp");
    outcome.add(gt, X_WT, in_hold, trace_due);
    if (trace_due) {
      const Vector6d q = robot.armPositions();
      const Eigen::Vector2d fq = robot.fingerPositions(), ff = robot.fingerForces();
      const double tcp_err = (X_WT.translation() - grasp.plannedTcpPose().translation()).norm() * 1e3;
      std::snprintf(line, sizeof line,
                    "%.4f,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%d,%d,"
                    "%.9g,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                    now_s, phaseName(grasp.phase()), q[0], q[1], q[2], q[3], q[4], q[5], X_WT.translation().x(),
                    X_WT.translation().y(), X_WT.translation().z(), tcp_err, fq[0], fq[1], ff[0], ff[1],
                    gt.finger[0].force_W.norm(), gt.finger[1].force_W.norm(), gt.finger[0].nodes, gt.finger[1].nodes,
                    gt.com_W.x(), gt.com_W.y(), gt.com_W.z(), gt.kinetic_energy_J,
                    std::max(gt.finger[0].peak_pressure_kPa, gt.finger[1].peak_pressure_kPa),
                    std::max(gt.finger[0].indentation_mm, gt.finger[1].indentation_mm), gt.max_principal_strain,
                    gt.volume_ratio);
      trace << line;
      if (progress && world.time() % fromSeconds(1.0) == 0)
        *progress << "  t = " << now_s << " s / " << toSeconds(end_us) << " s, phase " << phaseName(grasp.phase())
                  << std::endl;
    }
  }
  if (listener) listener->finish(scene);
  sum.sim_time_s = toSeconds(world.time());
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  sum.real_time_factor = sum.wall_time_s > 0 ? sum.sim_time_s / sum.wall_time_s : 0;
  sum.grasp_force_N = plan.grasp_force_N;
  outcome.finish(plan, scene.resolvedObject(), sum);
  return sum;
}

}  // namespace twin
