#pragma once
// A Bullet (twin_sim) squeeze of a soft FEM sphere between two rigid flat pads, driven in closure
// the way a position-servoed gripper closes, with the twin's bruise_pressure damage rule evaluated
// on the way. It is the bridge from calibrated parameters back into the twin: the replay of real
// trials (trial_replay.h) and the twin-produced recovery trials (twin_trial_synthesis.h) both run it.
//
// Geometry and the equivalence used: a static ground box is one pad, a plate on a prismatic joint
// (sim/prismatic_probe.h) is the other, and gravity is switched OFF. With no body force the sphere
// is loaded only by the two pad contacts, so in the sphere's frame this is exactly the symmetric
// two-pad squeeze that contact_geometry.h assumes (each contact carries the same force F, closure =
// sum of both indentations); that the ground stays put and the plate moves only moves the sphere's
// centre at half the closing speed, an inertial load that is negligible at these speeds. Switching
// gravity off is also closer to the real rig than keeping it: a gripper squeezes horizontally, so
// the fruit's weight is carried by pad friction, not by one of the two contacts.
//
// The declared set-up (twin_squeeze_setup.h) goes one symmetry further: only the upper hemisphere
// is meshed, its flat face on a frictionless ground, the squeeze's mirror plane. The plate's contact
// is then one of the two pad contacts, closure is twice the plate's travel, and the force is the
// same (measured: the full graded sphere gave E_fit / E = 1.258, the hemisphere 1.267).
//
// Closure is the plate's travel past geometric first contact (pad surfaces one contact margin from
// the sphere's extreme nodes, where Bullet's node contacts engage), read from the joint position the
// way a gripper reads its encoder. Pad force is the sum of the node contact forces on the plate (what
// a tactile pad integrates).
#include <optional>
#include <ostream>
#include <vector>

#include "calibration/twin/graded_sphere_mesh.h"
#include "sim/physics_settings.h"
#include "sim/soft_material.h"

namespace twin::calibration {

struct SphereSqueezeSpec {
  /// Radius and mesh (graded_sphere_mesh.h; polar_grading 1 and depth_grading 0 give the uniform
  /// cube-sphere of makeSphere). With `hemisphere`, only the upper half is simulated, its flat face
  /// on a frictionless ground: the mirror plane of the symmetric squeeze (nodes on it may slide but
  /// not cross it), so force is the same and closure is twice the plate's travel.
  GradedSphereSpec mesh;
  SoftMaterial material;
  double pad_friction = 0.8;         ///< Coulomb friction of the pads (Bullet multiplies by the object's)
  double max_closure_m = 0.003;      ///< closure at which the ramp stops (sum of both indentations)
  double closure_rate_m_s = 0.003;   ///< constant closing speed of the plate's position target
  double approach_m = 5e-4;          ///< the plate starts this far before first contact
  double hold_s = 0.05;              ///< time held at max_closure_m before the run ends
  double sample_rate_Hz = 100.0;     ///< samples average the physics steps of their period
  /// The twin's bruise_pressure rule: rupture when the peak node pressure (node normal force over
  /// its tributary area, the ground-truth observer's measure) reaches this; unset: never ruptures.
  std::optional<double> bruise_pressure_kPa;
  double post_rupture_s = 0.05;      ///< keep squeezing this long after rupture, then stop
  PhysicsSettings physics;           ///< gravity is forced to zero; substeps raised to the stable count
  /// If set, a line at every tenth of the simulated time once the run has taken
  /// progress_after_wall_s: a fine mesh or a stiff material runs for minutes (20 cells: 2.4 min
  /// on this machine), and a squeeze of seconds stays quiet.
  std::ostream* progress = nullptr;
  double progress_after_wall_s = 5.0;
};

struct SqueezeSample {
  double t_s = 0;
  double closure_mm = 0;          ///< plate travel past first contact (negative before contact)
  /// Shortening of the sphere's node extent along the squeeze axis: the closure without the contact
  /// layer between node and pad (Bullet resolves node contacts a margin off the surface, softly).
  double node_closure_mm = 0;
  double pad_force_N = 0;         ///< normal force of the moving pad on the sphere (node contacts)
  double fixed_pad_force_N = 0;   ///< normal force of the fixed pad, or of the mirror plane for a hemisphere
                                  ///< (equals pad_force_N when quasi-static)
  double actuator_force_N = 0;    ///< the plate motor's force (what a gripper's current sensing reports)
  double peak_pressure_kPa = 0;   ///< largest node pressure on either pad in this period
};

struct SphereSqueezeResult {
  std::vector<SqueezeSample> samples;
  bool ruptured = false;
  double rupture_force_N = 0;       ///< pad force of the step at which the damage rule fired
  double rupture_closure_mm = 0;
  double rupture_peak_pressure_kPa = 0;
  double rupture_t_s = 0;
  bool finite = true;               ///< false if the body, the plate or a pad force went non-finite (the run stops there)
  double nonfinite_t_s = 0;         ///< when it did
  int nodes = 0;
  int substeps = 1;
  double wall_s = 0;
};

/// Runs one squeeze. Throws InputError for a non-positive radius, cell size, closure or rate.
SphereSqueezeResult runSphereSqueeze(const SphereSqueezeSpec& spec);

}  // namespace twin::calibration
