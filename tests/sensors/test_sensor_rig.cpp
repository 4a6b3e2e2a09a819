// The sensors attached to a simulated scene: measurements are delivered exactly at capture +
// latency, the first message that reflects a scene change is the first one captured after it, the
// wrist F/T reads the gripper's weight, and the pads see the grasped object (and only then).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/config.h"
#include "core/error.h"
#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#include "sim/episode.h"
#include "sim/grasp_scene.h"
#include "sim/scripted_grasp.h"
#include "tests/sensors/recording_sink.h"
#include "tests/sensors/rig_test_scene.h"

using namespace twin;
using namespace twin::rig_test;

namespace {

/// Fraction of colour samples that differ by more than 40 levels: sensor noise (about 2.4 levels
/// RMS) essentially never does, a moved object does.
double changedFraction(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i])) > 40;
  return static_cast<double>(n) / static_cast<double>(a.size());
}

double gripperMassKg(const GraspScene& scene) {
  double kg = 0;
  for (const auto& l : scene.description().links)
    for (const char* n : kGripperLinks)
      if (l.name == n) kg += l.mass_kg;
  return kg;
}

TEST(SensorRig, FirstMessageReflectingAChangeArrivesExactlyAtCapturePlusLatency) {
  HomeScene home;
  GraspScene& scene = home.scene;
  Vector6d& q = home.q;
  Recorder rec;
  SensorRigSettings settings;
  settings.camera.X_WC = defaultCameraPose();
  SensorRig rig(settings, 7, rec);
  rig.start(scene);
  // At a known tick the arm is moved to another configuration (its wrist turned by 0.5 rad): the
  // flange, and so the direction of the gripper's weight in the sensor frame, changes at once.
  const TimeUs change_us = 100'000;
  while (scene.world().time() < 200'000) {
    if (scene.world().time() == change_us) {
      q[4] += 0.5;
      scene.robot().setArmState(q);
    }
    scene.robot().applyArmTorques(scene.kinematics().gravityTorques(scene.robot().armPositions(), {0, 0, -9.81}));
    scene.world().step();
    rig.afterStep(scene, scene.world().time());
  }
  const SensorTiming& t = settings.timing;
  ASSERT_FALSE(rec.wrenches.empty());
  for (const auto& w : rec.wrenches) ASSERT_EQ(w.delivered - w.m.capture_us, t.ft_latency_us);
  for (const auto& f : rec.frames) ASSERT_EQ(f.delivered - f.m.capture_us, t.camera_latency_us);
  for (const auto& m : rec.tactile) ASSERT_EQ(m.delivered - m.m.capture_us, t.tactile_latency_us);
  // F/T: the first sample captured after the change (end of the step that starts at change_us).
  const Eigen::Vector3d before = rec.wrenches.front().m.force_S_N;
  const Recorder::Wrench* first = nullptr;
  for (const auto& w : rec.wrenches)
    if ((w.m.force_S_N - before).norm() > 1.0) {
      first = &w;
      break;
    }
  ASSERT_NE(first, nullptr);
  const TimeUs first_capture_after = change_us + scene.world().settings().step_us;
  EXPECT_EQ(first->m.capture_us, first_capture_after);
  EXPECT_EQ(first->delivered, first_capture_after + t.ft_latency_us);
  // Camera: frames captured before the change differ from the first only by sensor noise; every
  // frame captured after it differs clearly more (the wrist and gripper have turned).
  ASSERT_GE(rec.frames.size(), 5u);
  const auto& ref = rec.frames.front().m.rgb;
  const Recorder::Frame* first_frame = nullptr;
  for (const auto& f : rec.frames) {
    const double changed = changedFraction(f.m.rgb, ref);
    if (f.m.capture_us <= change_us) EXPECT_LT(changed, 1e-4) << "frame at " << f.m.capture_us;
    else EXPECT_GT(changed, 1e-3) << "frame at " << f.m.capture_us << " does not show the moved arm";
    if (!first_frame && changed > 1e-3) first_frame = &f;
  }
  // The first frame that shows it is the first camera tick after the change (132 ms: whole 33 ms
  // periods), delivered 18 ms later, to the tick.
  ASSERT_NE(first_frame, nullptr);
  const TimeUs first_camera_tick = (change_us / t.camera_period_us + 1) * t.camera_period_us;
  EXPECT_EQ(first_frame->m.capture_us, first_camera_tick);
  EXPECT_EQ(first_frame->delivered, first_camera_tick + t.camera_latency_us);
  // The pads capture on their own ticks, half a frame after the camera (17 ms + k 33 ms), every one
  // of them, each delivered 12 ms later.
  ASSERT_FALSE(rec.tactile.empty());
  for (std::size_t i = 0; i < rec.tactile.size(); ++i)
    EXPECT_EQ(rec.tactile[i].m.capture_us, t.tactile_phase_us + static_cast<TimeUs>(i / 2) * t.tactile_period_us) << i;
}

// The rig renders its camera frames on a worker thread from a copy of the scene taken at the
// capture tick. Each frame must be the one an inline camera captures at that tick with the same
// noise stream, also when the latency is longer than the period (two frames in flight) and while
// the arm moves every step.
TEST(SensorRig, CameraFramesFromTheWorkerEqualInlineCapturesAtTheSameTicks) {
  HomeScene home;
  GraspScene& scene = home.scene;
  Vector6d& q = home.q;
  Recorder rec;
  SensorRigSettings settings;
  settings.camera.X_WC = defaultCameraPose();
  settings.timing.camera_latency_us = 50'000;  // > the 33 ms period
  const std::uint64_t seed = 5;
  SensorRig rig(settings, seed, rec);
  rig.start(scene);
  SceneRender inline_render(scene, settings.lights, settings.object_appearance);
  sensors::RgbdCamera inline_camera(settings.camera);
  Rng inline_rng = Rng(seed).substream("camera");
  std::vector<CameraFrameMsg> expected;
  while (scene.world().time() < 200'000) {
    q[0] += 2e-4;  // the base turns: every frame sees a different arm
    scene.robot().setArmState(q);
    scene.world().step();
    const TimeUs now = scene.world().time();
    rig.afterStep(scene, now);
    if (isDue(now, settings.timing.camera_period_us, settings.timing.camera_phase_us))
      expected.push_back(inline_camera.capture(inline_render.update(scene), now, inline_rng));
  }
  rig.finish(scene);
  ASSERT_GE(rec.frames.size(), 4u);
  ASSERT_LE(rec.frames.size(), expected.size());
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    const CameraFrameMsg& got = rec.frames[i].m;
    EXPECT_EQ(rec.frames[i].delivered, got.capture_us + settings.timing.camera_latency_us);
    EXPECT_EQ(got.capture_us, expected[i].capture_us);
    EXPECT_TRUE(got.rgb == expected[i].rgb) << "colour of frame " << i;
    EXPECT_TRUE(got.depth_mm == expected[i].depth_mm) << "depth of frame " << i;
  }
  EXPECT_FALSE(rec.frames.front().m.rgb == rec.frames.back().m.rgb);
}

TEST(SensorRig, WristSensorReadsTheGrippersWeightAtRest) {
  HomeScene home;
  GraspScene& scene = home.scene;
  Recorder rec;
  SensorRigSettings settings;
  settings.camera_enabled = false;
  SensorRig rig(settings, 3, rec);
  rig.start(scene);
  const double gripper_mass = gripperMassKg(scene);
  while (scene.world().time() < 300'000) {
    scene.robot().applyArmTorques(scene.kinematics().gravityTorques(scene.robot().armPositions(), {0, 0, -9.81}));
    scene.world().step();
    rig.afterStep(scene, scene.world().time());
  }
  // Tool pointing down: the weight pulls along +z of the flange frame (out of the flange).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& w : rec.wrenches)
    if (w.m.capture_us > 100'000) mean += w.m.force_S_N, ++n;
  mean /= n;
  EXPECT_NEAR(mean.z(), gripper_mass * 9.81, 0.05) << "gripper " << gripper_mass << " kg";
  EXPECT_LT(mean.head<2>().norm(), 0.1);
}

// The fingertips pressed onto the table: the arm's joint torques hold up the arm and push the tool
// down with F (J^T [0; F] at the tcp), with a soft joint PD on the pose where the tips touch so that
// the arm does not tip over. Before 2026-12-25 the true wrench took only the object's forces on the
// pads, and the sensor read the gripper's weight alone here. Checked: (1) the push is felt, fz well
// below m g - F / 2 (tool down, +z of the flange frame points down); (2) the reading is the weight
// plus the contact forces the physics reports on the gripper, rotated into the flange frame (the
// sign and frame of the rigid contacts); (3) the table pushes up with at least F. Measured: the
// table's mean force 27.2 N for F = 20 N (the contact alternates between the two fingers each step,
// and the PD holding the pose adds to the push), fz -18.1 N.
TEST(SensorRig, WristSensorFeelsTheTablePushingOnTheFingers) {
  HomeScene home;
  GraspScene& scene = home.scene;
  const ArmKinematics& kin = scene.kinematics();
  Eigen::Isometry3d X_WT = kin.tipPose(home.q);
  const Eigen::Vector3d ball = scene.objectStartPose().translation();
  // 0.15 m beside the ball, the finger tips (20 mm below the tcp) on the table top (z = 0).
  X_WT.translation() = Eigen::Vector3d(ball.x(), ball.y() + 0.15, 0.020);
  const IkResult ik = kin.inverseKinematics(X_WT, home.q);
  ASSERT_LT(ik.position_error_m, 1e-5);
  scene.robot().setArmState(ik.q);
  Recorder rec;
  SensorRigSettings settings;
  settings.camera_enabled = false;
  SensorRig rig(settings, 3, rec);
  rig.start(scene);
  const double gripper_kg = gripperMassKg(scene);
  std::vector<const btCollisionObject*> gripper;
  for (const char* n : kGripperLinks) gripper.push_back(scene.robot().collider(n));
  const double F = 20.0;
  Vector6d wrench_T = Vector6d::Zero();  // [torque; force] at the tcp, in W
  wrench_T(5) = -F;
  Eigen::Vector3d table_on_gripper_W = Eigen::Vector3d::Zero();
  std::vector<RigidContact> contacts;
  int steps = 0;
  while (scene.world().time() < 600'000) {
    const Vector6d q = scene.robot().armPositions(), qd = scene.robot().armVelocities();
    const Vector6d hold = 200.0 * (ik.q - q) - 20.0 * qd;
    scene.robot().applyArmTorques(kin.gravityTorques(q, {0, 0, -9.81}) + kin.jacobian(q).transpose() * wrench_T + hold);
    scene.world().step();
    rig.afterStep(scene, scene.world().time());
    if (scene.world().time() <= 400'000) continue;
    scene.world().rigidContacts(contacts);
    for (const RigidContact& c : contacts) {
      const bool a = std::count(gripper.begin(), gripper.end(), c.a) > 0, b = std::count(gripper.begin(), gripper.end(), c.b) > 0;
      if (a && c.b == scene.table()) table_on_gripper_W += c.force_on_a_W;
      if (b && c.a == scene.table()) table_on_gripper_W -= c.force_on_a_W;
    }
    ++steps;
  }
  table_on_gripper_W /= steps;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& w : rec.wrenches)
    if (w.m.capture_us > 400'000) mean += w.m.force_S_N, ++n;
  ASSERT_GT(n, 100);
  mean /= n;
  const Eigen::Matrix3d R_WS = scene.robot().linkPose("flange").linear();
  const Eigen::Vector3d expected_S = R_WS.transpose() * (Eigen::Vector3d(0, 0, -9.81 * gripper_kg) + table_on_gripper_W);
  std::printf("fingers pushed onto the table with %.0f N: table force %.2f %.2f %.2f N (W); fz %.3f N, expected %.3f N\n", F,
              table_on_gripper_W.x(), table_on_gripper_W.y(), table_on_gripper_W.z(), mean.z(), expected_S.z());
  EXPECT_LT(mean.z(), gripper_kg * 9.81 - F / 2);
  EXPECT_LT((mean - expected_S).norm(), 0.02 * F);
  EXPECT_GT(table_on_gripper_W.z(), F);
}

/// The pads' simulated contact force (N) per trace row: {t_s, left, right}.
std::vector<std::array<double, 3>> padForcesFromTrace(const std::string& csv) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t ct = column("t_s"), cl = column("pad_force_l_N"), cr = column("pad_force_r_N");
  std::vector<std::array<double, 3>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() == names.size()) rows.push_back({std::stod(cells[ct]), std::stod(cells[cl]), std::stod(cells[cr])});
  }
  return rows;
}

}  // namespace

TEST(SensorRig, PadsReadTheGraspedBallAndItsForceDuringTheHoldAndNothingBeforeContact) {
  Scenario scenario = loadScenario(kDefault);
  scenario.grasp.hold_s = 0.5;
  Recorder rec;
  SensorRigSettings settings;
  settings.camera_enabled = false;
  SensorRig rig(settings, 5, rec);
  std::ostringstream trace;
  const EpisodeSummary r = runScriptedEpisode(scenario, trace, nullptr, &rig);
  ASSERT_TRUE(r.success) << r.failure_reason;
  const double approach_end = scenario.grasp.move_s + scenario.grasp.approach_s;
  const double hold_start = approach_end + scenario.grasp.close_s + scenario.grasp.lift_s;
  int before = 0, holding[2] = {0, 0}, hold_frames[2] = {0, 0};
  for (const auto& m : rec.tactile) {
    const double t = toSeconds(m.m.capture_us);
    if (t < approach_end - 0.1) before += m.m.in_contact ? 1 : 0;
    if (t > hold_start && t < hold_start + scenario.grasp.hold_s) {
      ++hold_frames[m.m.finger];
      holding[m.m.finger] += m.m.in_contact && m.m.contact_area_mm2 > 10 && m.m.normal_force_estimate_N > 0.2 ? 1 : 0;
    }
  }
  EXPECT_EQ(before, 0) << "contact reported before the pads reached the ball";
  for (int f = 0; f < 2; ++f) {
    ASSERT_GT(hold_frames[f], 5);
    EXPECT_EQ(holding[f], hold_frames[f]) << "pad " << f;
  }
  // The pipeline's force estimate (from the image alone) against the pad's simulated contact force
  // at the capture tick. The gel carries exactly that force (sensors/winkler_gel.h); what is left is
  // the image pipeline's own error, that of an ideally calibrated pipeline: measured 1.00 on this
  // ball (3.3 when the gel printed the nodes' pressures, 0.86 with a per-frame gain estimate).
  const auto forces = padForcesFromTrace(trace.str());
  ASSERT_FALSE(forces.empty());
  std::vector<double> ratio[2];
  for (const auto& m : rec.tactile) {
    const double t = toSeconds(m.m.capture_us);
    if (t <= hold_start || t >= hold_start + scenario.grasp.hold_s) continue;
    const auto row = std::min_element(forces.begin(), forces.end(),
                                      [&](const auto& a, const auto& b) { return std::abs(a[0] - t) < std::abs(b[0] - t); });
    const double truth = (*row)[1 + m.m.finger];
    ASSERT_GT(truth, 0.5) << "pad " << m.m.finger << " at " << t << " s";
    ratio[m.m.finger].push_back(m.m.normal_force_estimate_N / truth);
  }
  for (int f = 0; f < 2; ++f) {
    ASSERT_FALSE(ratio[f].empty());
    std::sort(ratio[f].begin(), ratio[f].end());
    const double median = ratio[f][ratio[f].size() / 2];
    std::printf("pad %d: estimate / simulated force, median %.3f (%.3f to %.3f) over %zu frames\n", f, median,
                ratio[f].front(), ratio[f].back(), ratio[f].size());
    EXPECT_GT(median, 0.9) << "pad " << f;
    EXPECT_LT(median, 1.1) << "pad " << f;
  }
  // The wrist sensor during the hold (arm still, ball lifted): the weight of the gripper and the
  // ball, the ball's share coming only through the simulated contacts (the object's mass is that
  // of its tet mesh, a little under the nominal sphere's). Tool down: along +z of the flange frame.
  const GraspScene scene(scenario);
  const double gripper_kg = gripperMassKg(scene);
  const double object_kg = scene.object().totalMass();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& w : rec.wrenches) {
    const double t = toSeconds(w.m.capture_us);
    if (t > hold_start + 0.1 && t < hold_start + scenario.grasp.hold_s) mean += w.m.force_S_N, ++n;
  }
  ASSERT_GT(n, 100);
  mean /= n;
  const double object_read_kg = mean.z() / 9.81 - gripper_kg;
  std::printf("F/T in the hold: fz %.3f N, the ball's share %.4f kg of its %.4f kg\n", mean.z(), object_read_kg, object_kg);
  EXPECT_NEAR(object_read_kg, object_kg, 0.02 * object_kg);  // measured 48.1 of 48.0 g; the noise averages to 0.2 g
  EXPECT_LT(mean.head<2>().norm(), 0.1);
}

TEST(SensorRig, SensorsNeverPerturbThePhysics) {
  Scenario scenario = loadScenario(kDefault);
  scenario.grasp.hold_s = 0.2;
  std::ostringstream without, with;
  runScriptedEpisode(scenario, without);
  Recorder rec;
  SensorRigSettings settings;
  settings.camera_enabled = false;
  SensorRig rig(settings, 11, rec);
  runScriptedEpisode(scenario, with, nullptr, &rig);
  EXPECT_FALSE(rec.tactile.empty());
  EXPECT_EQ(without.str(), with.str());
}

TEST(SensorRig, ScenarioSensorSectionIsValidatedWithFieldNames) {
  const auto bad = [](const std::string& yaml) -> std::string {
    try {
      loadSensorRigSettings(ConfigNode::loadString(yaml, "s.yaml").map("sensors"), 500);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(bad("sensors:\n  colour: red\n").find("s.yaml: field 'sensors.colour'"), std::string::npos);
  EXPECT_NE(bad("sensors:\n  ft: {preset: ati_nano}\n").find("sensors.ft.preset"), std::string::npos);
  const SensorRigSettings s = loadSensorRigSettings(
      ConfigNode::loadString("sensors:\n  camera_enabled: false\n  ft: {preset: robotiq_ft300, age_years: 1}\n", "s.yaml")
          .map("sensors"),
      500);
  EXPECT_FALSE(s.camera_enabled);
  EXPECT_GT(s.ft.force_noise_sigma_N.x(), 1.0);  // the FT 300's 1.2 N, aged
  EXPECT_EQ(s.timing.ft_period_us, 10'000);       // at its own 100 Hz, the rate its noise is given at
  EXPECT_EQ(loadSensorRigSettings(ConfigNode::loadString("sensors:\n  timing: {ft: {period_us: 1000}}\n"
                                                         "  ft: {preset: robotiq_ft300}\n", "s.yaml").map("sensors"),
                                  500).timing.ft_period_us,
            1000);  // unless the timing says otherwise
  // The timing's checks see that 10 ms: a phase within it, a physics step that divides it.
  const SensorRigSettings phased = loadSensorRigSettings(
      ConfigNode::loadString("sensors:\n  timing: {ft: {phase_us: 5000}}\n  ft: {preset: robotiq_ft300}\n", "s.yaml")
          .map("sensors"),
      500);
  EXPECT_EQ(phased.timing.ft_period_us, 10'000);
  EXPECT_EQ(phased.timing.ft_phase_us, 5000);
  EXPECT_EQ(loadSensorRigSettings(ConfigNode::loadString("sensors:\n  timing: {tactile: {latency_ms: 10}}\n"
                                                         "  ft: {preset: robotiq_ft300}\n", "s.yaml").map("sensors"),
                                  500).timing.ft_period_us,
            10'000);  // a timing section that leaves the F/T alone keeps the preset's period
  EXPECT_NE(bad("sensors:\n  timing: {ft: {phase_us: 10000}}\n  ft: {preset: robotiq_ft300}\n").find("below the period (10000 us)"),
            std::string::npos);
  EXPECT_EQ(bad("sensors:\n  ft: {preset: robotiq_ft300}\n  tactile: {}\n"), "");
  EXPECT_NE(bad("sensors:\n  timing: {ft: {latency_ms: 1000.5}}\n").find("sensors.timing.ft.latency_ms"), std::string::npos);
  EXPECT_EQ(SensorRigSettings{}.timing.ft_period_us, 500);  // the default (Mini45-class) sensor: 2 kHz
  // The field must fit the pad's face (a 4096 px field at the default pitch spans 260 mm).
  EXPECT_NE(bad("sensors:\n  tactile: {grid: {width_px: 4096}}\n").find("field 'sensors.tactile.grid.width_px': the field, 4096 x 240 px"),
            std::string::npos);
  EXPECT_NE(bad("sensors:\n  tactile: {grid: {mm_per_px: 0.12}}\n").find("must fit the pad's 20.75 x 25.25 mm face"),
            std::string::npos);
  EXPECT_EQ(bad("sensors:\n  tactile: {grid: {width_px: 326, height_px: 398}}\n"), "");  // 20.67 x 25.23 mm
  EXPECT_NE(bad("sensors:\n  object_appearance: {specular: 1.5}\n").find("sensors.object_appearance.specular"), std::string::npos);
  EXPECT_NE(bad("sensors:\n  object_appearance: {albedo: [1, 2, 0]}\n").find("albedo': element 1: expected a number in [0, 1], found 2"),
            std::string::npos);
  EXPECT_NE(bad("sensors:\n  object_appearance: {gloss: 1}\n").find("unknown key"), std::string::npos);
  // Images are held until delivered: a 2 kHz camera 1 s late held 2,001 frames (2.9 GiB at 640 x
  // 480), each setting valid alone; at most 1 GiB per stream, the latency named (the period where
  // only it was written).
  EXPECT_NE(bad("sensors:\n  timing: {camera: {period_us: 500, latency_ms: 1000}}\n")
                .find("field 'sensors.timing.camera.latency_ms': holds 2001 frames in flight"),
            std::string::npos);
  EXPECT_NE(bad("sensors:\n  timing: {camera: {period_us: 500}}\n  camera: {resolution: [4096, 4096]}\n")
                .find("field 'sensors.timing.camera.period_us': holds 37 frames"),
            std::string::npos);
  EXPECT_EQ(bad("sensors:\n  timing: {camera: {period_us: 500, latency_ms: 100}}\n"), "");  // 0.29 GiB
  EXPECT_EQ(bad("sensors:\n  camera_enabled: false\n  timing: {camera: {period_us: 500, latency_ms: 1000}}\n"), "");
}

// A glossy object (sensors.object_appearance) reaches the camera's scene, and under the default
// key light shows glare and loses depth as the depth model documents for specular surfaces
// (specular >= specular_threshold, near the mirror direction): the same frame of the default
// scene rendered with the matte default ball and with a glossy one. The glossy ball is bright
// (IR return 0.9 x (1 - 0.6) x cos i) so that the weak-return rule keeps its depth: what it loses
// is the mirror spot (the pixel nearest the camera faces it) and the grazing rim, not the ball.
TEST(SensorRig, AGlossyObjectShowsHighlightsAndLosesDepthWhereTheMatteOneDoesNot) {
  const SensorRigSettings glossy = loadSensorRigSettings(
      ConfigNode::loadString("sensors:\n  object_appearance: {albedo: [0.9, 0.9, 0.9], specular: 0.6}\n", "s.yaml")
          .map("sensors"),
      500);
  HomeScene home;
  SceneRender matte_render(home.scene, glossy.lights, {});
  SceneRender glossy_render(home.scene, glossy.lights, glossy.object_appearance);
  EXPECT_FLOAT_EQ(glossy_render.objectMesh().specular, 0.6f);
  EXPECT_FLOAT_EQ(glossy_render.objectMesh().albedo.z(), 0.9f);
  EXPECT_FLOAT_EQ(matte_render.objectMesh().specular, 0.05f);
  sensors::RgbdCamera camera(glossy.camera);
  Rng r1(3), r2(3);
  const CameraFrameMsg m = camera.capture(matte_render.update(home.scene), 0, r1);
  const CameraFrameMsg g = camera.capture(glossy_render.update(home.scene), 0, r2);
  // The same seed draws the same noise: the pixels whose colour differs are the ball's.
  int ball = 0, brighter = 0, lost_depth = 0;
  std::size_t nearest = m.depth_mm.size();  // the ball's pixel nearest the camera, once one is found
  for (std::size_t i = 0; i < m.depth_mm.size(); ++i) {
    const int lm = m.rgb[3 * i] + m.rgb[3 * i + 1] + m.rgb[3 * i + 2], lg = g.rgb[3 * i] + g.rgb[3 * i + 1] + g.rgb[3 * i + 2];
    if (lm == lg && m.depth_mm[i] == g.depth_mm[i]) continue;
    ++ball;
    brighter += lg >= 600 && lm < 600;
    lost_depth += m.depth_mm[i] > 0 && g.depth_mm[i] == 0;
    if (m.depth_mm[i] > 0 && (nearest == m.depth_mm.size() || m.depth_mm[i] < m.depth_mm[nearest])) nearest = i;
  }
  ASSERT_LT(nearest, m.depth_mm.size()) << "no ball pixel with depth";
  std::printf("glossy ball: %d pixels, %d near white that were not, %d lost depth; nearest %u mm -> %u\n", ball,
              brighter, lost_depth, unsigned{m.depth_mm[nearest]}, unsigned{g.depth_mm[nearest]});
  EXPECT_GT(ball, 500);
  EXPECT_GT(brighter, 10);
  EXPECT_GT(m.depth_mm[nearest], 0);
  EXPECT_EQ(g.depth_mm[nearest], 0);  // the mirror spot
  EXPECT_GT(lost_depth, 10);
  EXPECT_LT(lost_depth, ball / 2);  // the rest of the ball keeps its depth
}

// The default periods fit only some physics steps (the F/T's 500 us needs a step that divides it):
// a scenario whose step does not fit them is an error naming where to fix it, with or without a
// sensors section, never a sensor silently sampled at another rate (500 us on a 1 ms step: 1 kHz).
TEST(SensorRig, DefaultTimingThatMissesThePhysicsStepIsAnError) {
  const auto error = [](const std::string& yaml) -> std::string {
    try {
      sensorRigSettingsFor(parseScenario(ConfigNode::loadString(yaml, "s.yaml")));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string m = error("physics: {rate_hz: 1000}\n");
  EXPECT_NE(m.find("s.yaml: field 'physics.rate_hz'"), std::string::npos) << m;
  EXPECT_NE(m.find("sensors.timing.ft.period_us"), std::string::npos) << m;
  m = error("physics: {rate_hz: 1000}\nsensors: {camera_enabled: false}\n");
  EXPECT_NE(m.find("s.yaml: field 'sensors.timing'"), std::string::npos) << m;
  EXPECT_NE(m.find("500 us"), std::string::npos) << m;
  m = error("physics: {rate_hz: 500}\nsensors:\n  timing: {ft: {period_us: 2000}}\n");
  EXPECT_NE(m.find("sensors.timing.tactile"), std::string::npos) << m;  // 33 ms is not whole 2 ms steps
  EXPECT_EQ(error("physics: {rate_hz: 1000}\nsensors:\n  timing: {ft: {period_us: 1000}}\n"), "");
  EXPECT_EQ(error("physics: {rate_hz: 4000}\n"), "");
  // The FT 300's own 10 ms fits a 1 ms step (the 2 kHz default would not).
  EXPECT_EQ(error("physics: {rate_hz: 1000}\nsensors: {ft: {preset: robotiq_ft300}}\n"), "");
  const SensorRigSettings fits = sensorRigSettingsFor(parseScenario(ConfigNode::loadString("physics: {rate_hz: 4000}\n", "s.yaml")));
  EXPECT_EQ(fits.timing.ft_period_us, 500);
}

// Every scenario shipped in assets/scenarios loads, its sensors section included (so an example
// cannot drift from the schema), the degraded-sensors example really degrades what it says, the
// half-resolution example halves the pads' pixels over the same field, and the elastic-gel example
// sets the elastic layer.
TEST(SensorRig, EveryShippedScenarioLoadsWithItsSensorSection) {
  int loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TWIN_SOURCE_DIR) + "/assets/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const Scenario s = loadScenario(e.path().string());
    const SensorRigSettings rig = sensorRigSettingsFor(s);
    ++loaded;
    if (e.path().filename() == "half_resolution_tactile.yaml") {  // half the pixels, the same field
      const TactileGrid full = defaultSensorRigSettings().gelsight.grid, half = rig.gelsight.grid;
      EXPECT_EQ(2 * half.width_px, full.width_px);
      EXPECT_EQ(2 * half.height_px, full.height_px);
      EXPECT_NEAR(half.widthMm(), full.widthMm(), 1e-9);
      EXPECT_NEAR(half.heightMm(), full.heightMm(), 1e-9);
    }
    if (e.path().filename() == "elastic_gel_pads.yaml") {  // the elastic layer, with its own force calibration
      EXPECT_EQ(rig.gelsight.gel.contact_model, GelContactModel::kElasticLayer);
      EXPECT_GT(rig.gelsight.pipeline.normal_force_k_N_per_mm3, defaultNormalForceK(rig.gelsight.gel));
    }
    if (e.path().filename() != "degraded_sensors.yaml") continue;
    const SensorRigSettings d = defaultSensorRigSettings();
    EXPECT_GT(rig.ft.force_noise_sigma_N.x(), d.ft.force_noise_sigma_N.x());  // aged
    EXPECT_GT(rig.ft.force_drift_rw_N_per_sqrt_s.x(), 0.0);                   // drifts, unlike when new
    EXPECT_LT(rig.gelsight.degradation.led_intensity[0], 1.0);
    EXPECT_GT(rig.gelsight.degradation.dead_pixel_fraction, 0.0);
    EXPECT_LT(rig.camera.rgb.light_scale, 1.0);
    EXPECT_NE(rig.camera.rgb.illuminant_K, rig.camera.rgb.white_balance_K);
    ASSERT_EQ(rig.lights.size(), 2u);
    EXPECT_EQ(rig.lights[1].kind, sensors::Light::Kind::Point);
  }
  EXPECT_GE(loaded, 4);
}
