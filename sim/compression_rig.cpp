#include "sim/compression_rig.h"

#include <algorithm>
#include <chrono>

#include "sim/physics_world.h"
#include "sim/prismatic_probe.h"
#include "sim/soft_body.h"
#include "sim/stable_step.h"

namespace twin {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

}  // namespace

CompressionResult runCompression(const TetMesh& mesh, const SoftMaterial& material, const CompressionSetup& setup,
                                 PhysicsSettings s) {
  s.substeps = std::max(s.substeps, requiredSubsteps(mesh, material, s.step_us));
  PhysicsWorld world(s);
  world.addStaticBox({0.2, 0.2, 0.01}, at(0, 0, -0.01), setup.surface_friction);
  const double gap = s.soft_margin_m + s.rigid_margin_m;  // node-to-surface contact distance
  const double z0 = setup.half_height_m + gap;
  SoftBody& body = world.addSoftBody(mesh, material, at(0, 0, z0));
  ProbeSpec ps;
  ps.box_half_extents_m = {0.06, 0.06, 0.005};
  const double plate_start = z0 + setup.half_height_m + gap + 0.002 + 0.005;  // plate bottom 2 mm above contact
  ps.X_WP0 = at(0, 0, plate_start);
  ps.axis_P = {0, 0, -1};
  ps.max_force_N = 100;
  ps.friction = setup.surface_friction;
  PrismaticProbe plate(world, ps);

  CompressionResult out;
  out.substeps = s.substeps;
  out.nodes = body.nodeCount();
  for (int i = 0; i < setup.settle_steps; ++i) world.step();
  out.free_height_m = nodeExtentZ(body);
  const Eigen::Vector3d com0 = body.centreOfMass();
  double top = -1e9;
  for (int i = 0; i < body.nodeCount(); ++i) top = std::max(top, body.nodePosition(i).z());
  const double contact_q = plate_start - 0.005 - top - gap;
  const int total = setup.ramp_steps + setup.hold_steps;
  auto hold_start = std::chrono::steady_clock::now();
  for (int i = 0; i < total; ++i) {
    if (i == setup.ramp_steps) hold_start = std::chrono::steady_clock::now();
    const double f = std::min(1.0, static_cast<double>(i) / setup.ramp_steps);
    plate.setTarget(contact_q + f * setup.press_m);
    world.step();
    out.finite = out.finite && body.allFinite();
    if (i >= total - setup.average_steps) {
      out.force_plate_N += -totalContactForce(world.nodeContacts(), plate.collider()).z() / setup.average_steps;
      out.force_motor_N += plate.pushForce() / setup.average_steps;
    }
  }
  const double hold_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - hold_start).count();
  out.ms_per_step_hold = setup.hold_steps > 0 ? hold_s * 1e3 / setup.hold_steps : 0;
  out.approach_m = out.free_height_m - nodeExtentZ(body);
  out.plate_error_m = plate.position() - (contact_q + setup.press_m);
  out.lateral_drift_m = (body.centreOfMass() - com0).head<2>().norm();
  return out;
}

}  // namespace twin
