#pragma once
// Sensor model of an Intel RealSense D435i-like RGB-D camera, applied to a noise-free render.
//
// Depth (active IR stereo, depth origin at the left imager, right imager B = 50 mm along +x):
//  - noise: Gaussian, RMS = Z^2 * s / (f * B) (Intel's tuning guide; f = the mode's focal length in
//    pixels, d435iFocalPx below; s = subpixel accuracy), then quantised to uint16 millimetres;
//  - invalid (0) where nothing is hit, closer than the minimum range f*B/max_disparity or beyond
//    max range;
//  - invalid where the right imager cannot see the point (stereo occlusion): on the far surface
//    beside the left edge of every nearer object, a band f*B*(1/Z_near - 1/Z_far) ~ f*B*dZ/Z^2
//    pixels wide, computed exactly per row from the rendered depth;
//  - invalid on the far side of a depth discontinuity, edge_band_px wide, where the correlation
//    window straddles two surfaces;
//  - invalid where the IR return is too weak to match: return = albedo * (1 - specular) * cos(i);
//    dropout probability rises linearly from 0 at dark_return_hi to 1 at dark_return_lo (visible
//    albedo stands in for the IR albedo);
//  - invalid on specular surfaces (specular >= specular_threshold) viewed near the mirror direction
//    (the projector's dots saturate) or at grazing incidence (the dots reflect away).
// RGB: exposure, white balance for an illuminant colour temperature, light intensity scale and
// glare are applied in the renderer's shader (ImagingParams); here only sensor noise (read +
// shot noise, in linear units, added in the encoded domain through a per-level table).
// All randomness comes from the twin::Rng passed in: two 64-bit draws per frame seed a
// counter-based generator indexed by pixel, so the same seed gives the same image.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/messages.h"
#include "core/rng.h"
#include "sensors/d435i_rows.h"
#include "sensors/mesh_renderer.h"

namespace twin::sensors {

struct DepthModelSettings {
  bool enabled = true;                 ///< false: depth = true depth quantised, no noise, no invalids except no-hit
  double baseline_m = 0.050;           ///< left-right imager baseline (D435i: 50 mm)
  double subpixel = 0.08;              ///< subpixel accuracy s of the disparity search (typ. 0.05-0.1)
  double max_disparity_px = 126;       ///< disparity search range; sets the minimum range f*B/126
  double min_range_m = 0;              ///< 0 = derived: f*B/max_disparity (0.27 m at 1280 x 720, 0.161 m at 640 x 480)
  double max_range_m = 6.0;            ///< farther returns are dropped
  bool stereo_occlusion = true;        ///< invalidate points the right imager cannot see
  double edge_discontinuity = 0.03;    ///< relative depth jump (dZ/Z) between neighbours that marks an edge
  int edge_band_px = 1;                ///< invalid pixels on the far side of such an edge
  double dark_return_lo = 0.03;        ///< IR return below which a pixel is always invalid
  double dark_return_hi = 0.08;        ///< IR return above which it is always valid
  double specular_threshold = 0.5;     ///< surfaces with specular >= this can lose their depth
  double specular_mirror_deg = 12.0;   ///< within this angle of the mirror direction: saturated, invalid
  double specular_grazing_deg = 70.0;  ///< beyond this incidence angle: dots reflected away, invalid
};

struct RgbModelSettings {
  bool enabled = true;          ///< false: the rendered colour as is, no noise
  double exposure = 1.0;        ///< linear gain on scene radiance (1 = nominal exposure)
  double light_scale = 1.0;     ///< scales every light and the ambient (lighting stress), 0.2-2
  double illuminant_K = 6500;   ///< colour temperature of the scene lighting
  double white_balance_K = 6500;  ///< what the camera's white balance assumes; a mismatch tints the image
  double glare = 0.3;           ///< weight of the broad highlight lobe on shiny surfaces
  double read_noise = 0.002;    ///< read noise RMS, fraction of full scale (linear)
  double shot_noise = 0.0004;   ///< shot noise variance per unit linear signal (sigma^2 = read^2 + shot*L)
};

/// Everything that configures the emulated camera. Defaults: D435i depth stream at 640x480.
struct CameraSettings {
  CameraIntrinsics intrinsics;  ///< of the emitted images (depth and colour are aligned to it)
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< default mounting pose (optical frame)
  double near_m = 0.05;         ///< render clip planes (the sensor's range limits are in depth)
  double far_m = 20.0;
  DepthModelSettings depth;
  RgbModelSettings rgb;
  CameraSettings();
};

/// The D435i's depth imagers are 1280 x 800 pixels; `hfov_deg` (87 by the datasheet) spans their
/// 1280 columns, which the 1280 x 720 mode keeps whole (87 x 56.2 deg; the sheet says 87 x 58).
/// Every other mode scales the imager by max(W / 1280, H / 800) to cover W x H and crops the centre:
/// 848 x 480 keeps the width (87 x 56.5 deg), 640 x 480 keeps the height and crops the width
/// (scale 0.6: 76.7 x 61.3 deg, fx 404.6 px). That 0.6 is the ratio of published 640 x 480 and
/// 1280 x 720 calibrations of D435-series cameras (e.g. fx about 385-390 and 640-650 px).
constexpr int kD435iImagerWidthPx = 1280, kD435iImagerHeightPx = 800;
/// Focal length in pixels of a W x H mode (square pixels), as above.
double d435iFocalPx(int width_px, int height_px, double hfov_deg = 87.0);
/// D435i-like pinhole intrinsics of a W x H mode: fx = fy = d435iFocalPx, principal point at the
/// image centre ((W-1)/2, (H-1)/2 in pixel-centre coordinates). 640x480 and 848x480 are the usual
/// depth modes; any size is accepted.
CameraIntrinsics d435iIntrinsics(int width_px, int height_px, double hfov_deg = 87.0);

/// Stereo focal length in pixels used by the noise, minimum-range and occlusion models: the output
/// image's fx. The output is the depth stream, whose disparities are counted in its own pixels, so
/// a calibrated `intrinsics.fx` moves the occlusion bands and the noise with the image.
double stereoFocalPx(const CameraSettings& s);
/// The depth noise model: RMS = Z^2 * s / (f * B), metres.
double depthNoiseRms_m(double z_m, const CameraSettings& s);
/// Minimum range, metres: explicit, or f*B/max_disparity.
double minRange_m(const CameraSettings& s);
/// The depth noise's standard normal draws: 2^12 equiprobable quantiles of N(0, 1), indexed by
/// 12 bits of a per-pixel hash (d435i_rows.h).
const std::vector<float>& depthNoiseQuantiles();
/// Linear RGB (green = 1) of a black body at `kelvin`, from Tanner Helland's fit (1000-40000 K).
Eigen::Vector3f blackbodyRgb(double kelvin);

class D435iModel {
 public:
  explicit D435iModel(const CameraSettings& settings);
  const CameraSettings& settings() const { return settings_; }

  /// Shader-side parameters of this camera: light scale, exposure x white-balance gain, glare.
  ImagingParams imagingParams() const;
  /// Turns a render into the sensor's images. Draws exactly two numbers from `rng` per call.
  void apply(const RenderOutput& render, Rng& rng, std::vector<std::uint8_t>& rgb,
             std::vector<std::uint16_t>& depth_mm) const;
  void applyDepth(const RenderOutput& render, std::uint64_t seed, std::vector<std::uint16_t>& depth_mm) const;
  void applyRgb(const RenderOutput& render, std::uint64_t seed, std::vector<std::uint8_t>& rgb) const;
  /// What every depth pixel is decided with (d435i_rows.h), from the settings.
  d435i_rows::DepthPixelParams depthPixelParams() const;

 private:
  CameraSettings settings_;
  double f_px_ = 0, z_min_m_ = 0, noise_k_ = 0;  // noise RMS = noise_k * Z^2
  std::vector<std::uint8_t> rgb_lut_;  // [input level][noise quantile] -> noisy output level
};

}  // namespace twin::sensors
