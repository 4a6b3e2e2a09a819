#pragma once
// The share of a pad's normal load that its imaged field carries.
//
// Why: the physics gives the normal force on the whole pad, whose gel is larger than the field its
// camera images (the pads are 20.75 x 25.25 mm, the default field 20.3 x 15.2 mm). Pressed under
// the whole load, a field that a contact runs past would sink too deep; counting only the
// simulation nodes inside the field (about 10 mm apart on the default ball) drops or keeps each
// node's load whole. Instead the same surface is pressed into a coarse thin-layer gel over the
// whole load window, under the whole load, and the part of its pressure inside the field is the
// field's share: the pressure field of the model the fine press then solves (exact for the thin
// layer up to the coarse grid; for an elastic gel, whose pressure spreads less sharply, an estimate).
#include <Eigen/Core>

#include <vector>

#include "sensors/tactile_heightmap.h"

namespace twin {

struct FieldLoadShareScratch {
  std::vector<float> depth_mm;
  RasterScratch raster;
};

/// The coarse press's pitch, in field pixels: 4 x 0.0634 mm, a quarter of a millimetre by default.
constexpr int kLoadShareCoarsening = 4;

/// The share in [0, 1] of input.normal_load_N (> 0) that falls inside `field` when a thin layer of
/// stiffness k (N/mm^3) and thickness t over the window |x| <= window_half_mm.x(), |y| <=
/// window_half_mm.y() (G, mm; grown to hold the field) carries it. Coarse cells are weighted by
/// their overlap with the field. 1 when nothing within the gel's thickness touches the window.
/// reach_hint_mm (> 0): an approach the coarse press cannot exceed, e.g. the field's own press under
/// the whole load (the window holds the field, so it sinks no deeper): only the surface within it is
/// rasterised (in the grasp 0.5 of the gel's 4 mm), and the gel's thickness if it does.
double fieldLoadShare(const TactileGrid& field, const TactileContactInput& input, const Eigen::Vector2d& window_half_mm,
                      double gel_thickness_mm, double k_N_per_mm3, FieldLoadShareScratch& scratch,
                      double reach_hint_mm = 0);

/// Whether the press under the whole load reaches the input's surface anywhere in the window but
/// outside the field: a vertex there with a gap below touching_gap_mm (the thin layer's approach
/// delta; for an elastic gel about half of it). Then part of the load falls outside the field and fieldLoadShare is needed; a
/// contact wholly inside the field keeps the whole load.
bool pressReachesBeyondField(const TactileGrid& field, const TactileContactInput& input,
                             const Eigen::Vector2d& window_half_mm, double touching_gap_mm);

}  // namespace twin
