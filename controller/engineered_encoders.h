#pragma once
// The DEFAULT encoders: documented, engineered feature extractors with the paper's shapes
// (pretrained ResNet-50 / MobileNet weights cannot be had here). docs/controller.md lists every
// channel. The visual encoder resamples the ROI to 112 x 112 (8 x 8 samples per cell) and pools
// each channel to the 14 x 14 grid; the tactile encoder takes the GelSight pipeline's derived
// signals plus marker-field moments and the F/T filter bank's code.
#include <vector>

#include "controller/feature_encoders.h"

namespace twin {

class EngineeredVisualEncoder final : public VisualEncoder {
 public:
  static constexpr int kSamples = 112;  ///< resampled ROI side (8 per cell)
  EngineeredVisualEncoder();
  void encode(const CameraFrameMsg& frame, const ImageRoi& roi, const VisualContext& context,
              Eigen::Ref<Eigen::MatrixXd> tokens) override;
  const char* name() const override { return "engineered_visual_v1"; }

 private:
  // Resampled planes, kSamples^2 each (heap once, at construction).
  std::vector<float> r_, g_, b_, intensity_, height_, coarse_, coarser_;
  std::vector<unsigned char> valid_;
};

/// Per pad 16 numbers from its TactileMsg (contact, area, centroid, force, indentation, shear, slip
/// indicator, marker-field moments over the markers found, image brightness); then 32 from the F/T.
/// A pad that reads no depth (TactileMsg::depth_valid false, a dead LED) codes force and
/// indentation as 0, as a pad that does not press: the code has no slot to say which, so the
/// controller takes its squeeze from the finger motors then (adaptive_grasp_controller.cpp).
class EngineeredTactileEncoder final : public TactileEncoder {
 public:
  static constexpr int kPerPad = 16;
  void encode(const TactileInputs& inputs, Eigen::Ref<Eigen::VectorXd> code64) override;
  const char* name() const override { return "engineered_tactile_v1"; }
};

}  // namespace twin
