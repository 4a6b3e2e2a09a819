#pragma once
// The gel as a thin elastic layer under a known load (a Winkler foundation): pressed by an object
// whose gap to the undeformed gel surface is g(x, y), the gel is indented by d = max(0, delta - g)
// and pushes back with pressure k d, k = E_gel / thickness (N/mm^3). The approach delta is the one
// at which this pressure carries the load F: k * sum(d) * pixel area = F.
//
// Why: the simulated pads are rigid and the object's mesh is coarse (a few nodes touch a pad), so
// neither the nodes' pressures nor their penetration resolve the gel's imprint. The object's shape
// sets where the gel is pressed and the simulated contact force sets how much, so the gel's depth
// integral times k is the pad's normal force, as on a real gel.
#include <vector>

#include "sensors/tactile_heightmap.h"
#include "sensors/vector_path.h"

namespace twin {

/// `lifted_mm` holds reach - g on the pixels of `box` where g < reach (rasterizeIndentation of the
/// surface lowered by `reach_mm`) and 0 elsewhere; W is the image width. Replaces it in place by the
/// gel depth d (capped at cap_mm), shrinks `box` to the pixels with d > 0 and returns delta (mm).
/// A load the pixels within reach cannot carry (delta > reach) deepens them all evenly: the result
/// is then no longer exact, and the gel has bottomed out long before (reach = gel thickness).
/// load_N <= 0 clears the image and returns 0. Needs k > 0 and pixel_area_mm2 > 0.
double carryLoadOnWinklerGel(std::vector<float>& lifted_mm, int W, PixelBox& box, double reach_mm, double cap_mm,
                             double load_N, double k_N_per_mm3, double pixel_area_mm2);

/// Newton's sums of the solve: over the pixels p of `box` (image width W) within reach (p > 0) and
/// above the level (p > c; c < 0 when the load is beyond reach), the sum of p - c (in double) and
/// their count. The same bits on every VectorPath (a cap on it is for the test that says so).
struct LevelSums {
  double sum = 0;
  int count = 0;
};
LevelSums sumsAboveLevel(const float* image, int W, const PixelBox& box, double c,
                         VectorPath path = VectorPath::kWidest);

}  // namespace twin
