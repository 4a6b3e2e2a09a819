#pragma once
// The one declared set-up of the twin's calibration squeezes, shared by the replay of real trials
// and by the twin-produced recovery test, so that both measure the same simulated object.
//
//  mesh      pole-graded hemisphere, 8 cells across, polar grading 0.3, depth grading 0.6: 405 nodes,
//            shortest edge 0.076 R (graded_sphere_mesh.h says why graded, sphere_squeeze.h why half)
//  material  nu from the geometry, Kelvin-Voigt damping 0.002 s, surface friction 1.0; pads friction
//            0.8 (Bullet multiplies: 0.8). Density 4000 kg/m^3: four times fruit flesh, mass scaling
//            for a quasi-static squeeze (the stable step grows as sqrt(density), halving the substeps)
//  drive     closure at 20 mm/s. Both measured quasi-static with `twin calibrate squeeze-check`
//            (R 25 mm, E 2.7e5 Pa, 3 mm): E_fit / E = 1.2682 at 1000 kg/m^3 and 10 mm/s, 1.2683 at
//            20 mm/s, 1.2665 at 4000 kg/m^3 and 10 mm/s, 1.2656 at 4000 and 20 mm/s (4.2x faster);
//            at E = 1e6 Pa the same ratio was 1.2717 against 1.2715 at 2.7e5 (similarity in E)
//  physics   the twin's defaults (2 kHz, CG 1e-5), substeps raised to the stable step for E
#include "calibration/contact_geometry.h"
#include "calibration/twin/sphere_squeeze.h"

namespace twin::calibration {

/// The squeeze of a sphere of the geometry's radius and Poisson ratio with modulus E, closing to
/// max_closure_mm (both contacts together).
SphereSqueezeSpec twinCalibrationSqueeze(const SqueezeGeometry& geometry, double youngs_modulus_Pa,
                                         double max_closure_mm);

/// Largest closure a calibration squeeze simulates, as a share of the diameter (0.2: 20 % of R per
/// contact, twice the strain up to which Hertz holds). A few real trials crush far beyond it (a
/// banana closed 14 mm on its 34 mm); they are reported, not replayed or mapped.
constexpr double kMaxClosureOfDiameter = 0.2;
double maxCalibrationClosure_mm(const SqueezeGeometry& geometry);
/// Closure of a reference squeeze (twin_contact_law.h) that must cover trials needing up to need_mm
/// (largest compression + Hertz preload of the trials within the cap): x 1.3, because the twin
/// law's d_pre can come out larger than Hertz's, + 0.2 mm, capped at maxCalibrationClosure_mm.
double referenceClosure_mm(double need_mm, const SqueezeGeometry& geometry);

}  // namespace twin::calibration
