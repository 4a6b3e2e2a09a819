// Stability regressions: a stiff object stays quiet for 10 s, a driven finger cannot pass through
// a soft block, and two runs of the same setup are bit-identical.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"
#include "sim/physics_world.h"
#include "sim/prismatic_probe.h"
#include "sim/soft_body.h"
#include "sim/stable_step.h"
#include "sim/tet_mesh_generators.h"

using namespace twin;

namespace {
Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}
double minNodeZ(const SoftBody& b) {
  double z = 1e9;
  for (int i = 0; i < b.nodeCount(); ++i) z = std::min(z, b.nodePosition(i).z());
  return z;
}
double maxNodeZ(const SoftBody& b) {
  double z = -1e9;
  for (int i = 0; i < b.nodeCount(); ++i) z = std::max(z, b.nodePosition(i).z());
  return z;
}
}  // namespace

TEST(SoftStability, StiffObjectSqueezedByAPlateStaysStableForTenSeconds) {
  SoftMaterial mat;
  mat.youngs_modulus_Pa = 1e6;
  mat.density_kg_m3 = 1000;
  const TetMesh cube = makeBox({0.04, 0.04, 0.04}, Eigen::Vector3i(3, 3, 3));
  PhysicsSettings s;
  s.substeps = requiredSubsteps(cube, mat, s.step_us);
  EXPECT_EQ(s.substeps, 2);  // L/c = 0.36 ms: two 250 us solver steps per 500 us step
  PhysicsWorld world(s);
  world.addStaticBox({0.2, 0.2, 0.01}, at(0, 0, -0.01), 0.5);
  SoftBody& body = world.addSoftBody(cube, mat, at(0, 0, 0.0215));
  ProbeSpec ps;
  ps.X_WP0 = at(0, 0, 0.0415 + 0.002 + 0.005);
  ps.max_force_N = 20;
  PrismaticProbe plate(world, ps);
  plate.setTarget(0.01);  // far below contact: the plate presses with its 20 N force cap
  double max_ke = 0;
  for (int i = 0; i < 20000; ++i) {
    world.step();
    ASSERT_TRUE(body.allFinite()) << "NaN at step " << i;
    if (i > 6000) max_ke = std::max(max_ke, body.kineticEnergy());  // quiet after 3 s of settling
  }
  // The plate's 20 N cap plus its weight on 1.6e-3 m^2 at E = 1 MPa is 1.37 % strain: quiet, on
  // the ground, not sunk into it, and the strain right.
  EXPECT_LT(max_ke, 1e-6) << "kinetic energy after settling (J)";
  EXPECT_GT(minNodeZ(body), 0.0);
  EXPECT_LT(body.centreOfMass().head<2>().norm(), 2e-3) << "lateral creep";
  const double strain = 1.0 - (maxNodeZ(body) - minNodeZ(body)) / 0.04;
  EXPECT_NEAR(strain / (plate.pushForce() / (1e6 * 0.04 * 0.04)), 1.0, 0.1) << "strain " << strain;
}

TEST(SoftStability, DrivenFingerIsStoppedBySoftBlockWithoutPassingThrough) {
  SoftMaterial mat;
  mat.youngs_modulus_Pa = 3e4;
  mat.density_kg_m3 = 150;
  const TetMesh block = makeBox({0.05, 0.05, 0.05}, 0.01);
  PhysicsSettings s;
  s.substeps = requiredSubsteps(block, mat, s.step_us);
  PhysicsWorld world(s);
  world.addStaticBox({0.2, 0.2, 0.01}, at(0, 0, -0.01), 0.8);
  SoftBody& body = world.addSoftBody(block, mat, at(0, 0, 0.0265));
  // A pad-sized finger closing on the block under force regulation to 5 N (about 10 kPa).
  ProbeSpec ps;
  ps.box_half_extents_m = {0.0125, 0.0105, 0.003};  // a GelSight-sized pad
  ps.X_WP0 = at(0, 0, 0.053 + 0.005);
  ps.max_force_N = 60;
  ps.friction = 0.5;
  PrismaticProbe finger(world, ps);
  for (int i = 0; i < 3000; ++i) {
    finger.regulateForce(5.0);
    world.step();
    ASSERT_TRUE(body.allFinite());
  }
  // The finger rests on (in) the block: its lowest point is above the ground by a good part of the
  // block, and no node has been pushed through the finger's surface to above it.
  const double finger_bottom = finger.pose().translation().z() - ps.box_half_extents_m.z();
  EXPECT_GT(finger_bottom, 0.03) << "finger passed into the block to " << finger_bottom;
  EXPECT_LT(std::abs(finger.velocity()), 1e-3);
  EXPECT_NEAR(-totalContactForce(world.nodeContacts(), finger.collider()).z(), 5.0, 0.1);
  const Eigen::Vector3d c = finger.pose().translation();
  for (int i = 0; i < body.nodeCount(); ++i) {
    const Eigen::Vector3d d = (body.nodePosition(i) - c).cwiseAbs();
    const bool inside = d.x() < ps.box_half_extents_m.x() && d.y() < ps.box_half_extents_m.y() &&
                        d.z() < ps.box_half_extents_m.z() - 1e-3;
    EXPECT_FALSE(inside) << "node " << i << " inside the finger";
  }
}

namespace {
std::vector<double> runOnce() {
  SoftMaterial mat;
  const TetMesh ball = makeSphere(0.02, 0.01);
  PhysicsSettings s;
  s.substeps = requiredSubsteps(ball, mat, s.step_us);
  PhysicsWorld world(s);
  world.addStaticBox({0.2, 0.2, 0.01}, at(0, 0, -0.01), 0.5);
  SoftBody& body = world.addSoftBody(ball, mat, at(0.001, 0, 0.03));
  ProbeSpec ps;
  ps.X_WP0 = at(0, 0, 0.06);
  PrismaticProbe plate(world, ps);
  plate.setTarget(0.02);
  for (int i = 0; i < 600; ++i) world.step();
  std::vector<double> state;
  for (int i = 0; i < body.nodeCount(); ++i)
    for (int k = 0; k < 3; ++k) {
      state.push_back(body.nodePosition(i)[k]);
      state.push_back(body.nodeVelocity(i)[k]);
    }
  state.push_back(plate.position());
  return state;
}
}  // namespace

TEST(SoftStability, SameSetupGivesBitIdenticalStates) {
  const auto a = runOnce();
  const auto b = runOnce();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

// A material no reader would pass (the scenario and catalog check their ranges) is refused when the
// body is made. Let through, a NaN Poisson ratio or a mass near the double range crashed inside
// Bullet's collision detection at the first step (found by fuzzing `twin calibrate squeeze-check`).
TEST(SoftStability, AMaterialOutsideThePhysicalRangeIsRefusedBeforeBulletSeesIt) {
  const TetMesh cube = makeBox({0.04, 0.04, 0.04}, Eigen::Vector3i(2, 2, 2));
  auto refused = [&](SoftMaterial m) {
    PhysicsWorld world(PhysicsSettings{});
    try {
      world.addSoftBody(cube, m, at(0, 0, 0.03));
    } catch (const InvariantError& e) {
      return std::string(e.what()).find("material out of range") != std::string::npos;
    }
    return false;
  };
  EXPECT_FALSE(refused(SoftMaterial{}));
  SoftMaterial m;
  m.poisson_ratio = std::nan("");
  EXPECT_TRUE(refused(m));
  m = SoftMaterial{};
  m.poisson_ratio = 0.5;  // incompressible: Lame's lambda is infinite
  EXPECT_TRUE(refused(m));
  m = SoftMaterial{};
  m.density_kg_m3 = 1e308;
  EXPECT_TRUE(refused(m));
  m = SoftMaterial{};
  m.youngs_modulus_Pa = 0;
  EXPECT_TRUE(refused(m));
  m = SoftMaterial{};
  m.damping_s = -1e-3;
  EXPECT_TRUE(refused(m));
}
