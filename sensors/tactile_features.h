#pragma once
// What a real GelSight pipeline derives from the pad image, computed from the image alone (never
// from the simulator's contact state):
// - global gain: per-channel median of I / B over the reference frame (no contact), as a real
//   pipeline references each frame to its no-contact frame: it absorbs dimmed LEDs, and a press
//   that brightens most of the field is still seen as one (a per-frame median took such a press
//   for brighter LEDs: a broad flat face read 0.003-0.04 of its load). LEDs that change after the
//   reference frame are not followed: a real pipeline must re-reference then too;
// - contact mask: on 2 x 2 pixel blocks, mean over the block of sum_c |I_c - gain_c B_c| (DN) above a
//   threshold; blocks with marker or dead pixels (luma ratio below dark_ratio), and their 4 neighbours, are excluded and
//   take the majority of the valid blocks around their hole (one hole per marker); an opening with a
//   3 x 3 cross (5 blocks) then removes isolated noise blocks. Where gain x B misses the reference
//   frame itself (a blurred pad's dots spread beyond the blocks set aside), a block must also differ
//   from the reference frame by the threshold, so the pad at rest reads no contact;
// - depth: photometric inversion of the render model's shading (tactile_render.h) without the
//   specular term, per block: with g_c = ratio_c * S_flat, v = L^-1 g = att * (kd n + (0, 0, ka / s)),
//   |n| = 1 gives a quadratic in att, and d = r0 (1 - att^-1/2). The pipeline knows the optics
//   exactly (an ideal calibration); its errors come from noise, the omitted specular term,
//   clipping, and degradation it was not recalibrated for;
// - normal force: k_gel * integral of depth over the mask (N, with k in N/mm^3), k from
//   calibrateNormalForce or the default E / t; none (depth_valid false) when an LED channel's
//   reference gain is below min_channel_gain;
// - markers: dark-weighted centroid in a window around each rest position (rest positions tracked
//   in the reference frame); in-contact markers give the mean shear and the slip indicator.
// The marker-free background B is what a real pipeline gets by inpainting the markers out of its
// reference frame; here it is the generated background itself (an ideal inpainting).
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/messages.h"
#include "sensors/tactile_block_mask.h"
#include "sensors/tactile_heightmap.h"
#include "sensors/dead_pixel_map.h"
#include "sensors/tactile_render.h"

namespace twin {

struct TactilePipelineParams {
  /// Block mean of sum_c |I_c - B_c|. Noise alone at sigma 3 DN gives about 7.2 (3 channels x
  /// E|N(0, 3)| = 2.4; a block's sd about 1.5): 12 is about 3 sd above it, and the opening and the
  /// minimum area remove the noise blocks that pass.
  double contact_threshold_dn = 12;
  double min_contact_area_mm2 = 0.1;     ///< smaller masks report in_contact = false
  double dark_ratio = 0.6;               ///< luma / background below this = marker or dead pixel
  double marker_search_radius_mm = 0.9;  ///< markers displaced further are reported lost
  double slip_abs_tol_mm = 0.04;         ///< a marker deviates when its rigid-fit residual exceeds
  double slip_rel_tol = 0.25;            ///< max(abs_tol, rel_tol * rms displacement)
  /// 0 = the thin layer's E / t (0.2 MPa / 4 mm = 0.05 for Shore 00-55), or on an elastic gel the
  /// k fitted to calibration presses (tactile_force_calibration.h)
  double normal_force_k_N_per_mm3 = 0;
  double depth_offset_mm = 0;            ///< reference-plane error of the depth calibration
  /// A channel whose reference gain is below this carries too little light to invert (a dead or
  /// nearly dead LED: the noise then is the shading): no depth or force (TactileMsg::depth_valid).
  /// Measured in the default grasp, LED red at 0.5, 0.3, 0.2, 0.1, 0.05, 0 of nominal: 2.02, 2.03,
  /// 2.04, 2.11, 2.56 and 36 N against the healthy 2.02 N. Below 0.1 of the light, then (the
  /// estimated gain of a channel at 0.1 comes out a little under 0.1: the threshold leaves room).
  double min_channel_gain = 0.08;
};

/// Intermediate results, for tests, calibration and the evaluator's plots.
struct TactileDiagnostics {
  double indentation_integral_mm3 = 0;   ///< integral of reconstructed depth over the mask
  Eigen::Vector3d gain = Eigen::Vector3d::Ones();
  int block_px = 2, blocks_w = 0, blocks_h = 0;
  std::vector<std::uint8_t> mask_blocks;  ///< 1 = contact, blocks_w * blocks_h
  std::vector<float> depth_blocks_mm;
  int markers_in_contact = 0;
  int markers_lost = 0;
};

/// A press with known force, for fitting k_gel.
struct NormalForceSample {
  double indentation_integral_mm3 = 0;
  double force_N = 0;
};

/// Least-squares k (N/mm^3) of force = k * integral through the origin: k = sum(I F) / sum(I^2).
/// Throws InputError when there are no samples with a positive integral.
double calibrateNormalForce(const std::vector<NormalForceSample>& samples);

class TactileFeatureExtractor {
 public:
  /// background_rgb: marker-free B (grid.pixels() * 3 DN). optics: the pipeline's optical model.
  TactileFeatureExtractor(const TactileGrid& grid, const TactileOptics& optics, std::vector<float> background_rgb,
                          const TactilePipelineParams& params);

  /// Tracks the markers in a no-contact frame; their centroids become the rest positions. Its
  /// pixels stuck black are the dead pixels that every later frame is corrected for (dead_pixel_map.h).
  void setReferenceFrame(const std::vector<std::uint8_t>& rgb);
  /// Fills every derived field of msg (in_contact ... markers) from msg.rgb.
  void extract(TactileMsg& msg, TactileDiagnostics& diag);

  TactilePipelineParams& params() { return params_; }
  const std::vector<Eigen::Vector2d>& markerRestPx() const { return rest_px_; }

 private:
  /// gain_bg_ = min(255, gain_ x background), one plane per channel: what the frame is compared with.
  void setGainScaledBackground();
  /// Dark-weighted centroid around `around`; returns the weight sum (0 = nothing found).
  /// luma_ratio_ = per-pixel luma / (gain-scaled background luma), of the frame being processed.
  void computeLumaRatio(const std::vector<std::uint8_t>& rgb, const Eigen::Vector3d& gain);
  /// diff_, dark_, valid_ and luma_ratio_ of a frame against gain x background (one pixel pass).
  void blockPass(const std::vector<std::uint8_t>& rgb, const Eigen::Vector3d& gain);
  /// The contact threshold on a block's summed difference (DN).
  float blockThresholdSum() const;
  double trackMarker(const Eigen::Vector2d& around, Eigen::Vector2d& centre) const;

  TactileGrid grid_;
  TactileOptics optics_;
  std::vector<float> bg_, inv_bg_, inv_luma_, gain_bg_[3];
  TactilePipelineParams params_;
  Eigen::Matrix3d Linv_;
  std::vector<Eigen::Vector2d> rest_px_;
  std::vector<double> rest_weight_;
  Eigen::Vector3d gain_ = Eigen::Vector3d::Ones();  // of the reference frame
  // Scratch, sized once.
  std::vector<float> diff_, luma_ratio_;
  std::vector<int> holes_, just_filled_, lit_blocks_;  // lit: contact blocks with photometric data
  std::vector<float> ratio_sums_[3], lit_depth_mm_, lit_depth_padded_;
  std::vector<double> block_means_;  // one row's 3 x 3 means (extract's noise-robust maximum)
  std::vector<float> row_ratio_sums_[3];  // one block row's ratio sums (blockRatioSumsRow)
  std::vector<std::uint8_t> lit_padded_;
  std::vector<std::uint8_t> valid_, dark_, filled_;
  std::vector<int> row_begin_, row_end_;  // each block row's span of contact blocks (extract)
  BlockMaskScratch mask_scratch_;
  DeadPixelMap dead_pixels_;  // learned from the reference frame; extract works on corrected frames
  std::vector<std::uint8_t> reference_rgb_;  // the reference frame, corrected
  std::vector<int> model_miss_blocks_;  // where gain x background misses it (setReferenceFrame)
};

}  // namespace twin
