#include "controller/engineered_encoders.h"

#include <algorithm>
#include <cmath>

#include "controller/wrench_history_encoder.h"

namespace twin {
namespace {
constexpr int kN = EngineeredVisualEncoder::kSamples;
constexpr double kPadArea_mm2 = 20.75 * 25.25;  // docs/robot.md

// Sobel edge energy of an n x n plane, split into 8 orientation bins (soft, over [0, pi)), averaged
// into the 14 x 14 cells, written to channels ch0 .. ch0 + 7. `valid` (optional) masks samples
// whose 3 x 3 neighbourhood is not entirely valid; `norm` scales the magnitude.
void orientedEdges(const float* img, const unsigned char* valid, int n, int ch0, double norm,
                   Eigen::Ref<Eigen::MatrixXd> tokens) {
  const int cell = n / kVisualGrid;
  const double inv_area = 1.0 / (cell * cell);
  for (int y = 1; y + 1 < n; ++y) {
    for (int x = 1; x + 1 < n; ++x) {
      if (valid) {
        bool ok = true;
        for (int dy = -1; dy <= 1 && ok; ++dy)
          for (int dx = -1; dx <= 1 && ok; ++dx) ok = valid[(y + dy) * n + x + dx] != 0;
        if (!ok) continue;
      }
      const float* p = img + y * n + x;
      const double gx = (p[-n + 1] + 2 * p[1] + p[n + 1]) - (p[-n - 1] + 2 * p[-1] + p[n - 1]);
      const double gy = (p[n - 1] + 2 * p[n] + p[n + 1]) - (p[-n - 1] + 2 * p[-n] + p[-n + 1]);
      const double mag = std::sqrt(gx * gx + gy * gy) * norm;
      if (mag <= 0) continue;
      double theta = std::atan2(gy, gx);
      if (theta < 0) theta += M_PI;
      const double f = theta / (M_PI / 8);
      const int b0 = static_cast<int>(f) % 8;
      const double frac = f - std::floor(f);
      const int token = (y / cell) * kVisualGrid + (x / cell);
      tokens(token, ch0 + b0) += mag * (1 - frac) * inv_area;
      tokens(token, ch0 + (b0 + 1) % 8) += mag * frac * inv_area;
    }
  }
}

void downsample2(const float* src, int n, float* dst) {
  const int m = n / 2;
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x)
      dst[y * m + x] = 0.25f * (src[2 * y * n + 2 * x] + src[2 * y * n + 2 * x + 1] + src[(2 * y + 1) * n + 2 * x] +
                                src[(2 * y + 1) * n + 2 * x + 1]);
}
}  // namespace

EngineeredVisualEncoder::EngineeredVisualEncoder()
    : r_(kN * kN), g_(kN * kN), b_(kN * kN), intensity_(kN * kN), height_(kN * kN),
      coarse_(kN * kN / 4), coarser_(kN * kN / 16), valid_(kN * kN) {}

void EngineeredVisualEncoder::encode(const CameraFrameMsg& frame, const ImageRoi& roi, const VisualContext& context,
                                     Eigen::Ref<Eigen::MatrixXd> tokens) {
  tokens.setZero();
  const CameraIntrinsics& in = frame.intrinsics;
  const std::size_t npx = static_cast<std::size_t>(in.width_px) * in.height_px;
  const bool has_rgb = frame.rgb.size() == 3 * npx, has_depth = frame.depth_mm.size() == npx;
  const int size = roi.size_px > 0 ? roi.size_px : std::min(in.width_px, in.height_px);
  const Eigen::Matrix3d R = frame.X_WC.linear();
  const Eigen::Vector3d t = frame.X_WC.translation();
  // 1. Nearest-neighbour resampling of the ROI (and back-projection of its depth to heights in W).
  for (int y = 0; y < kN; ++y) {
    const int v = roi.v0 + static_cast<int>((y + 0.5) * size / kN);
    for (int x = 0; x < kN; ++x) {
      const int u = roi.u0 + static_cast<int>((x + 0.5) * size / kN);
      const int i = y * kN + x;
      const bool inside = u >= 0 && v >= 0 && u < in.width_px && v < in.height_px;
      const std::size_t p = inside ? static_cast<std::size_t>(v) * in.width_px + u : 0;
      r_[i] = inside && has_rgb ? frame.rgb[3 * p] : 0.f;
      g_[i] = inside && has_rgb ? frame.rgb[3 * p + 1] : 0.f;
      b_[i] = inside && has_rgb ? frame.rgb[3 * p + 2] : 0.f;
      intensity_[i] = 0.299f * r_[i] + 0.587f * g_[i] + 0.114f * b_[i];
      valid_[i] = 0;
      height_[i] = 0.f;
      if (inside && has_depth && frame.depth_mm[p] != 0 && in.fx > 0 && in.fy > 0) {
        const double z = frame.depth_mm[p] * 1e-3;
        const Eigen::Vector3d p_W = R * Eigen::Vector3d((u - in.cx) * z / in.fx, (v - in.cy) * z / in.fy, z) + t;
        height_[i] = static_cast<float>(p_W.z() - context.table_height_m);
        valid_[i] = 1;
      }
    }
  }
  // 2. Oriented edges at three scales (0-7, 8-15, 50-57) and depth-gradient energy (16-23).
  orientedEdges(intensity_.data(), nullptr, kN, 0, 1.0 / (4 * 255.0), tokens);
  downsample2(intensity_.data(), kN, coarse_.data());
  orientedEdges(coarse_.data(), nullptr, kN / 2, 8, 1.0 / (4 * 255.0), tokens);
  downsample2(coarse_.data(), kN / 2, coarser_.data());
  orientedEdges(coarser_.data(), nullptr, kN / 4, 50, 1.0 / (4 * 255.0), tokens);
  orientedEdges(height_.data(), valid_.data(), kN, 16, 1.0 / (4 * 0.01), tokens);  // per cm of height step
  // 3. Per-cell colour, texture, specular, height and histogram statistics.
  constexpr int cell = kN / kVisualGrid;
  for (int cr = 0; cr < kVisualGrid; ++cr) {
    for (int cc = 0; cc < kVisualGrid; ++cc) {
      const int token = cr * kVisualGrid + cc;
      double sr = 0, sg = 0, sb = 0, si = 0, si2 = 0, sr2 = 0, sg2 = 0, sb2 = 0, spec = 0, sat = 0, hc = 0, hs = 0;
      double sh = 0, sh2 = 0, hmax = 0, nvalid = 0, nobj = 0, lap = 0, nlap = 0;
      double hist[6] = {0, 0, 0, 0, 0, 0};
      for (int y = cr * cell; y < (cr + 1) * cell; ++y) {
        for (int x = cc * cell; x < (cc + 1) * cell; ++x) {
          const int i = y * kN + x;
          const double r = r_[i] / 255.0, g = g_[i] / 255.0, b = b_[i] / 255.0, I = intensity_[i] / 255.0;
          sr += r, sg += g, sb += b, si += I;
          sr2 += r * r, sg2 += g * g, sb2 += b * b, si2 += I * I;
          const double vmax = std::max({r, g, b}), vmin = std::min({r, g, b});
          const double s = vmax > 1e-6 ? (vmax - vmin) / vmax : 0.0;
          if (vmax > 0.9 && s < 0.15) spec += 1;  // near-white, unsaturated: a highlight
          sat += s;
          // Hue as an angle on the colour circle (opponent axes), weighted by saturation.
          const double a = r - 0.5 * (g + b), bb = 0.8660254 * (g - b);
          const double norm = std::sqrt(a * a + bb * bb);
          if (norm > 1e-6) hc += s * a / norm, hs += s * bb / norm;
          hist[std::min(5, static_cast<int>(I * 6))] += 1;
          if (valid_[i]) {
            const double h = height_[i];
            nvalid += 1, sh += h, sh2 += h * h, hmax = std::max(hmax, h);
            if (h > 0.006) nobj += 1;
            if (x > 0 && y > 0 && x + 1 < kN && y + 1 < kN && valid_[i - 1] && valid_[i + 1] && valid_[i - kN] && valid_[i + kN]) {
              lap += std::abs(height_[i - 1] + height_[i + 1] + height_[i - kN] + height_[i + kN] - 4 * h);
              nlap += 1;
            }
          }
        }
      }
      const double n = cell * cell;
      auto var = [n](double s1, double s2) { return std::max(0.0, s2 / n - (s1 / n) * (s1 / n)); };
      auto row = tokens.row(token);
      row(24) = sr / n, row(25) = sg / n, row(26) = sb / n, row(27) = si / n;
      row(28) = 4 * var(si, si2), row(29) = 4 * var(sr, sr2), row(30) = 4 * var(sg, sg2), row(31) = 4 * var(sb, sb2);
      row(32) = spec / n, row(33) = sat / n, row(34) = hc / n, row(35) = hs / n;
      row(36) = nvalid > 0 ? sh / nvalid / 0.1 : 0.0;  // per 10 cm
      row(37) = hmax / 0.1;
      row(38) = nvalid / n, row(39) = nobj / n;
      row(40) = nlap > 0 ? lap / nlap / 0.005 : 0.0;  // per 5 mm of curvature step
      row(41) = nvalid > 0 ? var(sh, sh2) * n / nvalid / 1e-4 : 0.0;  // per cm^2
      // Positional encoding of the cell centre (x, y in [0, 1]) at two frequencies.
      const double px = (cc + 0.5) / kVisualGrid, py = (cr + 0.5) / kVisualGrid;
      for (int k = 1; k <= 2; ++k) {
        row(42 + 4 * (k - 1)) = std::sin(M_PI * k * px);
        row(43 + 4 * (k - 1)) = std::cos(M_PI * k * px);
        row(44 + 4 * (k - 1)) = std::sin(M_PI * k * py);
        row(45 + 4 * (k - 1)) = std::cos(M_PI * k * py);
      }
      for (int k = 0; k < 6; ++k) row(58 + k) = hist[k] / n;
    }
  }
}

void EngineeredTactileEncoder::encode(const TactileInputs& inputs, Eigen::Ref<Eigen::VectorXd> code) {
  code.setZero();
  for (int f = 0; f < 2; ++f) {
    const TactileMsg* m = inputs.pad[f];
    if (!m) continue;
    double* c = code.data() + f * kPerPad;
    c[0] = m->in_contact ? 1.0 : 0.0;
    c[1] = m->contact_area_mm2 / kPadArea_mm2;
    c[2] = m->contact_centroid_mm.x() / 10.0;
    c[3] = m->contact_centroid_mm.y() / 10.0;
    c[4] = m->normal_force_estimate_N / 10.0;  // 0, as the indentation, when the pad reads no depth
    c[5] = m->max_indentation_mm / 2.0;
    c[6] = m->mean_shear_mm.x();
    c[7] = m->mean_shear_mm.y();
    c[8] = m->slip_indicator;
    // Marker-field moments (mm): mean and max displacement, radial (divergence-like: pressing
    // spreads markers outward) and tangential (curl-like: torsional slip) components.
    const double mpp = m->mm_per_px > 0 ? m->mm_per_px : 0.0;
    const double cx = 0.5 * m->width_px, cy = 0.5 * m->height_px;
    // Over the markers the pipeline found: a lost one's zero displacement is not the gel's.
    double sum = 0, mx = 0, div = 0, curl = 0, moved = 0;
    std::size_t tracked = 0;
    for (std::size_t i = 0; i < m->markers.size(); ++i) {
      if (i < m->marker_lost.size() && m->marker_lost[i]) continue;
      ++tracked;
      const Eigen::Vector4f& k = m->markers[i];
      const double du = k(2) * mpp, dv = k(3) * mpp;
      const double d = std::sqrt(du * du + dv * dv);
      sum += d, mx = std::max(mx, d);
      if (d > 0.05) moved += 1;
      const double rx = k(0) - cx, ry = k(1) - cy, r = std::sqrt(rx * rx + ry * ry);
      if (r > 1e-6) div += (rx * du + ry * dv) / r, curl += (rx * dv - ry * du) / r;
    }
    const double nm = static_cast<double>(std::max<std::size_t>(1, tracked));
    c[9] = sum / nm, c[10] = mx, c[11] = div / nm, c[12] = curl / nm, c[15] = moved / nm;
    // Image brightness and contrast (a sparse sample of the pad image).
    const std::size_t n = m->rgb.size();
    double s1 = 0, s2 = 0, cnt = 0;
    for (std::size_t i = 0; i + 2 < n; i += 3 * 16) {
      const double I = (m->rgb[i] + m->rgb[i + 1] + m->rgb[i + 2]) / (3 * 255.0);
      s1 += I, s2 += I * I, cnt += 1;
    }
    if (cnt > 0) {
      c[13] = s1 / cnt;
      c[14] = std::sqrt(std::max(0.0, s2 / cnt - c[13] * c[13])) * 4;
    }
  }
  if (inputs.ft) inputs.ft->encode(code.data() + 2 * kPerPad);
}

}  // namespace twin
