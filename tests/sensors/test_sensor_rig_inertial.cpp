// The wrist F/T's inertial part: while the arm turns about the base's vertical axis at a constant
// rate, every part below the flange is carried round a circle, and the flange must supply
// m (g + omega^2 rho) for each, rho its horizontal offset from the axis; torques about the flange
// origin from each part's centre of mass. The expected wrench is worked out here from the link
// poses and the analytic centripetal acceleration, not from the rig's finite differences; with
// the acceleration's sign flipped, or dropped, the horizontal force is off by twice or once
// M omega^2 rho (about 1.7 N at 2 rad/s).
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#include "tests/sensors/recording_sink.h"
#include "tests/sensors/rig_test_scene.h"

using namespace twin;
using namespace twin::rig_test;

namespace {

struct Expected {
  Eigen::Vector3d force_S_N, torque_S_Nm, static_force_S_N;
};

}  // namespace

TEST(SensorRig, WristSensorFeelsTheCentripetalLoadOfTheTurningArm) {
  HomeScene home;
  GraspScene& scene = home.scene;
  Vector6d& q = home.q;
  const Eigen::Vector2d fingers = scene.robot().fingerPositions();
  Recorder rec;
  SensorRigSettings settings;
  settings.camera_enabled = false;
  settings.ft.force_noise_sigma_N.setZero();  // the ideal sensor: the wrench itself
  settings.ft.torque_noise_sigma_Nm.setZero();
  SensorRig rig(settings, 3, rec);
  rig.start(scene);
  const double omega = 2.0;  // rad/s about the base's z (world z through the origin)
  const Eigen::Vector3d g_W = scene.world().settings().gravity_W;
  std::map<TimeUs, Expected> expected;
  const double q0 = q[0];
  while (scene.world().time() < 200'000) {
    const double t = toSeconds(scene.world().time());
    q[0] = q0 + omega * t;
    Vector6d qd = Vector6d::Zero();
    qd[0] = omega;
    scene.robot().setArmState(q, qd);
    scene.robot().setFingerPositions(fingers);
    scene.world().step();
    rig.afterStep(scene, scene.world().time());
    // What the flange carries in the state just stepped to.
    const Eigen::Isometry3d X_WS = scene.robot().linkPose("flange");
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero(), tau_W = Eigen::Vector3d::Zero(), f0_W = Eigen::Vector3d::Zero();
    for (const auto& l : scene.description().links)
      for (const char* name : kGripperLinks)
        if (l.name == name && l.mass_kg > 0) {
          const Eigen::Vector3d p = scene.robot().linkPose(l.name) * l.com_L();
          const Eigen::Vector3d a = -omega * omega * Eigen::Vector3d(p.x(), p.y(), 0);  // towards the axis
          const Eigen::Vector3d f = l.mass_kg * (g_W - a);
          f_W += f;
          f0_W += l.mass_kg * g_W;
          tau_W += (p - X_WS.translation()).cross(f);
        }
    const Eigen::Matrix3d R_SW = X_WS.linear().transpose();
    expected[scene.world().time()] = {R_SW * f_W, R_SW * tau_W, R_SW * f0_W};
  }
  int compared = 0;
  double largest_centripetal = 0;
  for (const auto& w : rec.wrenches) {
    if (w.m.capture_us < 20'000) continue;  // the first steps: the turn starts impulsively
    const Expected& e = expected.at(w.m.capture_us);
    largest_centripetal = std::max(largest_centripetal, (e.force_S_N - e.static_force_S_N).norm());
    EXPECT_LT((w.m.force_S_N - e.force_S_N).norm(), 0.02) << "at " << w.m.capture_us << " us: read "
                                                          << w.m.force_S_N.transpose() << ", expected "
                                                          << e.force_S_N.transpose();
    EXPECT_LT((w.m.torque_S_Nm - e.torque_S_Nm).norm(), 0.002) << "at " << w.m.capture_us << " us";
    ++compared;
  }
  std::printf("%d samples compared; centripetal share of the force %.3f N\n", compared, largest_centripetal);
  EXPECT_GT(compared, 300);
  EXPECT_GT(largest_centripetal, 1.0);  // the test sees the acceleration, not only the weight
}
