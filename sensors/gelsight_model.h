#pragma once
// GelSight-type tactile pad emulator: object surface in the pad frame G -> gel indentation ->
// photometric image with printed markers and noise -> the signals a real pipeline derives from that
// image (TactileMsg). Plain data in, no simulator or GL: see tactile_heightmap.h for the frame G.
// The markers' part of the frame is in gelsight_markers.cpp.
//
// Stages of sense():
//  1. rasterise the penetration max(0, -z) (capped at the gel thickness) over the sensing field;
//  2. gel spreading: Gaussian blur with sigma spread_sigma_mm (the coating and skin do not follow
//     a sharp edge; one Gaussian instead of Taxim's pyramid). Where the input has normals, the
//     slopes they give (where the gel is pressed and not bottomed out, 0 elsewhere) are spread the
//     same way, and the shading takes them instead of the spread depth's differences;
//  3. shading (tactile_render.h) over the generated background, markers stamped at their displaced
//     positions, degradations, camera noise, 8-bit quantisation;
//  4. features from the image (tactile_features.h).
// Marker motion: inside the contact the gel follows the object's tangential displacement since
// contact began, up to the local stick limit |u| <= shear_limit_per_indentation * depth (traction
// tau <= mu p with p = E d / t and gel shear strain u / t = tau / G gives u_max = 2 (1 + nu) mu d;
// 2.9 for nu = 0.45, mu = 1), so low-pressure rims lag first (incipient slip); on an elastic gel
// the depth in that limit is the one its solved pressure would take on the thin layer, p t / E, so
// the stuck region is where Hertz's pressure is high enough (Cattaneo-Mindlin's picture, with the
// shift imposed instead of the force). Outside the contact
// the displacement of the nearest contact cell decays as exp(-distance / shear_decay_mm). The model
// is stateless in the gel (no hysteresis after a reversal).
//
// Contact geometry, by GelParams::contact_model: the thin layer (default) takes the indenter's shape
// where it is penetrated and nothing around, so a sphere of radius R pressed by d makes the cap
// contact a = sqrt(2 R d - d^2); the elastic half-space also sinks in around the contact, so the
// same press makes Hertz's a = sqrt(R d); the elastic layer (the gel's thickness on its rigid
// backing) lies between, Hertz's where a << t. Given the input's normals, the elastic models shade
// the contact from them and the sunk gel around it from the depth map's differences.
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/messages.h"
#include "core/rng.h"
#include "core/time.h"
#include "sensors/contact_cells.h"
#include "sensors/elastic_imprint.h"
#include "sensors/field_load_share.h"
#include "sensors/tactile_features.h"
#include "sensors/tactile_heightmap.h"
#include "sensors/tactile_render.h"

namespace twin {

/// How the gel meets the object (docs/sensors.md, "Gel contact models").
enum class GelContactModel {
  kThinLayer,  ///< takes the object's shape where pressed, nothing around (winkler_gel.h); the default
  kHalfSpace,  ///< an elastic half-space: Hertz contact and the sink-in around it (elastic_imprint.h)
  kElasticLayer,  ///< an elastic layer of the gel's thickness bonded to its rigid backing (elastic_imprint.h)
};

struct GelParams {
  GelContactModel contact_model = GelContactModel::kThinLayer;
  double thickness_mm = 4.0;     ///< GelSight Mini gel: ~4-4.5 mm
  double spread_sigma_mm = 0.15; ///< Gaussian gel spreading of the indentation
  double youngs_modulus_MPa = 0.2;  ///< Shore 00-55: E ~ 0.1-0.3 MPa; sets the default k = E / t
  double poisson_ratio = 0.45;      ///< silicone, nearly incompressible; used by the elastic models
  int contact_cell_px = 2;          ///< the elastic models' contact cells, pixels a side (dividing the grid)
  double shear_limit_per_indentation = 2.9;  ///< u_max / d, see above
  double shear_decay_mm = 1.0;   ///< decay of marker motion outside the contact
};

/// Degradation of an ageing pad. Every field's healthy value is the default; effects are tested in
/// tests/sensors/test_gelsight_degradation.cpp.
struct TactileDegradation {
  /// Per LED (R, G, B) intensity scale: the image's channel c scales by it. The pipeline's gain
  /// estimate removes the scale, so contact contrast in DN (and the mask at light presses) shrinks
  /// and the noise relative to the signal grows; depth stays unbiased.
  Eigen::Vector3d led_intensity = Eigen::Vector3d::Ones();
  /// Contrast of the coating, 1 = new: shading deviations from the background scale by it, so the
  /// reconstructed depth, integral and force drop about proportionally.
  double gel_sensitivity = 1.0;
  int worn_patches = 0;              ///< round patches (placed by the pad's rng) with lower contrast
  double worn_patch_radius_mm = 1.5;
  double worn_patch_sensitivity = 0.3;  ///< contrast factor inside a patch (times gel_sensitivity)
  double blur_sigma_px = 0;          ///< optical defocus, Gaussian on the image before noise
  double dead_pixel_fraction = 0;    ///< pixels stuck at black, placed by the pad's rng
  /// Reference-plane error after a bad recalibration: added to every reconstructed contact depth.
  double recalibration_depth_offset_mm = 0;
};

struct GelSightParams {
  TactileGrid grid;
  GelParams gel;
  TactileOptics optics;
  TactilePipelineParams pipeline;
  TactileDegradation degradation;
};

/// Default k_gel (N/mm^3) from the gel: p = E d / t integrated over the contact.
inline double defaultNormalForceK(const GelParams& g) { return g.youngs_modulus_MPa / g.thickness_mm; }

/// Ground truth of the last frame (for tests and the evaluator, never for the controller).
struct GelSightTruth {
  /// The gel's depth where the object touches it, 0 elsewhere: the rasterised penetration, or the
  /// depth under a given load (thin layer); the solved contact's (elastic models).
  std::vector<float> depth_mm;
  std::vector<float> gel_depth_mm;  ///< the whole surface after spreading (with the sink-in around, elastic models)
  PixelBox contact_box;             ///< pixels with depth > 0
  std::vector<Eigen::Vector2d> marker_px;  ///< where each marker was drawn
  Eigen::Vector2d integrated_shift_G_mm = Eigen::Vector2d::Zero();  ///< velocity mode only
  /// Under a given load: the approach delta (mm; the gel is pressed max(0, delta - gap) where the
  /// object's shape, the input's z, is `gap` from it) and the gap up to which the shape was
  /// rasterised (1 mm first, the gel's thickness when delta reached that far). 0 in depth mode.
  double approach_mm = 0, reach_mm = 0;
  /// Under a given load: the part of it the field carries (N): all of it, unless the contact runs
  /// past the field's edge inside a wider load window (TactileContactInput::load_window_half_mm).
  double field_load_N = 0;
  /// Elastic models only: the contact solver's iterations and whether it met its tolerance.
  int solver_iterations = 0;
  bool solver_converged = true;
};

/// Wall time of the last frame's stages (ms), for the benchmarks: where a frame's cost goes.
struct TactileStageMs {
  double indentation = 0;  ///< rasterisation (and the Winkler solve under a load)
  double spreading = 0;    ///< the gel's Gaussian spreading
  double markers = 0;      ///< marker displacements and their dots
  double shading = 0;      ///< the LEDs' shading of the deformed gel
  double image = 0;        ///< lighting, noise and quantisation of the whole image
  double features = 0;     ///< the pipeline's derived signals
};

class GelSightModel {
 public:
  /// rng: the pad's own stream (e.g. trial_rng.substream("tactile_left")); copied. finger: 0 left, 1 right.
  GelSightModel(const GelSightParams& params, const Rng& rng, int finger = 0);

  /// One frame captured at capture_us (non-decreasing) of the given contact.
  TactileMsg sense(TimeUs capture_us, const TactileContactInput& contact);

  /// Changes the degradation (worn patches and dead pixels are re-drawn from the pad's rng). The
  /// pipeline keeps the reference frame it took at construction, and the dead pixels it learned
  /// from it, as a pad degraded in service is read against its last calibration: pixels that died
  /// since are not corrected, LEDs dimmed since read as shallower presses.
  void setDegradation(const TactileDegradation& d);
  /// Sets the pipeline's k_gel, e.g. from calibrateNormalForce.
  void setNormalForceK(double k_N_per_mm3) { features_.params().normal_force_k_N_per_mm3 = k_N_per_mm3; }
  /// The pipeline's k_gel in use (N/mm^3): given, E / t, or fitted (tactile_force_calibration.h).
  double normalForceK() { return features_.params().normal_force_k_N_per_mm3; }

  const GelSightParams& params() const { return params_; }
  const TactileDiagnostics& diagnostics() const { return diag_; }
  const GelSightTruth& truth() const { return truth_; }
  const TactileStageMs& stageMs() const { return stage_ms_; }
  /// Marker-free background B (DN, interleaved RGB floats).
  const std::vector<float>& background() const { return bg_; }

 private:
  void renderImage(std::vector<std::uint8_t>& rgb, bool with_noise);
  void initMarkerFactor();
  void updateMarkerFactor();
  void computeMarkerPositions(const TactileContactInput& contact);
  /// The indentation stage: truth_.depth_mm and contact_box from the input, by the contact model.
  void indent(const TactileContactInput& contact);
  /// indent's press under a known load: the shape rasterised and the gel sunk until the field
  /// carries load_N (the thin layer's shear and slopes left to indent).
  void pressUnderLoad(const TactileContactInput& contact, double load_N);
  /// The press of the rasterised gaps in truth_.depth_mm over truth_.contact_box under load_N.
  void solvePress(double reach_mm, double load_N);
  /// Solves the press again under the field's share of the load when the contact reaches beyond
  /// the field inside a wider load window (sensors/field_load_share.h).
  void pressFieldUnderItsShare(const TactileContactInput& contact);
  /// The gel's slopes from the surface's normals (when the input has them), spread as the depth is.
  void spreadSlopes(const TactileContactInput& contact, double sigma_px);
  Eigen::Vector2d objectShiftAt(int pixel, double x_mm, double y_mm, bool per_vertex) const;

  GelSightParams params_;
  Rng rng_;
  int finger_;
  std::vector<float> bg_;
  Eigen::Matrix3d lights_;
  TactileShader shader_;
  std::vector<Eigen::Vector2d> marker_rest_px_;
  std::vector<float> sensitivity_;  // per pixel, empty = uniform gel_sensitivity
  std::vector<int> dead_pixels_;
  TactileFeatureExtractor features_;
  TactileDiagnostics diag_;
  GelSightTruth truth_;
  TactileStageMs stage_ms_;
  // Velocity-mode shear state.
  bool was_in_contact_ = false;
  bool started_ = false;
  TimeUs last_us_ = 0;
  Eigen::Vector2d shift_mm_ = Eigen::Vector2d::Zero();
  double angle_rad_ = 0;
  std::optional<ElasticImprint> elastic_;  // set for the elastic contact models
  // Scratch.
  std::vector<float> shear_x_, shear_y_, scratch_, image_f_, shade_, plane_;
  PixelBox gel_box_;
  // Slopes from the input's normals: as rasterised, and as the gel takes them (zero outside
  // slope_box_); used by the shading when smooth_slopes_.
  PenetrationSlopes slopes_, gel_slopes_;
  RasterScratch raster_scratch_;
  FieldLoadShareScratch load_share_scratch_;
  std::vector<float> lifted_mm_;  // the last press's rasterised gaps over lifted_box_, row by row
  PixelBox lifted_box_;
  ContactCells cells_;  // this frame's, kept to reuse the memory
  PixelBox slope_box_;
  bool smooth_slopes_ = false;
  // Marker factor of the current frame, kept incrementally: most markers sit at rest in most
  // frames, so only the boxes of moved markers are re-stamped (and restored the frame after).
  std::vector<float> marker_factor_, marker_rest_factor_;
  std::vector<PixelBox> marker_rest_boxes_, marker_dirty_;
  std::vector<int> moved_markers_;
  bool marker_boxes_disjoint_ = true;  // else every frame re-stamps all markers
  // image_f_ (the noise-free image) is kept between frames too: only what changed since the last
  // frame (marker boxes, the shaded box) is relit. Set false where the whole image must be.
  bool lit_image_valid_ = false;
  std::vector<PixelBox> stale_boxes_;  // the last frame's marker boxes and shaded box
};

}  // namespace twin
