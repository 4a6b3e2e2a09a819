#include "sensors/camera_config.h"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "sensors/mesh_renderer.h"

namespace twin::sensors {
namespace {

// Element `i` of the list `key`, read as the number v, as a whole number in [lo, hi].
int wholeNumber(const ConfigNode& node, const std::string& key, std::size_t i, double v, int lo, int hi) {
  if (v != std::floor(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << "element " << i << ": expected a whole number in [" << lo << ", " << hi << "], found " << std::setprecision(17) << v;
    node.fail(key, s.str());
  }
  return static_cast<int>(v);
}

Eigen::Vector3d vec3(const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

CameraSettings loadCameraSettings(const ConfigNode& node) {
  node.allowOnly({"preset", "resolution", "hfov_deg", "intrinsics", "position_m", "look_at_m", "up", "near_m",
                  "far_m", "depth", "rgb"});
  CameraSettings s;

  // Image geometry: a preset, or a resolution (with the D435i's FOV unless told otherwise), or
  // explicit calibrated intrinsics.
  if (node.has("preset") && node.has("resolution"))
    node.fail("resolution", "give either 'preset' or 'resolution', not both");
  int width = 640, height = 480;
  const std::string preset = node.choice("preset", "d435i_640x480", {"d435i_640x480", "d435i_848x480"});
  if (preset == "d435i_848x480") width = 848;
  if (node.has("resolution")) {
    const auto r = node.vector("resolution", 2);
    width = wholeNumber(node, "resolution", 0, r[0], 16, 4096);
    height = wholeNumber(node, "resolution", 1, r[1], 16, 4096);
  }
  const double hfov = node.numberIn("hfov_deg", 87.0, 10.0, 150.0);
  s.intrinsics = d435iIntrinsics(width, height, hfov);
  if (auto k = node.optionalMap("intrinsics")) {
    // Calibrated intrinsics replace the FOV model's fx and fy: a FOV given beside them would be ignored.
    if (node.has("hfov_deg")) node.fail("hfov_deg", "give either 'hfov_deg' or 'intrinsics', not both");
    k->allowOnly({"fx", "fy", "cx", "cy"});
    s.intrinsics.fx = k->numberIn("fx", 1.0, 1e5);
    s.intrinsics.fy = k->numberIn("fy", 1.0, 1e5);
    s.intrinsics.cx = k->numberIn("cx", -0.5, width - 0.5);
    s.intrinsics.cy = k->numberIn("cy", -0.5, height - 0.5);
  }

  if (node.has("position_m") != node.has("look_at_m"))
    node.fail(node.has("position_m") ? "look_at_m" : "position_m", "position_m and look_at_m come together");
  if (node.has("up") && !node.has("position_m"))
    node.fail("up", "orients a camera placed with position_m and look_at_m; give those too (the default pose has its own up)");
  if (node.has("position_m")) {
    const Eigen::Vector3d eye = vec3(node.vector("position_m", 3));
    const Eigen::Vector3d target = vec3(node.vector("look_at_m", 3));
    const Eigen::Vector3d up = vec3(node.vector("up", 3, {0, 0, 1}));
    if ((target - eye).norm() < 1e-6) node.fail("look_at_m", "must differ from position_m");
    if (up.norm() < 1e-9) node.fail("up", "must be a non-zero vector");
    // Along the view the image's roll is undefined (a camera looking straight down is a common mount).
    if (up.normalized().cross((target - eye).normalized()).norm() < 1e-6)
      node.fail("up", std::string(node.has("up") ? "is" : "the default [0, 0, 1] is") +
                          " parallel to the view (look_at_m - position_m), which leaves the image's roll undefined: "
                          "give an up across the view, e.g. up: [1, 0, 0] for a camera looking straight down");
    s.X_WC = lookAt(eye, target, up);
  }
  s.near_m = node.numberIn("near_m", s.near_m, 1e-4, 10.0);
  s.far_m = node.numberIn("far_m", s.far_m, 0.1, 1000.0);
  if (s.far_m <= s.near_m) node.fail("far_m", "must exceed near_m");

  if (auto d = node.optionalMap("depth")) {
    if (d->has("hfov_deg"))  // accepted until 2026-12-25, when the stereo focal length became the image's fx
      d->fail("hfov_deg", "is no longer a key: the stereo focal length is the image's fx (camera.hfov_deg or "
                          "camera.intrinsics.fx)");
    d->allowOnly({"enabled", "baseline_m", "subpixel", "max_disparity_px", "min_range_m", "max_range_m",
                  "stereo_occlusion", "edge_discontinuity", "edge_band_px", "dark_return_lo", "dark_return_hi",
                  "specular_threshold", "specular_mirror_deg", "specular_grazing_deg"});
    auto& m = s.depth;
    m.enabled = d->boolean("enabled", m.enabled);
    m.baseline_m = d->numberIn("baseline_m", m.baseline_m, 0.001, 1.0);
    m.subpixel = d->numberIn("subpixel", m.subpixel, 0.0, 1.0);
    m.max_disparity_px = d->numberIn("max_disparity_px", m.max_disparity_px, 1.0, 1024.0);
    m.min_range_m = d->numberIn("min_range_m", m.min_range_m, 0.0, 10.0);
    m.max_range_m = d->numberIn("max_range_m", m.max_range_m, 0.01, 65.0);  // uint16 mm tops out at 65.5 m
    m.stereo_occlusion = d->boolean("stereo_occlusion", m.stereo_occlusion);
    m.edge_discontinuity = d->numberIn("edge_discontinuity", m.edge_discontinuity, 0.0, 1.0);
    m.edge_band_px = static_cast<int>(d->integer("edge_band_px", m.edge_band_px, 0, 16));
    m.dark_return_lo = d->numberIn("dark_return_lo", m.dark_return_lo, 0.0, 1.0);
    m.dark_return_hi = d->numberIn("dark_return_hi", m.dark_return_hi, 0.0, 1.0);
    if (m.dark_return_hi <= m.dark_return_lo) {
      // Blame the key the user wrote: with only one of the two given, the other is the default.
      const bool only_lo = d->has("dark_return_lo") && !d->has("dark_return_hi");
      std::ostringstream msg;
      msg << "dark_return_hi (" << m.dark_return_hi << (only_lo ? ", the default" : "") << ") must exceed dark_return_lo ("
          << m.dark_return_lo << ")";
      d->fail(only_lo ? "dark_return_lo" : "dark_return_hi", msg.str());
    }
    m.specular_threshold = d->numberIn("specular_threshold", m.specular_threshold, 0.0, 1.0);
    m.specular_mirror_deg = d->numberIn("specular_mirror_deg", m.specular_mirror_deg, 0.0, 90.0);
    m.specular_grazing_deg = d->numberIn("specular_grazing_deg", m.specular_grazing_deg, 0.0, 90.0);
    if (m.specular_mirror_deg >= m.specular_grazing_deg) {  // else every specular pixel is invalid
      std::ostringstream msg;
      msg << "specular_mirror_deg (" << m.specular_mirror_deg << ") must be below specular_grazing_deg ("
          << m.specular_grazing_deg << ")";
      d->fail(d->has("specular_grazing_deg") ? "specular_grazing_deg" : "specular_mirror_deg", msg.str());
    }
  }
  // The range window against the minimum range in effect, given or derived from the image's fx
  // (a long calibrated fx alone can push it past max_range_m): else no pixel has depth.
  // Blamed on the first key given that sets either end (a disabled depth model has no range).
  const double min_range = minRange_m(s);
  if (s.depth.enabled && s.depth.max_range_m <= min_range) {
    std::ostringstream msg;
    msg << std::setprecision(4) << "the depth range is empty: max_range_m (" << s.depth.max_range_m
        << " m) must exceed the minimum range, " << min_range << " m"
        << (s.depth.min_range_m > 0 ? " (min_range_m)" : " (fx * baseline_m / max_disparity_px)");
    if (const std::optional<ConfigNode> d = node.optionalMap("depth"))
      for (const char* key : {"max_range_m", "min_range_m", "max_disparity_px", "baseline_m"})
        if (d->has(key)) d->fail(key, msg.str());
    for (const char* key : {"intrinsics", "hfov_deg", "resolution", "preset"})
      if (node.has(key)) node.fail(key, msg.str());
    node.fail("depth", msg.str());  // not reached: the defaults give 0.16 m against 6 m
  }
  // The clip planes bound what is drawn: a window that misses the depth range leaves every pixel
  // without depth. (A far plane inside the range cuts the depth there, as asked.)
  if (s.depth.enabled && (s.near_m >= s.depth.max_range_m || s.far_m <= min_range)) {
    std::ostringstream msg;
    msg << std::setprecision(4) << "the clip planes [near_m " << s.near_m << ", far_m " << s.far_m
        << "] m miss the depth range [" << min_range << ", " << s.depth.max_range_m << "] m: no pixel could have depth";
    node.fail(s.near_m >= s.depth.max_range_m ? "near_m" : "far_m", msg.str());
  }
  if (auto c = node.optionalMap("rgb")) {
    c->allowOnly({"enabled", "exposure", "light_scale", "illuminant_K", "white_balance_K", "glare", "read_noise",
                  "shot_noise"});
    auto& m = s.rgb;
    m.enabled = c->boolean("enabled", m.enabled);
    m.exposure = c->numberIn("exposure", m.exposure, 0.01, 100.0);
    m.light_scale = c->numberIn("light_scale", m.light_scale, 0.2, 2.0);
    // Below about 1900 K the black-body fit (blackbodyRgb) has no blue at all, which no white
    // balance can undo; 2800-6500 K is the D435i colour camera's manual white-balance range.
    m.illuminant_K = c->numberIn("illuminant_K", m.illuminant_K, 2000.0, 40000.0);
    m.white_balance_K = c->numberIn("white_balance_K", m.white_balance_K, 2800.0, 6500.0);
    m.glare = c->numberIn("glare", m.glare, 0.0, 10.0);
    m.read_noise = c->numberIn("read_noise", m.read_noise, 0.0, 0.5);
    m.shot_noise = c->numberIn("shot_noise", m.shot_noise, 0.0, 0.5);
  }
  return s;
}

}  // namespace twin::sensors
