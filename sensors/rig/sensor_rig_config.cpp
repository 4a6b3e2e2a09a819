#include "sensors/rig/sensor_rig_config.h"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "sensors/camera_config.h"
#include "sensors/rig/pad_contact_input.h"
#include "sensors/sensor_timing_config.h"
#include "sensors/tactile_config.h"

namespace twin {

SensorRigSettings defaultSensorRigSettings() {
  SensorRigSettings s;
  s.camera.X_WC = defaultCameraPose();
  return s;
}

SensorRigSettings sensorRigSettingsFor(const Scenario& scenario) {
  const TimeUs step_us = scenario.physics.step_us;
  if (scenario.sensors) return loadSensorRigSettings(*scenario.sensors, step_us);
  SensorRigSettings s = defaultSensorRigSettings();
  if (const std::string misfit = defaultTimingMisfit(s.timing, step_us); !misfit.empty())
    throw InputError(scenario.source_file, "physics.rate_hz",
                     "does not fit the emulated sensors' default timing: " + misfit +
                         " (or choose a physics.rate_hz whose step divides 500 us: 2000, 4000, 10000 or 20000)");
  return s;
}

namespace {

// One entry of `lights:`: {kind: directional, direction: [x, y, z]} (the way the light travels,
// world frame) or {kind: point, position_m: [x, y, z]}; colour [1, 1, 1] (linear RGB, each 0..1),
// intensity (directional: irradiance scale; point: irradiance at 1 m).
sensors::Light loadLight(const ConfigNode& n) {
  n.allowOnly({"kind", "direction", "position_m", "colour", "intensity"});
  sensors::Light l;
  const bool point = n.choice("kind", "directional", {"directional", "point"}) == "point";
  l.kind = point ? sensors::Light::Kind::Point : sensors::Light::Kind::Directional;
  if (point) {
    if (n.has("direction")) n.fail("direction", "a point light has a position_m, not a direction");
    const auto p = n.vector("position_m", 3);
    l.vector_W = Eigen::Vector3d(p[0], p[1], p[2]);
  } else {
    if (n.has("position_m")) n.fail("position_m", "a directional light has a direction, not a position_m");
    const auto d = n.vector("direction", 3);
    l.vector_W = Eigen::Vector3d(d[0], d[1], d[2]);
    if (l.vector_W.norm() < 1e-9) n.fail("direction", "must be a non-zero vector");
  }
  const auto c = n.vectorIn("colour", 3, {1, 1, 1}, 0, 1);  // linear RGB
  l.colour = Eigen::Vector3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
  l.intensity = static_cast<float>(n.numberIn("intensity", 1.0, 0.0, 100.0));
  return l;
}

// Every image captured is held until its delivery, a latency later: latency / period of them at
// once. A camera at 2 kHz with a 1 s latency held 2,000 frames (4.4 GB for a 1 s episode, and
// tens of GB at a finer step), though each stream's period and latency are valid alone. At most
// kMaxImagesInFlight_bytes per stream, an error naming the latency (or the period, where the
// latency is the default).
void checkImagesInFlight(const ConfigNode& n, const SensorRigSettings& s) {
  constexpr double kMaxImagesInFlight_bytes = 1024.0 * 1024 * 1024;
  const auto check = [&](const char* sensor, TimeUs period_us, TimeUs latency_us, double frame_bytes) {
    const double frames = std::floor(static_cast<double>(latency_us) / static_cast<double>(period_us)) + 1;
    if (frames * frame_bytes <= kMaxImagesInFlight_bytes) return;
    std::ostringstream m;
    m << std::setprecision(3) << "holds " << static_cast<long long>(frames) << " frames in flight (latency / period), "
      << frames * frame_bytes / kMaxImagesInFlight_bytes << " GiB of images in memory at once; expected at most 1 GiB: "
      << "a shorter latency_ms, a longer period or smaller images";
    const std::optional<ConfigNode> timing = n.optionalMap("timing");
    const std::optional<ConfigNode> stream = timing ? timing->optionalMap(sensor) : std::nullopt;
    const char* key = stream && !stream->has("latency_ms") && (stream->has("period_us") || stream->has("rate_Hz"))
                          ? (stream->has("period_us") ? "period_us" : "rate_Hz")
                          : "latency_ms";
    throw InputError(n.file(), n.fieldPath(std::string("timing.") + sensor + "." + key), m.str());
  };
  const TactileGrid& g = s.gelsight.grid;
  check("tactile", s.timing.tactile_period_us, s.timing.tactile_latency_us, 2.0 * 3 * g.width_px * g.height_px);
  if (s.camera_enabled) {
    const double px = static_cast<double>(s.camera.intrinsics.width_px) * s.camera.intrinsics.height_px;
    check("camera", s.timing.camera_period_us, s.timing.camera_latency_us, px * (3 + 2));  // RGB bytes, depth uint16
  }
}

}  // namespace

SensorRigSettings loadSensorRigSettings(const ConfigNode& n, TimeUs step_us) {
  n.allowOnly({"timing", "camera_enabled", "camera", "lights", "object_appearance", "tactile", "ft", "gripper"});
  SensorRigSettings s = defaultSensorRigSettings();
  s.camera_enabled = n.boolean("camera_enabled", true);
  // The F/T preset first: the FT 300 streams at its own 100 Hz, and the timing's checks (a phase
  // below the period, a period of whole physics steps) must see the period it will run at.
  std::optional<ConfigNode> ft_node = n.optionalMap("ft");
  bool ft300 = false;
  if (ft_node) {
    ft_node->allowOnly({"preset", "age_years"});
    ft300 = ft_node->choice("preset", "ati_mini45", {"ati_mini45", "robotiq_ft300"}) == "robotiq_ft300";
    s.ft = ft300 ? ftParamsRobotiqFt300() : FtSensorParams{};
    s.ft = agedFtParams(s.ft, ft_node->numberIn("age_years", 0.0, 0.0, 50.0));
  }
  // The FT 300's noise figures are its 100 Hz stream's: read at the default 2 kHz, 20 independent
  // samples per 10 ms would average 4.5 times below the sheet's noise. Its F/T period is 10 ms
  // then, unless the scenario's timing sets one.
  SensorTiming timing_defaults;
  if (ft300) timing_defaults.ft_period_us = 10'000;
  if (auto t = n.optionalMap("timing")) {
    s.timing = loadSensorTiming(*t, step_us, timing_defaults);
  } else if (const std::string misfit = defaultTimingMisfit(timing_defaults, step_us); !misfit.empty()) {
    n.fail("timing", misfit);
  } else {
    s.timing = timing_defaults;
  }
  if (auto c = n.optionalMap("camera")) {
    s.camera = sensors::loadCameraSettings(*c);
    if (!c->has("position_m")) s.camera.X_WC = defaultCameraPose();
  }
  if (n.has("lights")) {
    const std::vector<ConfigNode> lights = n.sequence("lights");
    if (lights.size() > static_cast<std::size_t>(sensors::MeshRenderer::kMaxLights))
      n.fail("lights", "at most " + std::to_string(sensors::MeshRenderer::kMaxLights) + " lights, got " +
                           std::to_string(lights.size()));
    s.lights.clear();
    for (const ConfigNode& l : lights) s.lights.push_back(loadLight(l));
  }
  if (auto a = n.optionalMap("object_appearance")) {
    a->allowOnly({"albedo", "specular"});
    SceneRender::Appearance& look = s.object_appearance;
    const Eigen::Vector3d fallback = look.albedo.cast<double>();
    const std::vector<double> c = a->vectorIn("albedo", 3, {fallback.x(), fallback.y(), fallback.z()}, 0, 1);  // linear RGB
    look.albedo = Eigen::Vector3f(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
    look.specular = static_cast<float>(a->numberIn("specular", look.specular, 0.0, 1.0));
  }
  if (auto g = n.optionalMap("gripper")) {
    // 0 reads the simulator's value unquantised; at most a tenth of the stroke and of the force range.
    g->allowOnly({"width_resolution_mm", "force_resolution_N"});
    s.gripper.width_resolution_m = 1e-3 * g->numberIn("width_resolution_mm", 1e3 * s.gripper.width_resolution_m, 0.0, 8.5);
    s.gripper.force_resolution_N = g->numberIn("force_resolution_N", s.gripper.force_resolution_N, 0.0, 23.5);
  }
  if (auto t = n.optionalMap("tactile")) {
    s.gelsight = loadGelSightParams(*t);
    // The camera images the gel on the pad's face: a field wider than the face would image nothing.
    const TactileGrid& g = s.gelsight.grid;
    const bool too_wide = g.widthMm() > kPadFaceWidthMm + 1e-9, too_tall = g.heightMm() > kPadFaceHeightMm + 1e-9;
    if (too_wide || too_tall) {
      std::ostringstream m;
      m << std::setprecision(4) << "the field, " << g.width_px << " x " << g.height_px << " px at " << g.mm_per_px
        << " mm/px = " << g.widthMm() << " x " << g.heightMm() << " mm, must fit the pad's " << kPadFaceWidthMm << " x "
        << kPadFaceHeightMm << " mm face (docs/robot.md): fewer pixels or a finer mm_per_px";
      const ConfigNode grid = t->map("grid");
      const char* count = too_wide ? "width_px" : "height_px";
      grid.fail(grid.has(count) ? count : "mm_per_px", m.str());
    }
  }
  checkImagesInFlight(n, s);
  return s;
}

}  // namespace twin
