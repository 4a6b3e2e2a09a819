#include "sensors/tactile_config.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "sensors/tactile_heightmap.h"

namespace twin {
namespace {

Eigen::Vector3d vec3(const ConfigNode& n, const char* key, const Eigen::Vector3d& fallback, double lo, double hi) {
  if (!n.has(key)) return fallback;
  const auto v = n.vector(key, 3);
  for (int i = 0; i < 3; ++i)
    if (v[i] < lo || v[i] > hi) {
      std::ostringstream m;
      m << std::setprecision(10) << "element " << i << ": expected a number in [" << lo << ", " << hi << "], found " << v[i];
      n.fail(key, m.str());
    }
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// The tracker finds each marker as the dark-weighted centroid within marker_search_radius_mm of its
// rest position: a neighbour's dot inside that window pulls the centroid toward itself (and turns
// the shear's sign), so the grid's pitch must keep every neighbour's dot out of it.
void checkMarkerLayout(const ConfigNode& node, const GelSightParams& p) {
  const TactileOptics& o = p.optics;
  if (o.marker_rows == 0 || o.marker_cols == 0) return;
  // A single column (row) has no neighbour across: its pitch does not count.
  constexpr double kNoNeighbour = 1e30;
  const double pitch_x = o.marker_cols > 1 ? p.grid.widthMm() / o.marker_cols : kNoNeighbour;
  const double pitch_y = o.marker_rows > 1 ? p.grid.heightMm() / o.marker_rows : kNoNeighbour;
  // The tracker's box reaches up to a pixel past the search radius (rounded outward), a dot's
  // anti-aliased rim half a pixel past its radius.
  const double reach = p.pipeline.marker_search_radius_mm + o.marker_radius_mm + 1.5 * p.grid.mm_per_px;
  const double pitch = std::min(pitch_x, pitch_y);
  const bool dot_too_big = o.marker_radius_mm > p.pipeline.marker_search_radius_mm;
  if (!dot_too_big && pitch >= reach) return;
  std::ostringstream m;
  m << std::setprecision(4);
  if (dot_too_big) {
    m << "the markers' dots (marker_radius_mm " << o.marker_radius_mm << ") must fit the tracker's window "
      << "(pipeline.marker_search_radius_mm " << p.pipeline.marker_search_radius_mm << ")";
  } else {
    m << "the marker grid's pitch, " << pitch << " mm (" << (pitch_x < pitch_y ? "field width / marker_cols" : "field height / marker_rows")
      << "), must be at least pipeline.marker_search_radius_mm + optics.marker_radius_mm + 1.5 px = " << reach
      << " mm, or the tracker's window around a marker takes in its neighbour's dot: fewer markers, a smaller dot or search radius";
  }
  // Blame the first key given: the count that sets the short pitch, the dot, the window, the field.
  const auto optics = node.optionalMap("optics");
  const auto pipeline = node.optionalMap("pipeline");
  const char* count = pitch_x < pitch_y ? "marker_cols" : "marker_rows";
  if (!dot_too_big && optics && optics->has(count)) optics->fail(count, m.str());
  if (optics && optics->has("marker_radius_mm")) optics->fail("marker_radius_mm", m.str());
  if (pipeline && pipeline->has("marker_search_radius_mm")) pipeline->fail("marker_search_radius_mm", m.str());
  // Else a field made small enough to crowd the default markers.
  const ConfigNode grid = node.map("grid");
  const char* side = pitch_x < pitch_y ? "width_px" : "height_px";
  grid.fail(grid.has(side) ? side : "mm_per_px", m.str());
}

}  // namespace

std::optional<GelContactModel> gelContactModelNamed(const std::string& name) {
  if (name == "thin_layer") return GelContactModel::kThinLayer;
  if (name == "elastic_layer") return GelContactModel::kElasticLayer;
  if (name == "half_space") return GelContactModel::kHalfSpace;
  return std::nullopt;
}

GelSightParams loadGelSightParams(const ConfigNode& node) {
  node.allowOnly({"grid", "gel", "optics", "pipeline", "degradation"});
  GelSightParams p;
  if (const auto n = node.optionalMap("grid")) {
    n->allowOnly({"width_px", "height_px", "mm_per_px"});
    p.grid.width_px = static_cast<int>(n->integer("width_px", p.grid.width_px, 16, 4096));
    p.grid.height_px = static_cast<int>(n->integer("height_px", p.grid.height_px, 16, 4096));
    if (p.grid.width_px % 2 || p.grid.height_px % 2)
      n->fail(p.grid.width_px % 2 ? "width_px" : "height_px", "must be even (the contact mask works on 2 x 2 blocks)");
    p.grid.mm_per_px = n->numberIn("mm_per_px", p.grid.mm_per_px, 1e-3, 1.0);
  }
  if (const auto n = node.optionalMap("gel")) {
    n->allowOnly({"contact_model", "contact_cell_px", "thickness_mm", "spread_sigma_mm", "youngs_modulus_MPa",
                  "poisson_ratio", "shear_limit_per_indentation", "shear_decay_mm"});
    p.gel.contact_model =
        *gelContactModelNamed(n->choice("contact_model", "thin_layer", {"thin_layer", "elastic_layer", "half_space"}));
    p.gel.thickness_mm = n->numberIn("thickness_mm", p.gel.thickness_mm, 0.1, 20.0);
    p.gel.spread_sigma_mm = n->numberIn("spread_sigma_mm", p.gel.spread_sigma_mm, 0.0, 2.0);
    p.gel.youngs_modulus_MPa = n->numberIn("youngs_modulus_MPa", p.gel.youngs_modulus_MPa, 1e-3, 100.0);
    p.gel.poisson_ratio = n->numberIn("poisson_ratio", p.gel.poisson_ratio, 0.0, 0.499);
    p.gel.contact_cell_px = static_cast<int>(n->integer("contact_cell_px", p.gel.contact_cell_px, 1, 16));
    if (p.grid.width_px % p.gel.contact_cell_px || p.grid.height_px % p.gel.contact_cell_px) {
      std::ostringstream m;  // the default 2 tiles every grid, whose sides are even
      m << "the elastic gel's cells of " << p.gel.contact_cell_px << " px must tile the " << p.grid.width_px << " x "
        << p.grid.height_px << " px grid: choose a divisor of both";
      n->fail("contact_cell_px", m.str());
    }
    p.gel.shear_limit_per_indentation = n->numberIn("shear_limit_per_indentation", p.gel.shear_limit_per_indentation, 0.0, 100.0);
    p.gel.shear_decay_mm = n->numberIn("shear_decay_mm", p.gel.shear_decay_mm, 1e-3, 100.0);
  }
  if (const auto n = node.optionalMap("optics")) {
    n->allowOnly({"light_elevation_deg", "light_azimuth_red_deg", "ambient", "diffuse", "specular", "shininess",
                  "light_distance_mm", "background_rgb", "vignette", "led_tint", "marker_rows", "marker_cols",
                  "marker_radius_mm", "marker_darkness", "noise_sigma_dn"});
    TactileOptics& o = p.optics;
    o.light_elevation_deg = n->numberIn("light_elevation_deg", o.light_elevation_deg, 5.0, 85.0);
    o.light_azimuth_red_deg = n->numberIn("light_azimuth_red_deg", o.light_azimuth_red_deg, -360.0, 360.0);
    o.ambient = n->numberIn("ambient", o.ambient, 0.0, 10.0);
    o.diffuse = n->numberIn("diffuse", o.diffuse, 1e-3, 10.0);
    o.specular = n->numberIn("specular", o.specular, 0.0, 10.0);
    o.shininess = static_cast<int>(n->integer("shininess", o.shininess, 1, 1000));
    o.light_distance_mm = n->numberIn("light_distance_mm", o.light_distance_mm, 1.0, 1000.0);
    o.background_rgb = vec3(*n, "background_rgb", o.background_rgb, 1.0, 255.0);
    o.vignette = n->numberIn("vignette", o.vignette, 0.0, 0.9);
    o.led_tint = n->numberIn("led_tint", o.led_tint, 0.0, 0.5);
    o.marker_rows = static_cast<int>(n->integer("marker_rows", o.marker_rows, 0, 100));
    o.marker_cols = static_cast<int>(n->integer("marker_cols", o.marker_cols, 0, 100));
    o.marker_radius_mm = n->numberIn("marker_radius_mm", o.marker_radius_mm, 0.01, 2.0);
    // Below 1: a dot's black centre would read, in the pipeline's reference frame, as dead pixels.
    o.marker_darkness = n->numberIn("marker_darkness", o.marker_darkness, 0.0, 0.95);
    o.noise_sigma_dn = n->numberIn("noise_sigma_dn", o.noise_sigma_dn, 0.0, 50.0);
    const double s = std::sin(o.light_elevation_deg * M_PI / 180.0);
    if (o.ambient >= o.diffuse * s) {
      std::ostringstream m;
      m << "must be below diffuse * sin(light_elevation_deg) = " << o.diffuse * s
        << " for the depth inversion to be unique, found " << o.ambient;
      n->fail("ambient", m.str());
    }
  }
  if (p.gel.thickness_mm >= p.optics.light_distance_mm) {
    // Blame what the user wrote (the gel's thickness unless only the LED distance was given), with
    // both values.
    const auto gel = node.optionalMap("gel");
    const bool gel_given = gel && gel->has("thickness_mm");
    std::ostringstream msg;
    msg << "the gel's thickness (gel.thickness_mm " << p.gel.thickness_mm << ") must be below the LEDs' distance "
        << "(optics.light_distance_mm " << p.optics.light_distance_mm << ")";
    if (gel_given) gel->fail("thickness_mm", msg.str());
    node.map("optics").fail("light_distance_mm", msg.str());
  }
  if (const auto n = node.optionalMap("pipeline")) {
    n->allowOnly({"contact_threshold_dn", "min_contact_area_mm2", "dark_ratio", "marker_search_radius_mm",
                  "slip_abs_tol_mm", "slip_rel_tol", "normal_force_k_N_per_mm3", "min_channel_gain"});
    TactilePipelineParams& q = p.pipeline;
    q.contact_threshold_dn = n->numberIn("contact_threshold_dn", q.contact_threshold_dn, 0.0, 765.0);
    q.min_contact_area_mm2 = n->numberIn("min_contact_area_mm2", q.min_contact_area_mm2, 0.0, 1e4);
    q.dark_ratio = n->numberIn("dark_ratio", q.dark_ratio, 0.0, 1.0);
    q.marker_search_radius_mm = n->numberIn("marker_search_radius_mm", q.marker_search_radius_mm, 0.01, 10.0);
    q.slip_abs_tol_mm = n->numberIn("slip_abs_tol_mm", q.slip_abs_tol_mm, 0.0, 10.0);
    q.slip_rel_tol = n->numberIn("slip_rel_tol", q.slip_rel_tol, 0.0, 10.0);
    q.normal_force_k_N_per_mm3 = n->numberIn("normal_force_k_N_per_mm3", q.normal_force_k_N_per_mm3, 0.0, 1e3);
    q.min_channel_gain = n->numberIn("min_channel_gain", q.min_channel_gain, 0.0, 1.0);
  }
  if (const auto n = node.optionalMap("degradation")) {
    n->allowOnly({"led_intensity", "gel_sensitivity", "worn_patches", "worn_patch_radius_mm", "worn_patch_sensitivity",
                  "blur_sigma_px", "dead_pixel_fraction", "recalibration_depth_offset_mm"});
    TactileDegradation& d = p.degradation;
    d.led_intensity = vec3(*n, "led_intensity", d.led_intensity, 0.0, 2.0);
    d.gel_sensitivity = n->numberIn("gel_sensitivity", d.gel_sensitivity, 0.0, 2.0);
    d.worn_patches = static_cast<int>(n->integer("worn_patches", d.worn_patches, 0, 1000));
    d.worn_patch_radius_mm = n->numberIn("worn_patch_radius_mm", d.worn_patch_radius_mm, 0.0, 50.0);
    d.worn_patch_sensitivity = n->numberIn("worn_patch_sensitivity", d.worn_patch_sensitivity, 0.0, 1.0);
    d.blur_sigma_px = n->numberIn("blur_sigma_px", d.blur_sigma_px, 0.0, 10.0);
    // At most half: the pipeline's defective-pixel correction learns from a reference frame that is
    // not mostly black (sensors/dead_pixel_map.h: more would read as LEDs off, and it would correct nothing).
    d.dead_pixel_fraction = n->numberIn("dead_pixel_fraction", d.dead_pixel_fraction, 0.0, 0.5);
    d.recalibration_depth_offset_mm = n->numberIn("recalibration_depth_offset_mm", d.recalibration_depth_offset_mm, -5.0, 5.0);
  }
  // The spreading is a Gaussian of spread_sigma_mm on the pixel grid, whose kernel stops at 3 sigma
  // <= 31 px: a finer grid or a wider spreading than that is refused, not blurred with a cut kernel.
  const double sigma_px = p.gel.spread_sigma_mm / p.grid.mm_per_px;
  if (sigma_px > kMaxBlurSigmaPx) {
    std::ostringstream m;
    m << std::setprecision(4) << "a gel spreading of " << p.gel.spread_sigma_mm << " mm is " << sigma_px
      << " px on a grid of " << p.grid.mm_per_px << " mm/px; at most " << kMaxBlurSigmaPx
      << " px (3 sigma = 31 px): lower gel.spread_sigma_mm to at most " << kMaxBlurSigmaPx * p.grid.mm_per_px
      << " mm or coarsen grid.mm_per_px to at least " << p.gel.spread_sigma_mm / kMaxBlurSigmaPx;
    const auto gel = node.optionalMap("gel");
    if (gel && gel->has("spread_sigma_mm")) gel->fail("spread_sigma_mm", m.str());
    node.map("grid").fail("mm_per_px", m.str());
  }
  checkMarkerLayout(node, p);
  return p;
}

}  // namespace twin
