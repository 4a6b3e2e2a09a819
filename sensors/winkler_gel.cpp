#include "sensors/winkler_gel.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace twin {

double carryLoadOnWinklerGel(std::vector<float>& lifted_mm, int W, PixelBox& box, double reach_mm, double cap_mm,
                             double load_N, double k_N_per_mm3, double pixel_area_mm2, std::vector<float>& scratch) {
  TWIN_DEMAND(k_N_per_mm3 > 0 && pixel_area_mm2 > 0 && reach_mm > 0, "Winkler gel needs k, pixel area and reach > 0");
  const PixelBox in = box;
  const auto clear = [&] {
    for (int v = in.v0; v <= in.v1; ++v) std::fill(lifted_mm.begin() + v * W + in.u0, lifted_mm.begin() + v * W + in.u1 + 1, 0.f);
    box = PixelBox{};
  };
  if (!(load_N > 0) || in.empty()) {
    clear();
    return 0.0;
  }
  // The pixels within reach, as values p = reach - g > 0, and their sum: at c = 0 below all of
  // them are pressed, so this pass is also the first Newton step's.
  scratch.clear();
  double sum = 0;
  for (int v = in.v0; v <= in.v1; ++v)
    for (int u = in.u0; u <= in.u1; ++u) {
      const float p = lifted_mm[v * W + u];
      if (p > 0.f) {
        scratch.push_back(p);
        sum += p;
      }
    }
  // Find c = reach - delta with f(c) = sum(max(0, p - c)) - V = 0, V the indented volume per pixel
  // area. f is convex, piecewise linear and decreasing, so Newton's method from c = 0 (where f >= 0
  // unless the load is out of reach) climbs to the root without overshoot and ends when the set of
  // pressed pixels stops changing; pixels left below c never return and are dropped as it goes.
  const double V = load_N / (k_N_per_mm3 * pixel_area_mm2);
  double c = 0.0;
  std::vector<float>& active = scratch;
  for (int iter = 0; iter < 64 && !active.empty(); ++iter) {
    std::size_t kept = active.size();
    if (iter > 0) {
      sum = 0;
      kept = 0;
      for (float p : active)
        if (p > c) {
          sum += p - c;
          active[kept++] = p;
        }
      active.resize(kept);
      if (kept == 0) break;
    }
    const double f = sum - V;
    const double step = f / static_cast<double>(kept);  // f' = -kept
    c += step;
    if (std::abs(step) <= 1e-9 * reach_mm) break;
  }
  // c < 0: the load is beyond reach; every pixel within reach is deepened by the same -c.
  const float cf = static_cast<float>(c), capf = static_cast<float>(cap_mm);
  box = PixelBox{};
  for (int v = in.v0; v <= in.v1; ++v) {
    int first = in.u1 + 1, last = in.u0 - 1;  // the row's pressed columns, added to the box once
    for (int u = in.u0; u <= in.u1; ++u) {
      float& x = lifted_mm[v * W + u];
      const float d = x > 0.f ? std::min(capf, x - cf) : 0.f;
      x = d > 0.f ? d : 0.f;
      if (x > 0.f) {
        first = std::min(first, u);
        last = u;
      }
    }
    if (first <= last) {
      box.add(first, v);
      box.add(last, v);
    }
  }
  return reach_mm - c;
}

}  // namespace twin
