#include "controller/rgbd_perception.h"

#include <algorithm>
#include <cmath>

namespace twin {
namespace {
constexpr int kNone = -2;       // not an object candidate (invalid depth, table, outside workspace)
constexpr int kUnlabelled = -1; // candidate not yet assigned to a component

// Robust extremes: the trim-quantiles of values[0, n).
void trimmedRange(float* values, int n, double trim, float* lo, float* hi) {
  const int k = std::min(n - 1, static_cast<int>(trim * n));
  std::nth_element(values, values + k, values + n);
  *lo = values[k];
  std::nth_element(values, values + (n - 1 - k), values + n);
  *hi = values[n - 1 - k];
}
}  // namespace

RgbdPerception::RgbdPerception(const PerceptionSettings& settings) : settings_(settings) {}

void RgbdPerception::reserve(const CameraIntrinsics& intrinsics) {
  const int s = std::max(1, settings_.stride_px);
  grid_w_ = (intrinsics.width_px + s - 1) / s;
  grid_h_ = (intrinsics.height_px + s - 1) / s;
  const std::size_t n = static_cast<std::size_t>(grid_w_) * grid_h_;
  points_W_.assign(n, Eigen::Vector3f::Zero());
  label_.assign(n, kNone);
  queue_.assign(n, 0);
  scratch_a_.assign(n, 0.f);
  scratch_b_.assign(n, 0.f);
  scratch_z_.assign(n, 0.f);
}

const PerceivedObject& RgbdPerception::process(const CameraFrameMsg& frame, double table_height_m) {
  const CameraIntrinsics& in = frame.intrinsics;
  const int s = std::max(1, settings_.stride_px);
  if ((in.width_px + s - 1) / s != grid_w_ || (in.height_px + s - 1) / s != grid_h_) reserve(in);
  object_.valid = false;
  object_.num_points = 0;
  const std::size_t expected = static_cast<std::size_t>(in.width_px) * in.height_px;
  if (frame.depth_mm.size() != expected || in.fx <= 0 || in.fy <= 0) return object_;

  // 1. Back-project and classify each grid cell.
  const Eigen::Matrix3d R = frame.X_WC.linear();
  const Eigen::Vector3d t = frame.X_WC.translation();
  const double r_min2 = settings_.workspace_min_radius_m * settings_.workspace_min_radius_m;
  const double r_max2 = settings_.workspace_max_radius_m * settings_.workspace_max_radius_m;
  for (int gv = 0; gv < grid_h_; ++gv) {
    for (int gu = 0; gu < grid_w_; ++gu) {
      const int idx = gv * grid_w_ + gu;
      const int u = gu * s, v = gv * s;
      const std::uint16_t d = frame.depth_mm[static_cast<std::size_t>(v) * in.width_px + u];
      label_[idx] = kNone;
      if (d == 0) continue;
      const double z = d * 1e-3;
      const Eigen::Vector3d p_C((u - in.cx) * z / in.fx, (v - in.cy) * z / in.fy, z);
      const Eigen::Vector3d p_W = R * p_C + t;
      const double h = p_W.z() - table_height_m;
      const double r2 = (p_W.head<2>() - settings_.base_xy_m).squaredNorm();
      if (h <= settings_.table_margin_m || h > settings_.max_object_height_m || r2 < r_min2 || r2 > r_max2) continue;
      points_W_[idx] = p_W.cast<float>();
      label_[idx] = kUnlabelled;
    }
  }

  // 2. Largest 4-connected component of candidate cells.
  int best_label = -1, best_size = 0, next_label = 0;
  for (int start = 0; start < grid_w_ * grid_h_; ++start) {
    if (label_[start] != kUnlabelled) continue;
    int head = 0, tail = 0;
    queue_[tail++] = start;
    label_[start] = next_label;
    while (head < tail) {
      const int c = queue_[head++];
      const int cu = c % grid_w_, cv = c / grid_w_;
      const int nb[4] = {cu > 0 ? c - 1 : -1, cu + 1 < grid_w_ ? c + 1 : -1, cv > 0 ? c - grid_w_ : -1,
                         cv + 1 < grid_h_ ? c + grid_w_ : -1};
      for (int n : nb) {
        if (n >= 0 && label_[n] == kUnlabelled) {
          label_[n] = next_label;
          queue_[tail++] = n;
        }
      }
    }
    if (tail > best_size) {
      best_size = tail;
      best_label = next_label;
    }
    ++next_label;
  }
  if (best_size < settings_.min_points) return object_;

  // 3. Statistics of the object's points.
  int n = 0;
  int u_min = grid_w_, u_max = 0, v_min = grid_h_, v_max = 0;
  for (int idx = 0; idx < grid_w_ * grid_h_; ++idx) {
    if (label_[idx] != best_label) continue;
    const Eigen::Vector3f& p = points_W_[idx];
    scratch_z_[n++] = p.z();
    const int gu = idx % grid_w_, gv = idx / grid_w_;
    u_min = std::min(u_min, gu), u_max = std::max(u_max, gu);
    v_min = std::min(v_min, gv), v_max = std::max(v_max, gv);
  }
  float z_lo = 0, z_hi = 0;
  trimmedRange(scratch_z_.data(), n, settings_.trim_fraction, &z_lo, &z_hi);
  const double top_z = z_hi;
  const double height = top_z - table_height_m;
  // The far side of the object is occluded, so the centroid of the visible points is biased toward
  // the camera. The top band (the highest 4 % of the height, at least 1.5 mm) is visible from any
  // camera above the table; its horizontal extent is the footprint of a box's top face, a cap
  // centred on a round body, or an elongated body's ridge. Axes and centre come from it; the
  // extents come from all points.
  const double band = std::max(0.04 * height, 0.0015);
  Eigen::Vector2d top_mean = Eigen::Vector2d::Zero();
  int n_top = 0;
  for (int idx = 0; idx < grid_w_ * grid_h_; ++idx) {
    if (label_[idx] == best_label && points_W_[idx].z() >= top_z - band) {
      top_mean += points_W_[idx].head<2>().cast<double>();
      ++n_top;
    }
  }
  top_mean /= std::max(1, n_top);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int idx = 0; idx < grid_w_ * grid_h_; ++idx) {
    if (label_[idx] == best_label && points_W_[idx].z() >= top_z - band) {
      const Eigen::Vector2d d = points_W_[idx].head<2>().cast<double>() - top_mean;
      cov += d * d.transpose();
    }
  }
  const double angle = 0.5 * std::atan2(2 * cov(0, 1), cov(0, 0) - cov(1, 1));
  const Eigen::Vector2d major(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d minor(-major.y(), major.x());
  int k = 0;
  for (int idx = 0; idx < grid_w_ * grid_h_; ++idx) {
    if (label_[idx] == best_label && points_W_[idx].z() >= top_z - band) {
      const Eigen::Vector2d d = points_W_[idx].head<2>().cast<double>() - top_mean;
      scratch_a_[k] = static_cast<float>(d.dot(major));
      scratch_b_[k] = static_cast<float>(d.dot(minor));
      ++k;
    }
  }
  float ta_lo, ta_hi, tb_lo, tb_hi;
  trimmedRange(scratch_a_.data(), k, settings_.trim_fraction, &ta_lo, &ta_hi);
  trimmedRange(scratch_b_.data(), k, settings_.trim_fraction, &tb_lo, &tb_hi);
  const Eigen::Vector2d centre = top_mean + 0.5 * (ta_lo + ta_hi) * major + 0.5 * (tb_lo + tb_hi) * minor;
  k = 0;
  for (int idx = 0; idx < grid_w_ * grid_h_; ++idx) {
    if (label_[idx] != best_label) continue;
    const Eigen::Vector2d d = points_W_[idx].head<2>().cast<double>() - centre;
    scratch_a_[k] = static_cast<float>(d.dot(major));
    scratch_b_[k] = static_cast<float>(d.dot(minor));
    ++k;
  }
  float a_lo, a_hi, b_lo, b_hi;
  trimmedRange(scratch_a_.data(), n, settings_.trim_fraction, &a_lo, &a_hi);
  trimmedRange(scratch_b_.data(), n, settings_.trim_fraction, &b_lo, &b_hi);
  // Occlusion only shortens the far side: the larger half-extent is the better one.
  const double size_a = 2 * std::max(-a_lo, a_hi), size_b = 2 * std::max(-b_lo, b_hi);

  object_.valid = true;
  object_.num_points = n;
  object_.top_z_m = top_z;
  object_.p_WO_m = Eigen::Vector3d(centre.x(), centre.y(), table_height_m + 0.5 * height);
  if (size_a >= size_b) {
    object_.major_axis_W = major;
    object_.size_m = Eigen::Vector3d(size_a, size_b, height);
  } else {
    object_.major_axis_W = minor;
    object_.size_m = Eigen::Vector3d(size_b, size_a, height);
  }
  object_.u_min = u_min * s, object_.u_max = std::min(in.width_px - 1, u_max * s + s - 1);
  object_.v_min = v_min * s, object_.v_max = std::min(in.height_px - 1, v_max * s + s - 1);
  return object_;
}

int graspCandidates(const PerceivedObject& object, OperationRegion region, double table_height_m,
                    const Eigen::Matrix3d& R_WT_now, const GraspGeometry& g, GraspCandidate* out) {
  if (!object.valid) return 0;
  const double height = object.size_m.z();
  double z = table_height_m + 0.5 * height;
  if (region == OperationRegion::kTopCap) z = std::max(object.top_z_m - g.top_cap_depth_m, z);
  z = std::max(z, table_height_m + g.pad_half_height_m + g.table_clearance_m);
  z = std::max(z, table_height_m + g.fingertip_below_tcp_m + g.fingertip_clearance_m);
  const Eigen::Vector2d minor(-object.major_axis_W.y(), object.major_axis_W.x());
  const Eigen::Vector2d closing_dirs[2] = {minor, object.major_axis_W};
  const double widths[2] = {object.size_m.y(), object.size_m.x()};
  int count = 0;
  for (int i = 0; i < 2; ++i) {
    if (i == 1 && widths[1] > g.max_width_m) break;  // the fallback must fit
    Eigen::Vector3d y(closing_dirs[i].x(), closing_dirs[i].y(), 0);
    const Eigen::Vector3d zt(0, 0, -1);
    Eigen::Vector3d x = y.cross(zt);
    if (x.dot(R_WT_now.col(0)) < 0) {  // the gripper is symmetric: keep the wrist turn small
      y = -y;
      x = -x;
    }
    GraspCandidate& c = out[count++];
    c.X_WT.setIdentity();
    c.X_WT.linear().col(0) = x;
    c.X_WT.linear().col(1) = y;
    c.X_WT.linear().col(2) = zt;
    c.X_WT.translation() = Eigen::Vector3d(object.p_WO_m.x(), object.p_WO_m.y(), z);
    c.width_m = widths[i];
    c.feasible = widths[i] <= g.max_width_m;
    c.region = region;
  }
  return count;
}

}  // namespace twin
