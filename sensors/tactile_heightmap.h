#pragma once
// Gel indentation of a GelSight-type pad from the contacting object's surface, as plain data.
//
// Pad frame G (millimetres): origin at the centre of the sensing field on the undeformed gel
// surface; x along the pad width, y along its height, z the gel's outward normal, pointing into the
// object. The gel occupies z in [-thickness, 0]; an object surface point with z < 0 has pushed the
// gel in by -z. Images are row-major, top row first: column u grows with x, row v grows with -y.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

#include "sensors/vector_path.h"

namespace twin {

/// Pixel grid of the sensing field. Pixel centre (u, v) sits at x = (u + 0.5 - W/2) * s,
/// y = (H/2 - v - 0.5) * s with s = mm_per_px.
struct TactileGrid {
  int width_px = 320;
  int height_px = 240;
  double mm_per_px = 0.0634;  ///< GelSight Mini at 320 x 240 (20.3 x 15.2 mm field)

  int pixels() const { return width_px * height_px; }
  double widthMm() const { return width_px * mm_per_px; }
  double heightMm() const { return height_px * mm_per_px; }
  double xMm(double u_px) const { return (u_px + 0.5 - 0.5 * width_px) * mm_per_px; }
  double yMm(double v_px) const { return (0.5 * height_px - v_px - 0.5) * mm_per_px; }
  double uPx(double x_mm) const { return x_mm / mm_per_px + 0.5 * width_px - 0.5; }
  double vPx(double y_mm) const { return 0.5 * height_px - 0.5 - y_mm / mm_per_px; }
};

/// The contacting object's surface near the pad, expressed in G.
struct TactileContactInput {
  std::vector<Eigen::Vector3f> vertices_G_mm;
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices; orientation does not matter
  /// Optional, one per vertex: the surface point's tangential (x, y) displacement since the contact
  /// began, e.g. from the soft body's nodes. Empty = unknown (then the velocity below is used).
  std::vector<Eigen::Vector2f> shear_G_mm;
  /// Optional, one per vertex: the surface's smooth normal (unit, either orientation), e.g. a PN
  /// triangle patch's normal field. When given, the gel's slopes are these normals' slopes,
  /// interpolated over each triangle, instead of the differences of the depth map: curved patches
  /// that meet at an angle (PN triangles are continuous in position, not in slope) then print no
  /// seams, as a smooth object would not. Empty = slopes from the depth map.
  std::vector<Eigen::Vector3f> normals_G;
  /// Optional: the normal load on the gel's field (N), e.g. the simulated contact force. When given
  /// (>= 0), z is read as the surface's gap to the gel and the gel is indented under this load as a
  /// Winkler layer (sensors/winkler_gel.h): how deep it sinks follows from the load, so z needs
  /// no offset correction, but only the surface within the gel's thickness of z = 0 can be pressed.
  /// When not given (< 0), the gel's depth is the surface's own penetration max(0, -z): a press of
  /// known depth.
  double normal_load_N = -1;
  /// With a load: the half extents (G, mm, about its origin) of the surface that carries it, e.g.
  /// the pad's face, when that is larger than the field. A contact that runs past the field's edge
  /// then presses the field under its share of the load only (sensors/field_load_share.h). Zero:
  /// the field carries the whole load.
  Eigen::Vector2d load_window_half_mm = Eigen::Vector2d::Zero();
  /// Used when shear_G_mm is empty: the object's rigid in-plane motion over the pad, which the model
  /// integrates from the moment contact begins. Rotation is about G's z axis through its origin.
  Eigen::Vector2d surface_velocity_G_mm_s = Eigen::Vector2d::Zero();
  double surface_angular_velocity_rad_s = 0;
};

/// Inclusive pixel rectangle; empty when u1 < u0.
struct PixelBox {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
  bool empty() const { return u1 < u0 || v1 < v0; }
  /// Grows the box to hold pixel (u, v). Inline: the rasteriser and the gel call it per row.
  void add(int u, int v) {
    if (empty()) {
      u0 = u1 = u;
      v0 = v1 = v;
      return;
    }
    u0 = u < u0 ? u : u0;
    u1 = u > u1 ? u : u1;
    v0 = v < v0 ? v : v0;
    v1 = v > v1 ? v : v1;
  }
  PixelBox grown(int r, int width_px, int height_px) const;
};

/// Slopes (mm/mm) of the penetration lift - z along x and y of G, per pixel: d/dx = n_x / n_z of the
/// surface's normal (either orientation gives the same), capped at kMaxPenetrationSlope.
struct PenetrationSlopes {
  std::vector<float> x, y;
};
constexpr float kMaxPenetrationSlope = 4.f;  ///< 76 degrees: steeper flanks are not lit differently

/// One triangle set up in pixel coordinates: the rasteriser's own working form, declared here only so
/// that RasterScratch can hold it.
struct RasterTriangle {
  float ax, ay, bx, by, cx, cy;        ///< vertices (px)
  float inv;                           ///< 1 / twice the signed area
  float pa, pb, pc;                    ///< penetration at the vertices (lift - z, mm)
  float sax, say, sbx, sby, scx, scy;  ///< shear at the vertices (mm), when there is shear
  float gax, gay, gbx, gby, gcx, gcy;  ///< penetration slopes at the vertices, when there are normals
};

/// Working memory of rasterizeIndentation, for a caller that rasterises frame after frame: kept
/// between calls, nothing is allocated once warm. Between rasterizeDepth and
/// interpolateWinnersAttributes it carries the winners from one to the other; otherwise what it
/// holds between calls means nothing.
struct RasterScratch {
  std::vector<std::int32_t> winner;        ///< per pixel: the triangle whose penetration it holds
  std::vector<RasterTriangle> triangles;  ///< the triangles drawn, as set up
  bool with_shear = false, with_slopes = false;  ///< which attributes the triangles were set up with
};

/// Rasterises the penetration max(0, lift - z), capped at gel_thickness_mm, over the grid: the deepest
/// surface wins at each pixel (the near face of a closed object; of equal ones, the first in the
/// input). Writes depth_mm (pixels(), reset to 0 inside the previous box `box` first) and, where
/// depth > 0, the winning triangle's interpolated per-vertex shear into shear_x_mm / shear_y_mm (only
/// when input.shear_G_mm is given) and its interpolated normals' slopes into *slopes (only when
/// input.normals_G is given and slopes is not null). Triangles entirely at z >= lift are skipped.
/// Returns, in `box`, the pixels with depth > 0. lift 0 is the surface's own penetration; a positive
/// lift also reaches the surface up to that gap (for carryLoadOnWinklerGel). scratch may be null
/// (then it is allocated for the call).
void rasterizeIndentation(const TactileGrid& grid, const TactileContactInput& input, double gel_thickness_mm,
                          std::vector<float>& depth_mm, std::vector<float>& shear_x_mm, std::vector<float>& shear_y_mm,
                          PixelBox& box, double lift_mm = 0, PenetrationSlopes* slopes = nullptr,
                          RasterScratch* scratch = nullptr);

/// rasterizeIndentation in its two passes, for a caller that changes the depth in between: the
/// first writes depth_mm and `box` and keeps, in `scratch`, each pressed pixel's winning triangle
/// (set up with the input's shear, and with its normals' slopes when want_slopes); the second writes
/// the winners' shear and slopes where depth_mm > 0 inside `box`. Between them the depth may change
/// only where the first pass pressed it (a pixel it left at 0 has no winner), as
/// carryLoadOnWinklerGel's solve does: the pixels still pressed then get the attributes
/// rasterizeIndentation writes, bit for bit, and those set to 0 are skipped.
void rasterizeDepth(const TactileGrid& grid, const TactileContactInput& input, double gel_thickness_mm,
                    std::vector<float>& depth_mm, PixelBox& box, double lift_mm, bool want_slopes,
                    RasterScratch& scratch);
void interpolateWinnersAttributes(const TactileGrid& grid, const std::vector<float>& depth_mm, const PixelBox& box,
                                  const RasterScratch& scratch, std::vector<float>& shear_x_mm,
                                  std::vector<float>& shear_y_mm, PenetrationSlopes* slopes);

/// The widest blur gaussianBlur takes: its kernel reaches 3 sigma, at most 31 px each side.
constexpr double kMaxBlurSigmaPx = 10.0;

/// Separable Gaussian blur of a single-channel image in place, restricted to `roi` grown by the
/// kernel radius (3 sigma); pixels outside that are untouched. sigma_px <= 0 does nothing;
/// sigma_px above kMaxBlurSigmaPx is an InvariantError (a cut kernel would no longer be a Gaussian).
/// Returns the grown region. scratch is resized as needed (no allocation once warm). Paths: 16 lanes
/// (kWidest on a CPU with AVX-512) or 8 (otherwise; compiled as vector_clones.h's clones, which pick
/// their own instructions), with the same bits.
PixelBox gaussianBlur(std::vector<float>& img, int width_px, int height_px, double sigma_px, const PixelBox& roi,
                      std::vector<float>& scratch, VectorPath path = VectorPath::kWidest);

/// A triangulated height field z = z_of_xy(x, y) (mm, in G) over [x0, x1] x [y0, y1] with nx x ny
/// vertices: test indenters and calibration presses (sphere caps, flat punches).
TactileContactInput makeHeightFieldMesh(const std::function<double(double, double)>& z_of_xy_mm, double x0_mm,
                                        double x1_mm, double y0_mm, double y1_mm, int nx, int ny);

}  // namespace twin
