#include "calibration/twin/sphere_squeeze.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <btBulletDynamicsCommon.h>

#include "core/error.h"
#include "sim/damage_model.h"
#include "sim/ground_truth_observer.h"
#include "sim/physics_world.h"
#include "sim/prismatic_probe.h"
#include "sim/soft_body.h"
#include "sim/stable_step.h"

namespace twin::calibration {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

void requirePositive(double v, const char* field) {
  if (!(v > 0) || !std::isfinite(v))
    throw InputError("sphere squeeze", field, "expected a positive finite value, found " + std::to_string(v));
}

/// Running sums of one sample period.
struct Window {
  int steps = 0;
  double closure_m = 0, node_closure_m = 0, pad_N = 0, fixed_N = 0, motor_N = 0, peak_kPa = 0;
  void add(double c, double nc, double p, double f, double m, double peak) {
    ++steps;
    closure_m += c, node_closure_m += nc, pad_N += p, fixed_N += f, motor_N += m;
    peak_kPa = std::max(peak_kPa, peak);
  }
  SqueezeSample emit(double t_s) {
    SqueezeSample s;
    s.t_s = t_s;
    s.closure_mm = closure_m / steps * 1e3;
    s.node_closure_mm = node_closure_m / steps * 1e3;
    s.pad_force_N = pad_N / steps;
    s.fixed_pad_force_N = fixed_N / steps;
    s.actuator_force_N = motor_N / steps;
    s.peak_pressure_kPa = peak_kPa;
    *this = Window{};
    return s;
  }
};

}  // namespace

SphereSqueezeResult runSphereSqueeze(const SphereSqueezeSpec& spec) {
  requirePositive(spec.max_closure_m, "max_closure_m");
  requirePositive(spec.closure_rate_m_s, "closure_rate_m_s");
  requirePositive(spec.sample_rate_Hz, "sample_rate_Hz");
  const auto wall0 = std::chrono::steady_clock::now();
  const TetMesh mesh = makePoleGradedSphere(spec.mesh);
  const bool half = spec.mesh.hemisphere;
  const double R = spec.mesh.radius_m;
  // Closure of the whole sphere per metre of plate travel: the hemisphere is one contact of two.
  const double closure_per_travel = half ? 2.0 : 1.0;
  PhysicsSettings s = spec.physics;
  s.gravity_W = Eigen::Vector3d::Zero();  // see the header: the two pad contacts are the only loads
  s.substeps = std::max(s.substeps, requiredSubsteps(mesh, spec.material, s.step_us));
  PhysicsWorld world(s);

  double top = -1e9, bottom = 1e9;
  for (const auto& p : mesh.nodes) top = std::max(top, p.z()), bottom = std::min(bottom, p.z());
  // Node contacts engage when a node comes within the soft body's margin of a box face (a box's
  // own margin lies inside its half extents): measured, the force starts at this closure +- 0.02 mm.
  const double gap = s.soft_margin_m;
  const double pad_half = R + 0.01;  // pads wider than the sphere: no edge effects
  const btCollisionObject* ground =
      world.addStaticBox({pad_half, pad_half, 0.01}, at(0, 0, -0.01), half ? 0.0 : spec.pad_friction);
  const double z0 = gap - bottom;
  SoftBody& body = world.addSoftBody(mesh, spec.material, at(0, 0, z0));
  ProbeSpec ps;
  ps.box_half_extents_m = {pad_half, pad_half, 0.005};
  ps.X_WP0 = at(0, 0, z0 + top + gap + spec.approach_m / closure_per_travel + 0.005);
  ps.axis_P = {0, 0, -1};
  ps.friction = spec.pad_friction;
  ps.max_force_N = 1000;
  PrismaticProbe plate(world, ps);
  GroundTruthObserver observer(body, plate.collider(), half ? nullptr : ground, nullptr);

  DamageThresholds thresholds;
  if (spec.bruise_pressure_kPa) thresholds[DamageCriterion::contact_pressure_kPa] = *spec.bruise_pressure_kPa;
  DamageEvidence evidence;

  SphereSqueezeResult out;
  out.nodes = body.nodeCount();
  out.substeps = s.substeps;
  const double h = world.stepSeconds();
  const int steps_per_sample = std::max(1, static_cast<int>(std::lround(1.0 / (spec.sample_rate_Hz * h))));
  const double rest_extent_m = nodeExtentZ(body);
  const double q_end = (spec.approach_m + spec.max_closure_m) / closure_per_travel;
  const double rate = spec.closure_rate_m_s / closure_per_travel;
  double t_end = q_end / rate + spec.hold_s;
  Window window;
  int tenths_reported = 0;
  for (long step = 1;; ++step) {
    const double t = step * h;
    if (t > t_end + 1e-12) break;
    if (spec.progress && t >= (tenths_reported + 1) * 0.1 * t_end) {
      ++tenths_reported;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (wall >= spec.progress_after_wall_s) {
        char line[120];
        std::snprintf(line, sizeof line, "  squeeze: %d %% of %.3g s simulated, %.0f s wall\n", 10 * tenths_reported, t_end, wall);
        *spec.progress << line << std::flush;
      }
    }
    plate.setTarget(std::min(q_end, rate * t));
    world.step();
    // The body's nodes, and the plate and the contact forces: an overflowing contact (a mass near
    // the double range) turns the plate NaN while the nodes stay finite.
    if (!body.allFinite() || !std::isfinite(plate.position())) {
      out.finite = false;
      out.nonfinite_t_s = t;
      break;
    }
    const std::vector<NodeContact> contacts = world.nodeContacts();
    const GroundTruthSample gt = observer.sample(t, contacts, false);
    const double pad_N = -gt.finger[0].force_W.z();
    const double fixed_N = half ? totalContactForce(contacts, ground).z() : gt.finger[1].force_W.z();
    if (!std::isfinite(pad_N) || !std::isfinite(fixed_N)) {
      out.finite = false;
      out.nonfinite_t_s = t;
      break;
    }
    const double peak = std::max(gt.finger[0].peak_pressure_kPa, gt.finger[1].peak_pressure_kPa);
    const double closure_m = closure_per_travel * plate.position() - spec.approach_m;
    window.add(closure_m, closure_per_travel * (rest_extent_m - nodeExtentZ(body)), pad_N, fixed_N, plate.pushForce(), peak);
    if (spec.bruise_pressure_kPa && !out.ruptured) {
      evidence.peak_contact_pressure_kPa = std::max(evidence.peak_contact_pressure_kPa, peak);
      if (evaluateDamage(DamageRule::bruise_pressure, thresholds, evidence).damaged) {
        out.ruptured = true;
        out.rupture_force_N = pad_N;
        out.rupture_closure_mm = closure_m * 1e3;
        out.rupture_peak_pressure_kPa = peak;
        out.rupture_t_s = t;
        t_end = std::min(t_end, t + spec.post_rupture_s);
      }
    }
    if (window.steps == steps_per_sample) out.samples.push_back(window.emit(t));
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace twin::calibration
