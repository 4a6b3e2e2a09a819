#include "sensors/rig/scene_wrench.h"

#include <algorithm>

#include "sim/grasp_scene.h"

namespace twin {
namespace {
// The links below the flange, as named in assets/robots/ur5e_gripper.urdf.
const char* const kGripperLinks[] = {"gripper_body", "left_finger", "right_finger", "left_pad", "right_pad"};
}  // namespace

SceneWrench::SceneWrench(const GraspScene& scene) {
  for (const char* name : kGripperLinks) {
    for (const auto& l : scene.description().links)
      if (l.name == name && l.mass_kg > 0) parts_.push_back({l.name, l.mass_kg, l.com_L(), {}, 0});
    if (const btCollisionObject* c = scene.robot().collider(name)) colliders_.push_back(c);
  }
}

bool SceneWrench::belowTheFlange(const btCollisionObject* collider) const {
  return std::find(colliders_.begin(), colliders_.end(), collider) != colliders_.end();
}

FlangeWrench flangeWrenchOf(const Eigen::Isometry3d& X_WS, const std::vector<PointForceW>& forces) {
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero(), tau_W = Eigen::Vector3d::Zero();
  for (const PointForceW& p : forces) {
    f_W += p.force_W;
    tau_W += (p.point_W - X_WS.translation()).cross(p.force_W);
  }
  FlangeWrench w;
  w.force_S_N = X_WS.linear().transpose() * f_W;
  w.torque_S_Nm = X_WS.linear().transpose() * tau_W;
  return w;
}

FlangeWrench SceneWrench::measure(const GraspScene& scene, TimeUs now_us) {
  const RobotMultibody& robot = scene.robot();
  const Eigen::Vector3d g_W = scene.world().settings().gravity_W;
  if (last_us_ >= 0) dt_s_ = toSeconds(now_us - last_us_);
  last_us_ = now_us;
  forces_.clear();
  for (auto& part : parts_) {
    const Eigen::Vector3d p = robot.linkPose(part.link) * part.com_L;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (part.history >= 2 && dt_s_ > 0) a = (p - 2 * part.p_prev[0] + part.p_prev[1]) / (dt_s_ * dt_s_);
    part.p_prev[1] = part.p_prev[0];
    part.p_prev[0] = p;
    part.history = std::min(part.history + 1, 2);
    // The flange supports the part against gravity and accelerates it: it feels m (g - a).
    forces_.push_back({p, part.mass_kg * (g_W - a)});
  }
  // Everything else that touches the gripper pushes on the flange through it: the object on any
  // part (pads, fingers, body) with the opposite of the force that part exerts on its nodes, and
  // rigid bodies (the table, a probe) with their contact forces. Contacts between two of the
  // gripper's own parts are internal to what the sensor carries and cancel, so they are skipped.
  for (const auto& c : scene.world().nodeContacts())
    if (belowTheFlange(c.collider)) forces_.push_back({scene.object().nodePosition(c.node), -c.force_W});
  scene.world().rigidContacts(rigid_);
  for (const auto& c : rigid_) {
    const bool a = belowTheFlange(c.a), b = belowTheFlange(c.b);
    if (a && !b) forces_.push_back({c.point_on_a_W, c.force_on_a_W});
    if (b && !a) forces_.push_back({c.point_on_b_W, -c.force_on_a_W});
  }
  return flangeWrenchOf(robot.linkPose("flange"), forces_);
}

}  // namespace twin
