#pragma once
// Object perception from one RGB-D frame (CameraFrameMsg), in the world frame W:
// back-projection of the depth pixels, table removal by the KNOWN table height of the workcell
// (GraspTask::table_height_m; no RANSAC: the plane is calibrated geometry, and a fit would only add
// noise), segmentation of the points above the table inside the arm's workspace (largest
// 4-connected component on the pixel grid), and the object's position, size and horizontal
// principal axis. Buffers are sized by reserve(); process() does not allocate for frames of that
// size.
#include <Eigen/Geometry>
#include <vector>

#include "controller/semantic_labels.h"
#include "core/messages.h"

namespace twin {

struct PerceptionSettings {
  int stride_px = 2;                    ///< use every stride-th pixel in u and v
  double table_margin_m = 0.006;        ///< points below table + margin are table (depth noise)
  double max_object_height_m = 0.30;    ///< points higher than this above the table are not the object
  Eigen::Vector2d base_xy_m = Eigen::Vector2d::Zero();  ///< robot base in W (workspace centre)
  double workspace_min_radius_m = 0.20; ///< horizontal reach annulus around the base
  double workspace_max_radius_m = 0.85;
  int min_points = 40;                  ///< smaller components are noise
  double trim_fraction = 0.005;         ///< robust extremes: this fraction is cut at each end
};

/// What was seen of the object. Frames: W; sizes in m.
struct PerceivedObject {
  bool valid = false;
  int num_points = 0;
  Eigen::Vector3d p_WO_m = Eigen::Vector3d::Zero();   ///< footprint centre at mid-height
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();   ///< (along major axis, along minor axis, height)
  Eigen::Vector2d major_axis_W = Eigen::Vector2d::UnitX();  ///< unit, horizontal, largest extent
  double top_z_m = 0;                                  ///< highest point (W z)
  int u_min = 0, u_max = 0, v_min = 0, v_max = 0;      ///< pixel bounding box of the object
};

/// A grasp: the tcp pose with tool z = approach (down) and tool y = closing direction.
struct GraspCandidate {
  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  double width_m = 0;          ///< object extent across the closing direction
  bool feasible = false;       ///< width fits the stroke
  OperationRegion region = OperationRegion::kBodyCenter;
};

struct GraspGeometry {
  double pad_half_height_m = 0.012625;  ///< half the pad's extent along tool z (docs/robot.md)
  double table_clearance_m = 0.004;     ///< pad bottom edge above the table
  /// How far the finger tips reach below the tcp (URDF finger.obj: 7.4 mm past the pad's lower
  /// edge). Measured: with only the pad clear of the table (tcp 20 mm up on a 14 mm sponge) the tips
  /// dragged on the table, the finger motors read 0.66 N of friction and the fingers never closed.
  double fingertip_below_tcp_m = 0.020;
  double fingertip_clearance_m = 0.003;  ///< finger tips above the table
  double max_width_m = 0.080;           ///< widest object the 85 mm stroke closes on with margin
  double top_cap_depth_m = 0.016;       ///< tcp below the top for top_cap grasps
};

class RgbdPerception {
 public:
  explicit RgbdPerception(const PerceptionSettings& settings = {});
  /// Sizes the buffers for frames of these intrinsics (allocates; call outside the tick).
  void reserve(const CameraIntrinsics& intrinsics);
  /// Segments the object in `frame`; table plane z = table_height_m in W.
  const PerceivedObject& process(const CameraFrameMsg& frame, double table_height_m);
  const PerceivedObject& last() const { return object_; }
  const PerceptionSettings& settings() const { return settings_; }

 private:
  PerceptionSettings settings_;
  PerceivedObject object_;
  int grid_w_ = 0, grid_h_ = 0;
  std::vector<Eigen::Vector3f> points_W_;   // per grid cell (valid if mask_)
  std::vector<int> label_;                  // component label per grid cell, -1 none
  std::vector<int> queue_;
  std::vector<float> scratch_a_, scratch_b_, scratch_z_;
};

/// Grasp candidates for `object` with the region's height rule (docs/controller.md): the first
/// closes across the smallest horizontal extent; the second (if it fits) across the largest.
/// The closing direction's sign is chosen to keep tool x nearest to R_WT_now's x (least wrist turn).
/// Writes up to 2 into `out`; returns how many.
int graspCandidates(const PerceivedObject& object, OperationRegion region, double table_height_m,
                    const Eigen::Matrix3d& R_WT_now, const GraspGeometry& geometry, GraspCandidate* out);

}  // namespace twin
