#include "sim/grasp_scene.h"

#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/rng.h"
#include "sim/mesh_loader.h"
#include "sim/object_catalog.h"
#include "sim/object_variation.h"
#include "sim/stable_step.h"
#include "sim/tet_mesh_generators.h"
#include "sim/urdf_loader.h"

namespace twin {
namespace {

// Grasp heights. The pad is the GelSight Mini gel, 25.25 mm tall and centred on the tcp.
constexpr double kPadHalfHeight_m = 0.0126;
constexpr double kPadTableClearance_m = 0.0014;  // pads' lower edge above the table
constexpr double kTipTableClearance_m = 0.003;   // finger tips above the table
constexpr double kBelowTop_m = 0.015;        // body_center, side_wall: tcp at least this far below the top
constexpr double kRimClearance_m = 0.003;    // top_cap: pads' upper edge this far below the top
constexpr double kPalmClearance_m = 0.005;   // the palm stays this far above the object's top

// Height of the gripper body's underside (the palm) above the tcp, along the approach axis (tool
// z points down), from the collision boxes of the tcp's parent link in the URDF. The fingers
// reach down past it by this much, so the pads cannot go lower below an object's top.
double palmAboveTcp(const RobotDescription& d) {
  const JointDescription* j = d.parentJoint("tcp");
  TWIN_DEMAND(j != nullptr, "the robot has no tcp link");
  const Eigen::Isometry3d X_TP = j->X_PJ.inverse();
  double lowest = std::numeric_limits<double>::infinity();
  for (const GeometryDescription& g : d.link(j->parent_link).collisions) {
    if (g.type != GeometryDescription::Type::kBox) continue;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
      lowest = std::min(lowest, -(X_TP * g.X_LG * corner.cwiseProduct(g.box_size_m)).z());
    }
  }
  TWIN_DEMAND(std::isfinite(lowest), "the tcp's parent link '" + j->parent_link + "' has no collision box");
  return lowest;
}

// How far the finger tips reach past the tcp along the approach axis, fingers open, from the
// fingers' collision meshes. They reach 7.4 mm past the pads: measured in the closed loop, a grasp
// height that kept only the pads off the table dragged the tips on it and stalled the fingers.
double fingerTipsBelowTcp(const RobotDescription& d) {
  const auto pose = [&](const std::string& link) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (const JointDescription* j : d.chainTo(link)) X = X * j->X_PJ;  // fingers open: joints at 0
    return X;
  };
  const Eigen::Isometry3d X_TB = pose("tcp").inverse();
  double deepest = 0;
  for (const char* finger : {"left_finger", "right_finger"}) {
    const Eigen::Isometry3d X_TF = X_TB * pose(finger);
    for (const GeometryDescription& g : d.link(finger).collisions) {
      if (g.type != GeometryDescription::Type::kMesh) continue;
      for (const Eigen::Vector3d& v : loadTriangleMesh(g.mesh_path, g.mesh_scale).vertices_m)
        deepest = std::max(deepest, (X_TF * g.X_LG * v).z());
    }
  }
  return deepest;
}

// An object placed partly off the table top falls before the arm moves: the closed-loop run then
// ends in a simulation failure ("escaped the workspace") and the scripted one in an IK error, neither
// of which says what is wrong. The drawn placement (object.vary) is what is checked.
void requireOnTable(const TetMesh& mesh_O, const Eigen::Isometry3d& X_WO, const std::string& file) {
  const Eigen::Vector3d c = GraspScene::tablePose().translation(), h = GraspScene::tableHalfExtents();
  for (const auto& p_O : mesh_O.nodes) {
    const Eigen::Vector3d p = X_WO * p_O;
    if (!(std::abs(p.x() - c.x()) <= h.x() && std::abs(p.y() - c.y()) <= h.y())) {
      std::ostringstream m;
      m << std::setprecision(4) << "the object at (" << X_WO.translation().x() << ", "
        << X_WO.translation().y() << ") m reaches past the table top (x in [" << c.x() - h.x() << ", " << c.x() + h.x()
        << "], y in [" << c.y() - h.y() << ", " << c.y() + h.y() << "] m, world frame) and would fall off it";
      throw InputError(file, "object.position_xy_m", m.str());
    }
  }
}

}  // namespace

TetMesh buildObjectMesh(const ObjectSpec& spec) {
  if (spec.shape == "sphere") return makeSphere(spec.size_m.x() / 2, spec.cell_size_m);
  if (spec.shape == "ellipsoid") return makeEllipsoid(spec.size_m / 2, spec.cell_size_m);
  if (spec.shape == "box") return makeBox(spec.size_m, spec.cell_size_m);
  throw InputError("", "object.shape", "unknown shape '" + spec.shape + "'");
}

ResolvedObject resolveObject(const Scenario& scenario) {
  ResolvedObject r;
  const ObjectSpec& o = scenario.object;
  r.position_xy_m = o.position_xy_m;
  r.yaw_rad = o.yaw_rad;
  if (o.category.empty()) {
    r.mesh_O = buildObjectMesh(o);
    r.material = o.material;
    if (!o.damage_like.empty()) {
      // The catalog must outlive `like`: find() returns a reference into it.
      const ObjectCatalog catalog = loadObjectCatalogFor(o);
      const CategorySpec& like = catalog.find(o.damage_like);
      r.has_damage_rule = true;
      r.damage_rule = like.damage_rule;
      r.damage_thresholds = nominalObjectInstance(like).damage_thresholds;
    }
    return r;
  }
  const ObjectCatalog catalog = loadObjectCatalogFor(o);  // the catalog with object.catalog_overlay applied
  const CategorySpec& spec = catalog.find(o.category);
  Rng rng = Rng(scenario.seed).substream("object");
  const ObjectInstance inst = o.vary ? drawObjectInstance(spec, rng) : nominalObjectInstance(spec);
  r.mesh_O = buildMesh(spec, inst.size_scale);
  r.material = inst.material;
  r.position_xy_m += inst.offset_xy_m;
  r.yaw_rad += inst.yaw_rad;
  r.region = spec.region;
  r.has_damage_rule = true;
  r.damage_rule = spec.damage_rule;
  r.damage_thresholds = inst.damage_thresholds;
  return r;
}

GraspScene::GraspScene(const Scenario& scenario)
    : description_(loadUrdf(scenario.robot_urdf)), resolved_(resolveObject(scenario)) {
  const TetMesh& mesh = resolved_.mesh_O;
  PhysicsSettings settings = scenario.physics;
  if (scenario.auto_substeps)
    settings.substeps = std::max(settings.substeps, requiredSubsteps(mesh, resolved_.material, settings.step_us));
  world_ = std::make_unique<PhysicsWorld>(settings);

  table_ = world_->addStaticBox(tableHalfExtents(), tablePose(), scenario.table_friction);

  RobotMultibodyOptions options;
  options.time_step_s = world_->solverStepSeconds();
  robot_ = std::make_unique<RobotMultibody>(description_, world_->bullet(), Eigen::Isometry3d::Identity(), options);
  kinematics_ = std::make_unique<ArmKinematics>(description_);
  pads_[0] = robot_->collider("left_pad");
  pads_[1] = robot_->collider("right_pad");
  TWIN_DEMAND(pads_[0] && pads_[1], "robot has no pad colliders");

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& p : mesh.nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  X_WO_start_ = Eigen::Isometry3d::Identity();
  X_WO_start_.linear() = Eigen::AngleAxisd(resolved_.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WO_start_.translation() = Eigen::Vector3d(resolved_.position_xy_m.x(), resolved_.position_xy_m.y(),
                                              -lo.z() + settings.soft_margin_m + settings.rigid_margin_m);
  requireOnTable(mesh, X_WO_start_, scenario.source_file);
  try {
    object_ = &world_->addSoftBody(mesh, resolved_.material, X_WO_start_);
  } catch (const InputError& e) {
    throw namingFile(e, scenario.source_file);  // the world does not know the file
  }
  // Grasp frame: fingers close along its y axis, across the object's narrower horizontal side.
  X_WG_ = X_WO_start_;
  const Eigen::Vector3d extent = hi - lo;
  if (extent.x() < extent.y())
    X_WG_.linear() = X_WO_start_.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double top_z = X_WO_start_.translation().z() + hi.z();
  double z = resolved_.region == Region::top_cap ? top_z - kPadHalfHeight_m - kRimClearance_m
                                                 : std::min(X_WO_start_.translation().z(), top_z - kBelowTop_m);
  // Measured: at mid-height of the 95 mm PET cup the palm came down on the rim and crushed it
  // before the pads closed.
  z = std::max(z, top_z + kPalmClearance_m - palmAboveTcp(description_));
  const double lowest = std::max(kPadHalfHeight_m + kPadTableClearance_m, fingerTipsBelowTcp(description_) + kTipTableClearance_m);
  X_WG_.translation().z() = std::max(lowest, z);
}

}  // namespace twin
