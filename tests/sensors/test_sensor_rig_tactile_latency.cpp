// Point 1 of the sensors issue for the pads: the first tactile message that reflects a scene change
// is the first one captured after the change, delivered exactly 12 ms later. The change: in the
// scripted grasp's hold, at a known tick, the ball is taken out from between the pads (every node
// moved 15 cm along the world's x, at rest), so a pad that read a firm contact reads none.
#include <gtest/gtest.h>

#include <BulletSoftBody/btSoftBody.h>

#include "core/config.h"
#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#include "sim/grasp_scene.h"
#include "sim/gripper_driver.h"
#include "sim/scripted_grasp.h"
#include "tests/sensors/recording_sink.h"
#include "tests/sensors/rig_test_scene.h"

using namespace twin;
using namespace twin::rig_test;

namespace {

/// Moves every node of the body by d_W (m) and stops it: the object is somewhere else at once.
void moveAndStop(SoftBody& body, const Eigen::Vector3d& d_W) {
  btSoftBody* sb = body.bullet();
  const btVector3 d(d_W.x(), d_W.y(), d_W.z());
  for (int i = 0; i < sb->m_nodes.size(); ++i) {
    sb->m_nodes[i].m_x += d;
    sb->m_nodes[i].m_q += d;
    sb->m_nodes[i].m_v.setZero();
  }
  sb->updateBounds();
}

// One grasp whose ball leaves the pads at a tick 0.3 s into the hold: on a tactile tick itself
// (the capture at that tick precedes the change: the change acts on the step that starts there),
// or between two.
void checkChange(bool on_a_tactile_tick) {
  SCOPED_TRACE(on_a_tactile_tick ? "change on a tactile tick" : "change between tactile ticks");
  const Scenario scenario = loadScenario(kDefault);
  GraspScene scene(scenario);
  ScriptedGrasp grasp(scene.kinematics(), scenario.grasp, scene.graspPose());
  GripperDriver gripper(scene.robot());
  scene.robot().setArmState(grasp.homeConfiguration());
  Recorder rec;
  SensorRigSettings settings;
  settings.camera_enabled = false;
  SensorRig rig(settings, 3, rec);
  rig.start(scene);
  const SensorTiming& t = settings.timing;
  const TimeUs step_us = scene.world().settings().step_us;
  TimeUs change_us = fromSeconds(grasp.phaseStart(GraspPhase::kHold) + 0.3) / step_us * step_us;
  if (on_a_tactile_tick) {
    while ((change_us - t.tactile_phase_us) % t.tactile_period_us != 0) change_us += step_us;
  } else {
    while ((change_us - t.tactile_phase_us) % t.tactile_period_us < 5'000) change_us += step_us;
  }
  const TimeUs end_us = change_us + 4 * t.tactile_period_us;
  ArmCommand cmd;
  while (scene.world().time() < end_us) {
    const TimeUs now = scene.world().time();
    if (now % 2000 == 0) {  // the 2 ms control cycle, as in sim/episode.cpp
      cmd = grasp.update(toSeconds(now), scene.robot().armPositions(), scene.robot().armVelocities());
      if (cmd.gripper_close) gripper.close(cmd.grip_force_N, cmd.close_speed_m_s);
    }
    if (now == change_us) moveAndStop(scene.object(), {0.15, 0, 0});
    scene.robot().applyArmTorques(cmd.tau_Nm);
    gripper.update(scene.world().stepSeconds());
    scene.world().step();
    rig.afterStep(scene, scene.world().time());
  }
  ASSERT_EQ(grasp.phase(), GraspPhase::kHold);
  // Captured on the pads' own ticks, each delivered 12 ms later.
  for (const auto& m : rec.tactile) ASSERT_EQ(m.delivered - m.m.capture_us, t.tactile_latency_us);
  const TimeUs first_tick_after = ((change_us - t.tactile_phase_us) / t.tactile_period_us + 1) * t.tactile_period_us +
                                  t.tactile_phase_us;
  int before[2] = {0, 0}, after[2] = {0, 0};
  for (const auto& m : rec.tactile) {
    const TactileMsg& msg = m.m;
    const bool firm = msg.in_contact && msg.contact_area_mm2 > 10 && msg.normal_force_estimate_N > 0.2;
    const bool last_before = msg.capture_us == first_tick_after - t.tactile_period_us;
    if (last_before) {  // the last capture before the change still reads the held ball
      EXPECT_TRUE(firm) << "pad " << msg.finger << " at " << msg.capture_us << " us, before the change";
      ++before[msg.finger];
    }
    if (msg.capture_us >= first_tick_after) {  // from the first capture after it, nothing
      EXPECT_FALSE(msg.in_contact) << "pad " << msg.finger << " at " << msg.capture_us << " us, after the change at "
                                   << change_us << " us";
      EXPECT_EQ(msg.contact_area_mm2, 0.0);
      if (msg.capture_us == first_tick_after) {
        EXPECT_EQ(m.delivered, first_tick_after + t.tactile_latency_us);
        ++after[msg.finger];
      }
    }
  }
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(before[f], 1) << "pad " << f;
    EXPECT_EQ(after[f], 1) << "pad " << f;
  }
}

}  // namespace

TEST(SensorRig, FirstTactileMessageAfterTheObjectLeavesThePadsIsTheFirstCapturedAfterIt) {
  checkChange(false);
  checkChange(true);
}
