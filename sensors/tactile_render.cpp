#include "sensors/tactile_render.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sensors/vector_clones.h"

namespace twin {
namespace {
template <typename T>
T ipow(T x, int n) {
  T r = 1;
  for (; n > 0; n >>= 1, x *= x)
    if (n & 1) r *= x;
  return r;
}
}  // namespace

Eigen::Matrix3d tactileLightDirections(const TactileOptics& o) {
  Eigen::Matrix3d L;
  const double el = o.light_elevation_deg * M_PI / 180.0;
  for (int c = 0; c < 3; ++c) {
    const double az = (o.light_azimuth_red_deg + 120.0 * c) * M_PI / 180.0;
    L.row(c) << std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el);
  }
  return L;
}

std::vector<float> makeTactileBackground(const TactileGrid& grid, const TactileOptics& o) {
  const Eigen::Matrix3d L = tactileLightDirections(o);
  const double hx = 0.5 * grid.widthMm(), hy = 0.5 * grid.heightMm();
  std::vector<float> bg(static_cast<std::size_t>(grid.pixels()) * 3);
  for (int v = 0; v < grid.height_px; ++v)
    for (int u = 0; u < grid.width_px; ++u) {
      const double x = grid.xMm(u) / hx, y = grid.yMm(v) / hy;  // [-1, 1] across the field
      const double vig = 1.0 - o.vignette * 0.5 * (x * x + y * y);
      for (int c = 0; c < 3; ++c) {
        // Each LED brightens the side of the field it shines from.
        const double tint = 1.0 + o.led_tint * (x * L(c, 0) + y * L(c, 1)) / std::max(1e-9, std::hypot(L(c, 0), L(c, 1)));
        bg[3 * (v * grid.width_px + u) + c] = static_cast<float>(o.background_rgb[c] * vig * tint);
      }
    }
  return bg;
}

std::vector<Eigen::Vector2d> markerRestPositionsPx(const TactileGrid& grid, const TactileOptics& o) {
  std::vector<Eigen::Vector2d> p;
  p.reserve(static_cast<std::size_t>(o.marker_rows) * o.marker_cols);
  const double du = static_cast<double>(grid.width_px) / o.marker_cols;
  const double dv = static_cast<double>(grid.height_px) / o.marker_rows;
  for (int r = 0; r < o.marker_rows; ++r)
    for (int c = 0; c < o.marker_cols; ++c) p.emplace_back((c + 0.5) * du - 0.5, (r + 0.5) * dv - 0.5);
  return p;
}

PixelBox markerStampBox(const TactileGrid& grid, const TactileOptics& o, double u_px, double v_px) {
  const double r = o.marker_radius_mm / grid.mm_per_px;
  PixelBox b;
  b.u0 = std::max(0, static_cast<int>(std::floor(u_px - r - 1)));
  b.u1 = std::min(grid.width_px - 1, static_cast<int>(std::ceil(u_px + r + 1)));
  b.v0 = std::max(0, static_cast<int>(std::floor(v_px - r - 1)));
  b.v1 = std::min(grid.height_px - 1, static_cast<int>(std::ceil(v_px + r + 1)));
  return b;
}

void stampMarker(const TactileGrid& grid, const TactileOptics& o, double u_px, double v_px,
                 std::vector<float>& mf) {
  const double r = o.marker_radius_mm / grid.mm_per_px;
  const PixelBox b = markerStampBox(grid, o, u_px, v_px);
  const double reach2 = (r + 0.5) * (r + 0.5);  // beyond it nothing is covered
  for (int v = b.v0; v <= b.v1; ++v)
    for (int u = b.u0; u <= b.u1; ++u) {
      // sqrt of the squares, not hypot: the distances are a few pixels, far from overflow, and
      // glibc's hypot cost 3 % of a tactile frame in contact (moved markers are re-stamped).
      const double d2 = (u - u_px) * (u - u_px) + (v - v_px) * (v - v_px);
      if (d2 >= reach2) continue;
      const double cover = std::clamp(r + 0.5 - std::sqrt(d2), 0.0, 1.0);  // one-pixel anti-aliased rim
      if (cover > 0) mf[v * grid.width_px + u] *= static_cast<float>(1.0 - o.marker_darkness * cover);
    }
}

Eigen::Vector3f shadingRatio(const TactileOptics& o, const Eigen::Matrix3d& L, float hx, float hy, float d) {
  // Single precision: the result becomes an 8-bit image value, and this runs per deformed pixel.
  // Normal of the coating as the camera sees it: the surface rises toward the camera by h.
  const float inv = 1.f / std::sqrt(1.f + hx * hx + hy * hy);
  const float nx = -hx * inv, ny = -hy * inv, nz = inv;
  const float s = static_cast<float>(L(0, 2));
  const float ka = static_cast<float>(o.ambient), kd = static_cast<float>(o.diffuse), ks = static_cast<float>(o.specular);
  const float flat = ka + kd * s + ks * static_cast<float>(ipow(std::max(0.0, L(0, 2)), o.shininess));
  const float r0 = static_cast<float>(o.light_distance_mm);
  const float att = (r0 * r0) / ((r0 - d) * (r0 - d)) / flat;
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const float lx = static_cast<float>(L(c, 0)), ly = static_cast<float>(L(c, 1)), lz = static_cast<float>(L(c, 2));
    const float nl = nx * lx + ny * ly + nz * lz;
    const float rv = 2.f * nl * nz - lz;  // reflection of l about n, dotted with the view (0, 0, 1)
    const float spec = rv > 0.f ? ks * ipow(rv, o.shininess) : 0.f;
    out[c] = att * (ka + kd * std::max(0.f, nl) + spec);
  }
  return out;
}

}  // namespace twin

namespace twin {
namespace {

constexpr int kPowBits = TactileShadingConstants::kPowBits;

// One row of shading, free-standing with restrict-qualified pointers, planar outputs and no
// branches so that it vectorises, in two passes that each keep their values in registers (one pass
// spilled a third of them): the normal and the attenuation per pixel, then the lights. rv^shininess
// by repeated squaring over the shininess's kBits bits, each bit's factor selected arithmetically
// (bit[b] is 0 or 1); max(x, 0) as (x + |x|) / 2, which is exact.
TWIN_VECTOR_CLONES
void normalsAndAttenuation(const TactileShadingConstants k, const float* __restrict gx, const float* __restrict gy,
                           const float* __restrict depth, const float* __restrict nbh, const float* __restrict sens,
                           int n, float* __restrict nx, float* __restrict ny, float* __restrict nz,
                           float* __restrict att, float* __restrict weight) {
  for (int i = 0; i < n; ++i) {
    const float inv = 1.f / std::sqrt(1.f + gx[i] * gx[i] + gy[i] * gy[i]);
    nx[i] = -gx[i] * inv;
    ny[i] = -gy[i] * inv;
    nz[i] = inv;
    const float dr = k.r0 - depth[i];
    att[i] = (k.r0 * k.r0) / (dr * dr) * k.inv_flat;
    // Untouched pixels get exactly 1: the ratio is finite there, and 0 x finite = 0.
    weight[i] = (nbh[i] != 0.f ? 1.f : 0.f) * sens[i];
  }
}

template <int kBits>
TWIN_VECTOR_CLONES void lightRatios(const TactileShadingConstants k, const float* __restrict nx,
                                    const float* __restrict ny, const float* __restrict nz,
                                    const float* __restrict att, const float* __restrict weight, int n,
                                    float* __restrict out_r, float* __restrict out_g, float* __restrict out_b) {
  float* const out[3] = {out_r, out_g, out_b};
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    float* __restrict o = out[c];
    for (int i = 0; i < n; ++i) {
      const float nl = nx[i] * k.lx[c] + ny[i] * k.ly[c] + nz[i] * k.lz[c];
      const float rv = 2.f * nl * nz[i] - k.lz[c];  // reflection of l about n, dotted with the view (0, 0, 1)
      float x = 0.5f * (rv + std::fabs(rv)), p = 1.f;
#pragma GCC unroll 10
      for (int b = 0; b < kBits; ++b) {
        p *= 1.f + k.bit[b] * (x - 1.f);
        x *= x;
      }
      const float ratio = att[i] * (k.ka + k.kd * 0.5f * (nl + std::fabs(nl)) + k.ks * p);
      o[i] = 1.f + weight[i] * (ratio - 1.f);
    }
  }
}

// One row's inputs to the shading from the height map's rows above (up), at (mid) and below (down),
// over columns [u0, u1] (out index u - u0): central-difference slopes (x grows with u, y with -v),
// the depth, and the sum of the pixel and its 4 neighbours (depths are >= 0, so it is zero iff all
// five are). Columns beyond the image repeat its edge; the interior runs without clamping, so that
// the loop vectorises.
TWIN_VECTOR_CLONES
void heightRowTerms(const float* __restrict up, const float* __restrict mid, const float* __restrict down, int W,
                    int u0, int u1, float inv2s, float* __restrict gx, float* __restrict gy, float* __restrict dep,
                    float* __restrict nbh) {
  const auto clamped = [&](int u) {
    const int k = u - u0;
    const float hl = mid[std::max(u - 1, 0)], hr = mid[std::min(u + 1, W - 1)];
    gx[k] = (hr - hl) * inv2s;
    gy[k] = (up[u] - down[u]) * inv2s;
    dep[k] = mid[u];
    nbh[k] = mid[u] + hl + hr + up[u] + down[u];
  };
  const int a = std::max(u0, 1), b = std::min(u1, W - 2);
  for (int u = u0; u < a && u <= u1; ++u) clamped(u);
  for (int u = std::max(b + 1, u0); u <= u1; ++u) clamped(u);
  float *ox = gx - u0, *oy = gy - u0, *od = dep - u0, *on = nbh - u0;
  for (int u = a; u <= b; ++u) {
    const float hl = mid[u - 1], hr = mid[u + 1];
    ox[u] = (hr - hl) * inv2s;
    oy[u] = (up[u] - down[u]) * inv2s;
    od[u] = mid[u];
    on[u] = mid[u] + hl + hr + up[u] + down[u];
  }
}

using LightRatios = void (*)(const TactileShadingConstants, const float*, const float*, const float*, const float*,
                             const float*, int, float*, float*, float*);

// The variant for a shininess of `bits` bits: the bits above it would multiply by exactly 1.
LightRatios lightRatiosFor(int bits) {
  static const LightRatios table[] = {lightRatios<1>, lightRatios<2>, lightRatios<3>, lightRatios<4>,
                                      lightRatios<5>, lightRatios<6>, lightRatios<7>, lightRatios<8>,
                                      lightRatios<9>, lightRatios<10>};
  static_assert(sizeof(table) / sizeof(table[0]) == kPowBits, "one variant per bit count");
  return table[bits - 1];
}

}  // namespace

TactileShader::TactileShader(const TactileOptics& o, const Eigen::Matrix3d& L) : k_{} {
  TWIN_DEMAND(o.shininess >= 1 && o.shininess < (1 << kPowBits), "tactile shininess must be in [1, 1023]");
  for (int c = 0; c < 3; ++c) {
    k_.lx[c] = static_cast<float>(L(c, 0));
    k_.ly[c] = static_cast<float>(L(c, 1));
    k_.lz[c] = static_cast<float>(L(c, 2));
  }
  k_.ka = static_cast<float>(o.ambient);
  k_.kd = static_cast<float>(o.diffuse);
  k_.ks = static_cast<float>(o.specular);
  k_.r0 = static_cast<float>(o.light_distance_mm);
  k_.inv_flat = 1.f / (k_.ka + k_.kd * k_.lz[0] + k_.ks * ipow(std::max(0.f, k_.lz[0]), o.shininess));
  for (int b = 0; b < kPowBits; ++b) k_.bit[b] = static_cast<float>((o.shininess >> b) & 1);
  int bits = 0;
  while ((o.shininess >> bits) != 0) ++bits;
  light_ratios_bits_ = bits;
}

void TactileShader::shadeRow(const float* slope_x, const float* slope_y, const float* depth_mm,
                             const float* neighbourhood, const float* sensitivity, int n, float* out) const {
  if (!sensitivity && static_cast<int>(ones_.size()) < n) ones_.assign(n, 1.f);
  planes_.resize(static_cast<std::size_t>(n) * 8);
  float *r = planes_.data(), *g = r + n, *b = g + n, *nx = b + n, *ny = nx + n, *nz = ny + n, *att = nz + n,
        *weight = att + n;
  normalsAndAttenuation(k_, slope_x, slope_y, depth_mm, neighbourhood, sensitivity ? sensitivity : ones_.data(), n, nx,
                        ny, nz, att, weight);
  lightRatiosFor(light_ratios_bits_)(k_, nx, ny, nz, att, weight, n, r, g, b);
  for (int i = 0; i < n; ++i) {
    out[3 * i] = r[i];
    out[3 * i + 1] = g[i];
    out[3 * i + 2] = b[i];
  }
}

void TactileShader::shadeBox(const std::vector<float>& height_mm, int W, int H, double mm_per_px, const PixelBox& box,
                             const float* sensitivity, std::vector<float>& out, const PenetrationSlopes* slopes) const {
  const int bw = box.empty() ? 0 : box.u1 - box.u0 + 1, bh = box.empty() ? 0 : box.v1 - box.v0 + 1;
  out.resize(static_cast<std::size_t>(bw) * bh * 3);  // every value is written below
  if (box.empty()) return;
  const float inv2s = static_cast<float>(0.5 / mm_per_px);
  terms_.resize(static_cast<std::size_t>(bw) * 4);
  float *gx = terms_.data(), *gy = gx + bw, *dep = gy + bw, *nbh = dep + bw;
  for (int v = box.v0; v <= box.v1; ++v) {
    const float* mid = &height_mm[v * W];
    heightRowTerms(&height_mm[std::max(v - 1, 0) * W], mid, &height_mm[std::min(v + 1, H - 1) * W], W, box.u0, box.u1,
                   inv2s, gx, gy, dep, nbh);
    if (slopes) {  // the depth and neighbourhood stay the height map's
      std::copy_n(&slopes->x[v * W + box.u0], bw, gx);
      std::copy_n(&slopes->y[v * W + box.u0], bw, gy);
    }
    shadeRow(gx, gy, dep, nbh, sensitivity ? sensitivity + v * W + box.u0 : nullptr, bw, &out[3 * (v - box.v0) * bw]);
  }
}

}  // namespace twin
