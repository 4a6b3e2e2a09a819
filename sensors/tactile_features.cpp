#include "sensors/tactile_features.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sensors/tactile_block_mask.h"
#include "sensors/tactile_feature_rows.h"
#include "sensors/tactile_reference_gain.h"
#include "sensors/vector_clones.h"

namespace twin {

namespace {

constexpr int kBlock = 2;  // the contact mask's blocks are kBlock x kBlock pixels
static_assert(kBlock == 2, "featureRow sums blocks of two pixels per row");

// The photometric inversion's constants (tactile_features.h, "depth"): the inverse light matrix,
// row-major, and the quadratic's terms.
struct ShadingInversion {
  double Linv[9];
  double scale;   // ratio sum -> g_c = ratio_c * S_flat
  double A, alpha, r0, offset_mm;
};

// Depth (mm) of n contact blocks from their per-channel ratio sums, in double precision, one block
// per lane: the same operations, in the same order, as a block taken alone. Square roots take a
// safe argument where the result is not used, so every block takes the same path.
TWIN_VECTOR_CLONES
void invertShading(const float* __restrict s0, const float* __restrict s1, const float* __restrict s2, int n,
                   const ShadingInversion& q, float* __restrict depth_mm) {
  const ShadingInversion p = q;  // a local copy: the compiler need not reload it after each store
  for (int i = 0; i < n; ++i) {
    const double g0 = static_cast<double>(s0[i]) * p.scale, g1 = static_cast<double>(s1[i]) * p.scale,
                 g2 = static_cast<double>(s2[i]) * p.scale;
    const double v0 = p.Linv[0] * g0 + p.Linv[1] * g1 + p.Linv[2] * g2;
    const double v1 = p.Linv[3] * g0 + p.Linv[4] * g1 + p.Linv[5] * g2;
    const double v2 = p.Linv[6] * g0 + p.Linv[7] * g1 + p.Linv[8] * g2;
    const double beta = -2.0 * p.A * v2, gamma = v0 * v0 + v1 * v1 + v2 * v2;
    const double disc = std::max(0.0, beta * beta - 4.0 * p.alpha * gamma);
    const double att = (-beta - std::sqrt(disc)) / (2.0 * p.alpha);
    const bool lit = att > 0;
    const double d = lit ? p.r0 * (1.0 - 1.0 / std::sqrt(lit ? att : 1.0)) : 0.0;
    depth_mm[i] = static_cast<float>(std::max(0.0, d + p.offset_mm));
  }
}

// max(m, x_0 .. x_{n-1}) for finite x >= 0: four running maxima, which give the same value as one
// (the maximum of a set does not depend on the order it is taken in).
double maxOf(const double* x, int n, double m) {
  double m0 = m, m1 = m, m2 = m, m3 = m;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    m0 = std::max(m0, x[i]);
    m1 = std::max(m1, x[i + 1]);
    m2 = std::max(m2, x[i + 2]);
    m3 = std::max(m3, x[i + 3]);
  }
  for (; i < n; ++i) m0 = std::max(m0, x[i]);
  return std::max(std::max(m0, m1), std::max(m2, m3));
}

// lit[i] = 1 for the contact blocks with photometric data (mask[i] != 0, valid[i] > 0), else 0.
void markLitBlocks(const std::uint8_t* __restrict mask, const std::uint8_t* __restrict valid, int n,
                   std::uint8_t* __restrict lit) {
  for (int i = 0; i < n; ++i) lit[i] = static_cast<std::uint8_t>((mask[i] != 0) & (valid[i] > 0));
}

// out[i] = depth[i] where lit[i], else 0.
void copyLitDepths(const float* __restrict depth, const std::uint8_t* __restrict lit, int n, float* __restrict out) {
  for (int i = 0; i < n; ++i) out[i] = lit[i] ? depth[i] : 0.f;
}

}  // namespace

double calibrateNormalForce(const std::vector<NormalForceSample>& samples) {
  double sif = 0, sii = 0;
  for (const auto& s : samples) {
    if (!(s.indentation_integral_mm3 > 0)) continue;  // presses the pipeline did not see carry no information on k
    sif += s.indentation_integral_mm3 * s.force_N;
    sii += s.indentation_integral_mm3 * s.indentation_integral_mm3;
  }
  if (!(sii > 0))
    throw InputError("", "normal force calibration", "needs at least one press with a positive indentation integral");
  return sif / sii;
}

TactileFeatureExtractor::TactileFeatureExtractor(const TactileGrid& grid, const TactileOptics& optics,
                                                 std::vector<float> background_rgb, const TactilePipelineParams& params)
    : grid_(grid), optics_(optics), bg_(std::move(background_rgb)), params_(params) {
  TWIN_DEMAND(static_cast<int>(bg_.size()) == grid.pixels() * 3, "background size must be width * height * 3");
  const Eigen::Matrix3d L = tactileLightDirections(optics);
  Linv_ = L.inverse();
  const double s = L(0, 2);
  TWIN_DEMAND(optics.ambient / s < optics.diffuse,
              "the depth inversion needs ambient < diffuse * sin(light elevation)");
  // Reciprocals of the background, per channel and of its luma: the per-pixel loops multiply.
  const int N = grid.pixels();
  inv_bg_.resize(static_cast<std::size_t>(N) * 3);
  inv_luma_.resize(N);
  for (int i = 0; i < N; ++i) {
    for (int c = 0; c < 3; ++c) inv_bg_[3 * i + c] = 1.f / bg_[3 * i + c];
    inv_luma_[i] = 1.f / (bg_[3 * i] + bg_[3 * i + 1] + bg_[3 * i + 2]);
  }
  setGainScaledBackground();
  rest_px_ = markerRestPositionsPx(grid, optics);  // until a reference frame is given
  rest_weight_.assign(rest_px_.size(), 0.0);
}

void TactileFeatureExtractor::setGainScaledBackground() {
  const std::size_t N = bg_.size() / 3;
  // Where the LEDs are bright enough to saturate the camera, the frame can read no more than 255.
  for (int c = 0; c < 3; ++c) {
    gain_bg_[c].resize(N);
    for (std::size_t i = 0; i < N; ++i) gain_bg_[c][i] = std::min(255.f, static_cast<float>(gain_[c]) * bg_[3 * i + c]);
  }
}

void TactileFeatureExtractor::computeLumaRatio(const std::vector<std::uint8_t>& rgb, const Eigen::Vector3d& gain) {
  const int N = grid_.pixels();
  luma_ratio_.resize(N);
  const float g0 = static_cast<float>(1.0 / gain[0]), g1 = static_cast<float>(1.0 / gain[1]),
              g2 = static_cast<float>(1.0 / gain[2]);
  for (int i = 0; i < N; ++i)
    luma_ratio_[i] = (rgb[3 * i] * g0 + rgb[3 * i + 1] * g1 + rgb[3 * i + 2] * g2) * inv_luma_[i];
}

double TactileFeatureExtractor::trackMarker(const Eigen::Vector2d& around, Eigen::Vector2d& centre) const {
  const int W = grid_.width_px, H = grid_.height_px;
  const double R = params_.marker_search_radius_mm / grid_.mm_per_px;
  const int u0 = std::max(0, static_cast<int>(std::floor(around.x() - R)));
  const int u1 = std::min(W - 1, static_cast<int>(std::ceil(around.x() + R)));
  const int v0 = std::max(0, static_cast<int>(std::floor(around.y() - R)));
  const int v1 = std::min(H - 1, static_cast<int>(std::ceil(around.y() + R)));
  const float dark = static_cast<float>(params_.dark_ratio);
  double sw = 0, su = 0, sv = 0;
  for (int v = v0; v <= v1; ++v) {
    const float* lr = &luma_ratio_[v * W];
    float rw = 0, ru = 0;
    for (int u = u0; u <= u1; ++u) {
      // Dead pixels are exactly black (ratio 0): they would pull the centroid, and a real tracker
      // masks them.
      const float w = lr[u] > 0.f ? std::max(0.f, dark - lr[u]) : 0.f;
      rw += w;
      ru += w * static_cast<float>(u);
    }
    sw += rw;
    su += ru;
    sv += static_cast<double>(rw) * v;
  }
  if (sw > 0) centre = Eigen::Vector2d(su / sw, sv / sw);
  return sw;
}

void TactileFeatureExtractor::setReferenceFrame(const std::vector<std::uint8_t>& raw) {
  TWIN_DEMAND(static_cast<int>(raw.size()) == grid_.pixels() * 3, "reference frame size");
  dead_pixels_.learn(raw, grid_.width_px, grid_.height_px);
  const std::vector<std::uint8_t>& rgb = dead_pixels_.corrected(raw);
  gain_ = estimateReferenceGain(rgb, grid_, optics_, inv_bg_);
  setGainScaledBackground();
  // The blocks where gain x background misses the reference frame by more than a quarter of the
  // contact threshold: a blurred image's dots spread past the blocks that markValidBlocks sets
  // aside. On a sharp pad none do (8-bit rounding leaves at most 6 of the threshold's 48).
  reference_rgb_ = rgb;
  blockPass(rgb, gain_);
  model_miss_blocks_.clear();
  for (int k = 0; k < static_cast<int>(diff_.size()); ++k)
    if (valid_[k] && diff_[k] > 0.25f * blockThresholdSum()) model_miss_blocks_.push_back(k);
  computeLumaRatio(rgb, gain_);
  const auto design = markerRestPositionsPx(grid_, optics_);
  rest_px_ = design;
  for (std::size_t m = 0; m < design.size(); ++m) rest_weight_[m] = trackMarker(design[m], rest_px_[m]);
}

void TactileFeatureExtractor::blockPass(const std::vector<std::uint8_t>& rgb, const Eigen::Vector3d& gain) {
  const int W = grid_.width_px, H = grid_.height_px, B = kBlock, bw = W / B, bh = H / B, nb = bw * bh;
  diff_.assign(nb, 0.f);
  const float ig[3] = {static_cast<float>(1.0 / gain[0]), static_cast<float>(1.0 / gain[1]), static_cast<float>(1.0 / gain[2])};
  const float dark = static_cast<float>(params_.dark_ratio);
  // One pass over the pixels, accumulated per 2 x 2 block; blocks with a dark pixel, and their
  // neighbours, carry no photometric data (markValidBlocks). The ratios to the background that the
  // depth inversion needs are summed later, for contact blocks only.
  dark_.assign(nb, 0);
  // Per pixel, then per block (tactile_feature_rows.h). The luma ratio is kept for the marker tracker.
  luma_ratio_.resize(grid_.pixels());
  for (int v = 0; v < bh * B; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * W;
    const FeatureRowInput in{&rgb[3 * row], {&gain_bg_[0][row], &gain_bg_[1][row], &gain_bg_[2][row]}, &inv_luma_[row]};
    featureRow(in, ig, dark, bw, &luma_ratio_[row], &diff_[(v / B) * bw], &dark_[(v / B) * bw]);
  }
  // Columns and rows outside the whole blocks are not in the pass; the tracker may still read them.
  if (bw * B < W || bh * B < H) computeLumaRatio(rgb, gain);
  valid_.resize(nb);
  markValidBlocks(dark_.data(), bw, bh, mask_scratch_, valid_.data());
}

float TactileFeatureExtractor::blockThresholdSum() const {
  // The threshold is on a block's mean pixel difference (summed over channels): here on its sum.
  return static_cast<float>(params_.contact_threshold_dn) * static_cast<float>(kBlock * kBlock);
}

void TactileFeatureExtractor::extract(TactileMsg& msg, TactileDiagnostics& diag) {
  const int W = grid_.width_px, H = grid_.height_px;
  TWIN_DEMAND(static_cast<int>(msg.rgb.size()) == W * H * 3, "tactile image size");
  const std::vector<std::uint8_t>& rgb = dead_pixels_.corrected(msg.rgb);
  const Eigen::Vector3d gain = gain_;
  diag.gain = gain;
  const int B = kBlock, bw = W / B, bh = H / B, nb = bw * bh;
  diag.block_px = B;
  diag.blocks_w = bw;
  diag.blocks_h = bh;
  blockPass(rgb, gain);
  const float ig[3] = {static_cast<float>(1.0 / gain[0]), static_cast<float>(1.0 / gain[1]), static_cast<float>(1.0 / gain[2])};
  std::vector<std::uint8_t>& mask = diag.mask_blocks;
  const float thr_sum = blockThresholdSum();
  // Where the background model misses the reference frame (blurred dots' halos), a block must also
  // differ from the reference frame itself: the pad at rest is then never contact.
  const std::size_t ref_row = static_cast<std::size_t>(W) * 3;
  for (const int k : model_miss_blocks_) {
    if (!valid_[k] || !(diff_[k] > thr_sum)) continue;
    const std::size_t p0 = (static_cast<std::size_t>(k / bw) * B * W + static_cast<std::size_t>(k % bw) * B) * 3;
    int sum = 0;
    for (int r = 0; r < B; ++r)
      for (std::size_t i = p0 + r * ref_row; i < p0 + r * ref_row + 3 * B; ++i)
        sum += std::abs(int(rgb[i]) - int(reference_rgb_[i]));
    if (!(static_cast<float>(sum) > thr_sum)) diff_[k] = 0.f;
  }
  contactMaskFromBlocks(diff_.data(), valid_.data(), bw, bh, thr_sum, mask_scratch_, mask);

  // Photometric depth inversion per contact block: the blocks' ratio sums gathered first, then
  // inverted together (vectorised).
  const Eigen::Matrix3d L = tactileLightDirections(optics_);
  const double s = L(0, 2), K = optics_.diffuse, A = optics_.ambient / s;
  const double flat = optics_.ambient + optics_.diffuse * s;
  ShadingInversion inv;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) inv.Linv[3 * r + c] = Linv_(r, c);
  inv.scale = flat / (B * B);
  inv.A = A;
  inv.alpha = A * A - K * K;  // < 0, checked in the constructor
  inv.r0 = optics_.light_distance_mm;
  inv.offset_mm = params_.depth_offset_mm;
  diag.depth_blocks_mm.assign(nb, 0.f);
  const double block_area_mm2 = B * B * grid_.mm_per_px * grid_.mm_per_px;
  int count = 0;
  double sx = 0, sy = 0;
  lit_blocks_.clear();
  holes_.clear();
  for (auto& row : ratio_sums_) row.clear();
  for (auto& row : row_ratio_sums_) row.resize(bw);
  // Each block row's contact blocks lie in [row_begin, row_end) (empty where it has none): the
  // passes over contact blocks below visit those spans only.
  row_begin_.assign(bh, 0);
  row_end_.assign(bh, 0);
  for (int by = 0; by < bh; ++by) {
    const std::uint8_t* mask_row = &mask[by * bw];
    int first = 0, last = bw - 1;
    while (first < bw && !mask_row[first]) ++first;
    if (first == bw) continue;
    while (!mask_row[last]) --last;
    row_begin_[by] = first;
    row_end_[by] = last + 1;
    const std::size_t row0 = static_cast<std::size_t>(B * by) * W, row1 = row0 + W;
    blockRatioSumsRow(&rgb[3 * row0], &rgb[3 * row1], &inv_bg_[3 * row0], &inv_bg_[3 * row1], ig, first, last + 1,
                      row_ratio_sums_[0].data(), row_ratio_sums_[1].data(), row_ratio_sums_[2].data());
    for (int bx = first; bx <= last; ++bx) {
      const int k = by * bw + bx;
      if (!mask[k]) continue;
      ++count;
      const double xc = grid_.xMm(bx * B + 0.5 * (B - 1)), yc = grid_.yMm(by * B + 0.5 * (B - 1));
      sx += xc;
      sy += yc;
      if (valid_[k] == 0) {  // a marker-covered block: no photometric data, filled in below
        holes_.push_back(k);
        continue;
      }
      lit_blocks_.push_back(k);
      for (int c = 0; c < 3; ++c) ratio_sums_[c].push_back(row_ratio_sums_[c][bx - first]);
    }
  }
  const int n_lit = static_cast<int>(lit_blocks_.size());
  lit_depth_mm_.resize(static_cast<std::size_t>(n_lit));
  invertShading(ratio_sums_[0].data(), ratio_sums_[1].data(), ratio_sums_[2].data(), n_lit, inv, lit_depth_mm_.data());
  for (int i = 0; i < n_lit; ++i) diag.depth_blocks_mm[lit_blocks_[i]] = lit_depth_mm_[i];
  // Marker-covered contact blocks have no photometric depth: fill them from their neighbours
  // (inpainting, inward from the hole's rim), so markers do not dent the integral.
  filled_.resize(nb);
  if (!holes_.empty()) markLitBlocks(mask.data(), valid_.data(), nb, filled_.data());
  for (int pass = 0; pass < 16 && !holes_.empty(); ++pass) {
    std::size_t kept = 0;
    just_filled_.clear();
    for (std::size_t h = 0; h < holes_.size(); ++h) {
      const int k = holes_[h], bx = k % bw, by = k / bw;
      float sum = 0;
      int n = 0;
      const int nbr[4] = {bx > 0 ? k - 1 : -1, bx + 1 < bw ? k + 1 : -1, by > 0 ? k - bw : -1, by + 1 < bh ? k + bw : -1};
      for (int q : nbr)
        if (q >= 0 && filled_[q] == 1) sum += diag.depth_blocks_mm[q], ++n;
      if (n > 0) {
        diag.depth_blocks_mm[k] = sum / n;
        just_filled_.push_back(k);  // usable from the next pass
      } else {
        holes_[kept++] = k;
      }
    }
    holes_.resize(kept);
    for (int k : just_filled_) filled_[k] = 1;
  }
  // A mask below the minimum area (noise blocks the opening kept) is no contact: every contact
  // signal is then 0, as the message promises, not a centroid or shear of noise.
  const double area = count * block_area_mm2;
  msg.in_contact = count > 0 && area >= params_.min_contact_area_mm2;
  msg.contact_area_mm2 = msg.in_contact ? area : 0.0;
  msg.contact_centroid_mm = msg.in_contact ? Eigen::Vector2d(sx / count, sy / count) : Eigen::Vector2d::Zero();

  // Integral and a noise-robust maximum (3 x 3 block mean, i.e. over 0.38 x 0.38 mm, of the
  // blocks with photometric depth). The neighbours come from a copy with a one-block border where
  // a block without photometric depth (or outside the image) holds 0 and counts 0: adding 0 leaves
  // the sum's bits as skipping it would, so the loop needs no bounds or validity tests.
  // Outside a row's span every block is 0 in the copy and has mean 0, which leaves the maximum
  // (>= 0) as it is; inside it the blocks are added in index order, as over the whole image.
  const int pw = bw + 2;
  lit_depth_padded_.assign(static_cast<std::size_t>(pw) * (bh + 2), 0.f);
  lit_padded_.assign(static_cast<std::size_t>(pw) * (bh + 2), 0);
  double integral = 0, dmax = 0;
  for (int by = 0; by < bh; ++by) {
    const int b0 = row_begin_[by], n = row_end_[by] - b0, k0 = by * bw + b0, kp0 = (by + 1) * pw + b0 + 1;
    if (n == 0) continue;
    markLitBlocks(&mask[k0], &valid_[k0], n, &lit_padded_[kp0]);
    copyLitDepths(&diag.depth_blocks_mm[k0], &lit_padded_[kp0], n, &lit_depth_padded_[kp0]);
    for (int i = 0; i < n; ++i)
      if (mask[k0 + i]) integral += diag.depth_blocks_mm[k0 + i];
  }
  block_means_.resize(bw);
  for (int by = 0; by < bh; ++by) {
    const int b0 = row_begin_[by], n = row_end_[by] - b0;
    if (n == 0) continue;
    // The rows above and below may reach further than this one: their blocks are only neighbours.
    blockMeansRow(&lit_depth_padded_[by * pw + b0], &lit_padded_[by * pw + b0], pw, n, &mask[by * bw + b0],
                  block_means_.data());
    dmax = maxOf(block_means_.data(), n, dmax);
  }
  diag.indentation_integral_mm3 = integral * block_area_mm2;
  msg.depth_valid = gain.minCoeff() >= params_.min_channel_gain;
  const bool depth = msg.in_contact && msg.depth_valid;
  msg.max_indentation_mm = depth ? dmax : 0.0;
  msg.normal_force_estimate_N = depth ? params_.normal_force_k_N_per_mm3 * diag.indentation_integral_mm3 : 0.0;

  // Markers.
  msg.markers.resize(rest_px_.size());
  msg.marker_lost.assign(rest_px_.size(), 0);
  std::vector<Eigen::Vector2d> p_in, d_in;  // rest positions and displacements (mm) of in-contact markers
  p_in.reserve(rest_px_.size());
  d_in.reserve(rest_px_.size());
  diag.markers_lost = 0;
  for (std::size_t m = 0; m < rest_px_.size(); ++m) {
    Eigen::Vector2d c = rest_px_[m];
    const double w = trackMarker(rest_px_[m], c);
    const bool lost = !(w > 0.3 * rest_weight_[m]) || rest_weight_[m] <= 0;
    if (lost) {
      ++diag.markers_lost;
      msg.marker_lost[m] = 1;
      c = rest_px_[m];
    }
    const Eigen::Vector2d d = c - rest_px_[m];
    msg.markers[m] = Eigen::Vector4f(static_cast<float>(rest_px_[m].x()), static_cast<float>(rest_px_[m].y()),
                                     static_cast<float>(d.x()), static_cast<float>(d.y()));
    const int bx = std::clamp(static_cast<int>(c.x() + 0.5) / B, 0, bw - 1);
    const int by = std::clamp(static_cast<int>(c.y() + 0.5) / B, 0, bh - 1);
    if (!lost && mask[by * bw + bx]) {
      p_in.emplace_back(grid_.xMm(rest_px_[m].x()), grid_.yMm(rest_px_[m].y()));
      d_in.emplace_back(d.x() * grid_.mm_per_px, -d.y() * grid_.mm_per_px);  // image v grows with -y
    }
  }
  diag.markers_in_contact = static_cast<int>(p_in.size());
  msg.mean_shear_mm = Eigen::Vector2d::Zero();
  msg.slip_indicator = 0;
  msg.slip_markers = msg.in_contact ? static_cast<int>(p_in.size()) : 0;
  if (msg.in_contact && !p_in.empty()) {
    Eigen::Vector2d pm = Eigen::Vector2d::Zero(), dm = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < p_in.size(); ++i) {
      pm += p_in[i];
      dm += d_in[i];
    }
    pm /= static_cast<double>(p_in.size());
    dm /= static_cast<double>(p_in.size());
    msg.mean_shear_mm = dm;
    if (p_in.size() >= 3) {
      // Best rigid in-plane motion (small rotation): d_i = t + theta * z x (p_i - pm).
      double num = 0, den = 0, rms = 0;
      for (std::size_t i = 0; i < p_in.size(); ++i) {
        const Eigen::Vector2d q = p_in[i] - pm, e = d_in[i] - dm;
        num += q.x() * e.y() - q.y() * e.x();
        den += q.squaredNorm();
        rms += d_in[i].squaredNorm();
      }
      const double theta = den > 0 ? num / den : 0.0;
      rms = std::sqrt(rms / p_in.size());
      const double tol = std::max(params_.slip_abs_tol_mm, params_.slip_rel_tol * rms);
      int deviating = 0;
      for (std::size_t i = 0; i < p_in.size(); ++i) {
        const Eigen::Vector2d q = p_in[i] - pm;
        const Eigen::Vector2d r = d_in[i] - dm - theta * Eigen::Vector2d(-q.y(), q.x());
        deviating += r.norm() > tol;
      }
      msg.slip_indicator = static_cast<double>(deviating) / p_in.size();
    }
  }
}

}  // namespace twin
