#include "sensors/d435i_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "sensors/d435i_rows.h"

namespace twin::sensors {
namespace {

// Rec. 709 luminance Y of a linear RGB colour.
float linearLuminance(const Eigen::Vector3f& rgb) { return 0.2126f * rgb.x() + 0.7152f * rgb.y() + 0.0722f * rgb.z(); }

constexpr double kPi = 3.14159265358979323846;

// Acklam's rational approximation of the inverse standard normal CDF (relative error < 1.2e-9).
double inverseNormalCdf(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double plow = 0.02425, phigh = 1 - plow;
  if (p < plow) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > phigh) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

double decodeSrgb(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double encodeSrgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

}  // namespace

// Per-pixel Gaussian draws must cost about a nanosecond (a 640x480 frame needs ~1.2 million), so
// Box-Muller per draw is out. Instead: 4096 equiprobable quantiles of N(0, 1) (a stratified picture
// of the distribution out to 3.67 sigma, small enough to stay in L1), indexed by 12-bit slices of a
// counter-based hash (d435i_rows.h).
const std::vector<float>& depthNoiseQuantiles() {
  static const std::vector<float> table = [] {
    std::vector<float> t(std::size_t{1} << d435i_rows::kGaussBits);
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<float>(inverseNormalCdf((i + 0.5) / t.size()));
    return t;
  }();
  return table;
}

CameraSettings::CameraSettings() : intrinsics(d435iIntrinsics(640, 480)) {}

double d435iFocalPx(int width_px, int height_px, double hfov_deg) {
  TWIN_DEMAND(width_px > 0 && height_px > 0, "image size must be positive");
  TWIN_DEMAND(hfov_deg > 1 && hfov_deg < 179, "HFOV must lie in (1, 179) degrees");
  const double f_imager = 0.5 * kD435iImagerWidthPx / std::tan(0.5 * hfov_deg * kPi / 180.0);
  // The mode scales the imager to cover the output, then crops the centre.
  return f_imager * std::max(static_cast<double>(width_px) / kD435iImagerWidthPx,
                             static_cast<double>(height_px) / kD435iImagerHeightPx);
}

CameraIntrinsics d435iIntrinsics(int width_px, int height_px, double hfov_deg) {
  CameraIntrinsics K;
  K.width_px = width_px;
  K.height_px = height_px;
  K.fx = K.fy = d435iFocalPx(width_px, height_px, hfov_deg);
  K.cx = 0.5 * (width_px - 1);
  K.cy = 0.5 * (height_px - 1);
  return K;
}

double stereoFocalPx(const CameraSettings& s) { return s.intrinsics.fx; }

double depthNoiseRms_m(double z_m, const CameraSettings& s) {
  return z_m * z_m * s.depth.subpixel / (stereoFocalPx(s) * s.depth.baseline_m);
}

double minRange_m(const CameraSettings& s) {
  if (s.depth.min_range_m > 0) return s.depth.min_range_m;
  return stereoFocalPx(s) * s.depth.baseline_m / s.depth.max_disparity_px;
}

Eigen::Vector3f blackbodyRgb(double kelvin) {
  const double t = std::clamp(kelvin, 1000.0, 40000.0) / 100.0;
  double r, g, b;
  if (t <= 66) {
    r = 255;
    g = 99.4708025861 * std::log(t) - 161.1195681661;
  } else {
    r = 329.698727446 * std::pow(t - 60, -0.1332047592);
    g = 288.1221695283 * std::pow(t - 60, -0.0755148492);
  }
  if (t >= 66) b = 255;
  else if (t <= 19) b = 0;
  else b = 138.5177312231 * std::log(t - 10) - 305.0447927307;
  auto lin = [](double v) { return decodeSrgb(std::clamp(v, 0.0, 255.0) / 255.0); };
  const double lg = std::max(lin(g), 1e-6);
  return Eigen::Vector3f(static_cast<float>(lin(r) / lg), 1.0f, static_cast<float>(lin(b) / lg));
}

D435iModel::D435iModel(const CameraSettings& settings) : settings_(settings) {
  const auto& d = settings_.depth;
  TWIN_DEMAND(d.baseline_m > 0 && d.subpixel >= 0 && d.max_disparity_px > 0, "invalid depth model settings");
  TWIN_DEMAND(d.dark_return_hi > d.dark_return_lo, "dark_return_hi must exceed dark_return_lo");
  f_px_ = stereoFocalPx(settings_);
  z_min_m_ = minRange_m(settings_);
  noise_k_ = d.subpixel / (f_px_ * d.baseline_m);

  // RGB noise as a lookup: output level for (input level, noise quantile). sigma^2 = read^2 + shot*L
  // in linear units, carried through the sRGB curve by a central difference (which also tapers
  // the noise at black and at saturation). 256 equiprobable quantiles (out to 2.9 sigma) are
  // plenty for 8-bit output and keep the table at 64 KiB, so a channel costs one byte load. Level
  // 255 is the renderer's clip: light at or above full scale, which the sensor clips after its
  // noise too, so it stays flat 255 (a blown highlight has no noise).
  const auto& c = settings_.rgb;
  rgb_lut_.assign(256 * 256, 255);
  for (int v = 0; v < 255; ++v) {
    const double L = decodeSrgb(v / 255.0);
    const double sigma = std::sqrt(c.read_noise * c.read_noise + c.shot_noise * L);
    const double sigma_dn = 0.5 * (encodeSrgb(L + sigma) - encodeSrgb(std::max(L - sigma, 0.0))) * 255.0;
    for (int q = 0; q < 256; ++q) {
      const double out = v + sigma_dn * inverseNormalCdf((q + 0.5) / 256.0);
      rgb_lut_[static_cast<std::size_t>(v) * 256 + static_cast<std::size_t>(q)] =
          static_cast<std::uint8_t>(std::clamp(std::lround(out), 0L, 255L));
    }
  }
}

ImagingParams D435iModel::imagingParams() const {
  const auto& c = settings_.rgb;
  ImagingParams p;
  p.light_scale = static_cast<float>(c.light_scale);
  // The camera divides by the colour of the light it assumes (white_balance_K): light of
  // illuminant_K then comes out tinted by their ratio (warmer than assumed: reddish). The ratio is
  // scaled to unit luminance, so that a mismatch either way tints grey without brightening it;
  // equal temperatures give exactly (1, 1, 1).
  Eigen::Vector3f wb = Eigen::Vector3f::Ones();
  if (c.illuminant_K != c.white_balance_K) {
    wb = blackbodyRgb(c.illuminant_K).cwiseQuotient(blackbodyRgb(c.white_balance_K));
    wb /= linearLuminance(wb);
  }
  p.gain_rgb = wb * static_cast<float>(c.exposure);
  p.glare = static_cast<float>(c.glare);
  return p;
}

void D435iModel::apply(const RenderOutput& render, Rng& rng, std::vector<std::uint8_t>& rgb,
                       std::vector<std::uint16_t>& depth_mm) const {
  const std::uint64_t seed_depth = rng.next();
  const std::uint64_t seed_rgb = rng.next();
  applyDepth(render, seed_depth, depth_mm);
  applyRgb(render, seed_rgb, rgb);
}

d435i_rows::DepthPixelParams D435iModel::depthPixelParams() const {
  const auto& d = settings_.depth;
  d435i_rows::DepthPixelParams p;
  p.z_min = static_cast<float>(z_min_m_);
  p.z_max = static_cast<float>(d.max_range_m);
  p.noise_k = static_cast<float>(noise_k_);
  p.edge_rel = static_cast<float>(d.edge_discontinuity);
  p.ret_hi = static_cast<float>(d.dark_return_hi);
  p.inv_ret_span = 1.0f / static_cast<float>(d.dark_return_hi - d.dark_return_lo);
  p.spec_thr = static_cast<int>(std::ceil(d.specular_threshold * 255.0 - 1e-9));
  p.cos_mirror = static_cast<float>(std::cos(d.specular_mirror_deg * kPi / 180.0));
  p.cos_grazing = static_cast<float>(std::cos(d.specular_grazing_deg * kPi / 180.0));
  return p;
}

void D435iModel::applyDepth(const RenderOutput& render, std::uint64_t seed, std::vector<std::uint16_t>& depth_mm) const {
  const int W = render.width_px, H = render.height_px;
  const std::size_t n = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  TWIN_DEMAND(render.depth_m.size() == n && render.material.size() == 4 * n, "render output size mismatch");
  depth_mm.resize(n);
  const auto& d = settings_.depth;
  const float* Z = render.depth_m.data();
  if (!d.enabled) {
    for (std::size_t i = 0; i < n; ++i)
      depth_mm[i] = Z[i] > 0 ? static_cast<std::uint16_t>(std::clamp(std::lround(Z[i] * 1000.0), 1L, 65535L)) : 0;
    return;
  }
  const d435i_rows::DepthPixelParams p = depthPixelParams();
  const float* gauss = depthNoiseQuantiles().data();
  const float fB = static_cast<float>(f_px_ * d.baseline_m);
  const int band = std::max(0, d.edge_band_px);
  std::vector<std::uint8_t> occluded(static_cast<std::size_t>(W));
  d435i_rows::StereoScratch stereo;
  std::vector<float> normal(static_cast<std::size_t>(W)), uniform(static_cast<std::size_t>(W));

  for (int y = 0; y < H; ++y) {
    const float* zr = Z + static_cast<std::size_t>(y) * W;
    if (d.stereo_occlusion) d435i_rows::stereoOcclusionRow(zr, W, fB, stereo, occluded.data());
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(W);
    d435i_rows::depthDrawsRow(seed, row, gauss, {normal.data(), uniform.data()}, W);
    const std::uint8_t* mat = render.material.data() + 4 * row;
    std::uint16_t* out_row = depth_mm.data() + row;
    // Far side of a depth edge: the correlation window sees both surfaces. The common case (a
    // one-pixel band, away from the image border) runs vectorised; the rest pixel by pixel.
    // The band: a jump between two neighbours k - 1 and k pixels away along a row or column (k <=
    // band), the nearer surface beyond it. Each jump is judged between neighbours, as the
    // correlation sees it: judged against this pixel's own depth, an oblique plane's slope over
    // the band counted as a jump (edge_band_px 16 left 6 % of the plain scene valid).
    auto pixelByPixel = [&](int u) {
      const float z = zr[u];
      bool edge = false;
      const auto at = [&](int uu, int yy) { return Z[static_cast<std::size_t>(yy) * W + uu]; };
      for (const auto& [du, dv] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        float previous = z;
        for (int b = 1; !edge && b <= band; ++b) {
          const int uu = u + b * du, yy = y + b * dv;
          if (uu < 0 || uu >= W || yy < 0 || yy >= H) break;
          const float zn = at(uu, yy);
          edge = zn > 0 && zn < previous - p.edge_rel * previous;
          previous = zn;
        }
      }
      const std::size_t i = static_cast<std::size_t>(u);
      out_row[u] = d435i_rows::depthValue(z, normal[i], uniform[i], mat + 4 * u, occluded[i] != 0 || edge, p);
    };
    if (band == 1 && y > 0 && y < H - 1 && W > 2) {
      d435i_rows::depthRowInterior(zr, W, normal.data(), uniform.data(), mat, occluded.data(), p, 1, W - 1, out_row);
      pixelByPixel(0);
      pixelByPixel(W - 1);
    } else {
      for (int u = 0; u < W; ++u) pixelByPixel(u);
    }
  }
}

void D435iModel::applyRgb(const RenderOutput& render, std::uint64_t seed, std::vector<std::uint8_t>& rgb) const {
  const std::size_t n = static_cast<std::size_t>(render.width_px) * static_cast<std::size_t>(render.height_px);
  TWIN_DEMAND(render.rgba.size() == 4 * n, "render output size mismatch");
  rgb.resize(3 * n);
  const std::uint8_t* src = render.rgba.data();
  std::uint8_t* dst = rgb.data();
  if (!settings_.rgb.enabled) {
    for (std::size_t i = 0; i < n; ++i) {
      dst[3 * i] = src[4 * i];
      dst[3 * i + 1] = src[4 * i + 1];
      dst[3 * i + 2] = src[4 * i + 2];
    }
    return;
  }
  const std::uint8_t* lut = rgb_lut_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t r = d435i_rows::hash64(seed, i);
    const std::uint8_t* p = src + 4 * i;
    std::uint8_t* q = dst + 3 * i;
    q[0] = lut[(static_cast<std::size_t>(p[0]) << 8) | (r & 0xff)];
    q[1] = lut[(static_cast<std::size_t>(p[1]) << 8) | ((r >> 8) & 0xff)];
    q[2] = lut[(static_cast<std::size_t>(p[2]) << 8) | ((r >> 16) & 0xff)];
  }
}

}  // namespace twin::sensors
