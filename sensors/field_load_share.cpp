#include "sensors/field_load_share.h"

#include <algorithm>
#include <cmath>

#include "sensors/winkler_gel.h"

namespace twin {
namespace {

// The length of [lo, hi] inside [-half, half].
double overlap(double lo, double hi, double half) { return std::max(0.0, std::min(hi, half) - std::max(lo, -half)); }

}  // namespace

double fieldLoadShare(const TactileGrid& field, const TactileContactInput& input, const Eigen::Vector2d& window_half_mm,
                      double gel_thickness_mm, double k_N_per_mm3, FieldLoadShareScratch& scratch,
                      double reach_hint_mm) {
  TactileGrid coarse;
  coarse.mm_per_px = kLoadShareCoarsening * field.mm_per_px;
  const double half_w = std::max(window_half_mm.x(), 0.5 * field.widthMm());
  const double half_h = std::max(window_half_mm.y(), 0.5 * field.heightMm());
  // Even cell counts keep a cell edge on G's axes, where the field is centred.
  coarse.width_px = 2 * static_cast<int>(std::ceil(half_w / coarse.mm_per_px));
  coarse.height_px = 2 * static_cast<int>(std::ceil(half_h / coarse.mm_per_px));
  PixelBox box;
  // A margin over the hint for the coarse cells' own rounding; the whole gel if the press gets there.
  double reach = reach_hint_mm > 0 ? std::min(gel_thickness_mm, 1.05 * reach_hint_mm + 0.01) : gel_thickness_mm;
  for (;; reach = gel_thickness_mm) {
    scratch.depth_mm.assign(static_cast<std::size_t>(coarse.pixels()), 0.f);
    box = PixelBox{};
    rasterizeDepth(coarse, input, 2 * gel_thickness_mm, scratch.depth_mm, box, reach, false, scratch.raster);
    if (box.empty() && reach >= gel_thickness_mm) return 1.0;
    if (box.empty()) continue;
    const double approach = carryLoadOnWinklerGel(scratch.depth_mm, coarse.width_px, box, reach, gel_thickness_mm,
                                                  input.normal_load_N, k_N_per_mm3, coarse.mm_per_px * coarse.mm_per_px);
    if (approach < reach || reach >= gel_thickness_mm) break;
  }
  const double c = coarse.mm_per_px, fw = 0.5 * field.widthMm(), fh = 0.5 * field.heightMm();
  double inside = 0, total = 0;
  for (int v = box.v0; v <= box.v1; ++v) {
    const double y = coarse.yMm(v);
    const double wy = overlap(y - 0.5 * c, y + 0.5 * c, fh) / c;
    for (int u = box.u0; u <= box.u1; ++u) {
      const double d = scratch.depth_mm[static_cast<std::size_t>(v * coarse.width_px + u)];
      if (d <= 0) continue;
      const double x = coarse.xMm(u);
      total += d;
      inside += d * wy * overlap(x - 0.5 * c, x + 0.5 * c, fw) / c;
    }
  }
  return total > 0 ? std::min(1.0, inside / total) : 1.0;
}

bool pressReachesBeyondField(const TactileGrid& field, const TactileContactInput& input,
                             const Eigen::Vector2d& window_half_mm, double touching_gap_mm) {
  const double fw = 0.5 * field.widthMm(), fh = 0.5 * field.heightMm();
  for (const Eigen::Vector3f& p : input.vertices_G_mm) {
    const double x = std::abs(p.x()), y = std::abs(p.y());
    if (p.z() < touching_gap_mm && x <= window_half_mm.x() && y <= window_half_mm.y() && (x > fw || y > fh)) return true;
  }
  return false;
}

}  // namespace twin
