#pragma once
// Messages that pass from the emulated sensors (and the robot's joint interface) to the
// controller. They are all the controller ever sees of the world: every one is stamped with the
// time it was captured and delivered only at capture + latency. Frames and units are in the names.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "core/time.h"

namespace twin {

/// Joint encoders and torques of the arm, read at the controller's tick, and the gripper's opening
/// and squeeze force as its status stream last delivered them (sensors/gripper_status.h: 200 Hz,
/// 5 ms late, quantised to its status bytes).
struct JointStateMsg {
  TimeUs capture_us = 0;
  std::array<double, 6> q_rad{};          ///< arm joint angles
  std::array<double, 6> dq_rad_s{};       ///< arm joint velocities
  std::array<double, 6> tau_Nm{};         ///< arm joint torques applied in the last step
  double gripper_width_m = 0;             ///< distance between the two pad faces
  double gripper_force_N = 0;             ///< squeeze force estimated from the finger motor effort
};

/// Six-axis wrist force/torque sensor reading, in the sensor frame S (docs/sensors.md, "Wrist F/T"): the
/// wrench that the gripper and its load exert on the flange.
struct WrenchMsg {
  TimeUs capture_us = 0;
  Eigen::Vector3d force_S_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_S_Nm = Eigen::Vector3d::Zero();
  bool saturated = false;
};

/// One GelSight-type pad image and the signals a real GelSight pipeline derives from it.
struct TactileMsg {
  TimeUs capture_us = 0;
  int finger = 0;                         ///< 0 = left, 1 = right
  int width_px = 0, height_px = 0;
  double mm_per_px = 0;
  std::vector<std::uint8_t> rgb;          ///< width*height*3, row-major, top row first
  // Derived from the image (not from the simulator's contact state). When !in_contact (no mask, or
  // one below the pipeline's minimum area) area, centroid, force, indentation, shear and slip are 0.
  bool in_contact = false;
  double contact_area_mm2 = 0;
  /// In the pad frame G (x along width); (0, 0), the field's centre, when !in_contact: check that first.
  Eigen::Vector2d contact_centroid_mm = Eigen::Vector2d::Zero();
  double normal_force_estimate_N = 0;     ///< from indentation, calibrated offline against force
  double max_indentation_mm = 0;
  /// False when the pipeline cannot invert the image's shading into depth (an LED channel too dim
  /// to carry the shading over the noise, sensors/tactile_features.h): normal_force_estimate_N and
  /// max_indentation_mm are then 0 and mean nothing; contact, area, centroid and markers still hold.
  bool depth_valid = true;
  Eigen::Vector2d mean_shear_mm = Eigen::Vector2d::Zero();  ///< mean marker displacement in the contact
  double slip_indicator = 0;              ///< 0 = stuck; grows with partial/gross slip of markers
  /// The in-contact markers slip_indicator is a fraction of (fewer than 3 fit no rigid motion: the
  /// indicator is then 0 and says nothing); 0 without contact.
  int slip_markers = 0;
  std::vector<Eigen::Vector4f> markers;   ///< (u_px, v_px, du_px, dv_px) per marker
  /// Per marker, 1 = not found near its rest position (further than the pipeline's search radius,
  /// 0.9 mm by default, or hidden): its (du, dv) is then 0 and says nothing about the gel.
  std::vector<std::uint8_t> marker_lost;
};

/// Pinhole intrinsics of a camera (pixels).
struct CameraIntrinsics {
  int width_px = 640, height_px = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

/// RGB-D frame of the wrist/scene camera; depth in millimetres, 0 = invalid (no return).
struct CameraFrameMsg {
  TimeUs capture_us = 0;
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  ///< camera pose (extrinsic calibration), optical frame: x right, y down, z forward
  std::vector<std::uint8_t> rgb;          ///< width*height*3
  std::vector<std::uint16_t> depth_mm;    ///< width*height
};

}  // namespace twin
