#include "sensors/sensor_timing_config.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>

#include "core/error.h"

namespace twin {
namespace {

constexpr double kMaxLatencyMs = 1000.0;

// Reads rate_Hz or period_us (not both) into period_us, validating against the physics step.
void readPeriod(const ConfigNode& n, TimeUs step_us, TimeUs& period_us) {
  const bool has_rate = n.has("rate_Hz"), has_period = n.has("period_us");
  if (has_rate && has_period) n.fail("rate_Hz", "give rate_Hz or period_us, not both");
  std::string key;
  if (has_rate) {
    key = "rate_Hz";
    const double rate = n.number(key);
    if (!(rate > 0)) {
      std::ostringstream m;
      m << "expected a positive rate, found " << rate;
      n.fail(key, m.str());
    }
    const double period = 1e6 / rate;
    // The same bounds as period_us's, before any conversion to the integer clock.
    if (!(period >= 1 && period <= 3.6e9)) {
      std::ostringstream s;
      s << "a rate of " << rate << " Hz is a period of " << period << " us; expected 1 us to 3.6e9 us (1 MHz to "
        << "1 / 3600 Hz)";
      n.fail(key, s.str());
    }
    const double rounded = std::round(period);
    if (std::abs(period - rounded) > 1e-6 * period) {
      std::ostringstream s;
      s << "a rate of " << rate << " Hz is a period of " << period
        << " us, not a whole number of microseconds; give period_us instead (e.g. "
        << std::max<TimeUs>(step_us, std::llround(period / step_us) * step_us) << ")";
      n.fail(key, s.str());
    }
    period_us = static_cast<TimeUs>(rounded);
  } else if (has_period) {
    key = "period_us";
    period_us = n.integer(key, 0, 1, 3'600'000'000LL);
  } else {
    key = "period_us";  // default kept; it is still checked against this step below
  }
  if (period_us <= 0) n.fail(key, "expected a positive period, found " + std::to_string(period_us));
  if (period_us % step_us != 0) {
    std::ostringstream s;
    const TimeUs below = (period_us / step_us) * step_us, above = below + step_us;
    s << "period " << period_us << " us is not a whole number of physics steps of " << step_us << " us; nearest valid ";
    if (below > 0) s << "periods: " << below << " or " << above << " us";
    else s << "period: " << above << " us (the physics step; a faster sensor needs a faster physics.rate_hz)";
    n.fail(key, s.str());
  }
}

void readLatency(const ConfigNode& n, TimeUs& latency_us) {
  if (!n.has("latency_ms")) return;
  // At most 1 s: a capture is held until its delivery (a camera frame ~2 MB), and a sensor that
  // late has left every closed loop long before.
  const double ms = n.numberIn("latency_ms", 0.0, kMaxLatencyMs);
  const double us = ms * 1e3;
  if (std::abs(us - std::round(us)) > 1e-6) {
    std::ostringstream m;
    m << std::setprecision(10) << "must be a whole number of microseconds, found " << ms << " ms";
    n.fail("latency_ms", m.str());
  }
  latency_us = static_cast<TimeUs>(std::llround(us));
}

void readPhase(const ConfigNode& n, TimeUs& phase_us) { phase_us = n.integer("phase_us", phase_us, 0, 3'600'000'000LL); }

// Why one sensor's default period or phase cannot run on this step, or "" when both can.
std::string defaultStepMisfit(const std::string& key, TimeUs period_us, TimeUs phase_us, TimeUs step_us) {
  const char* what = period_us % step_us != 0 ? "period" : phase_us % step_us != 0 ? "phase" : nullptr;
  if (!what) return "";
  const TimeUs value = period_us % step_us != 0 ? period_us : phase_us;
  return "the default " + std::string(what) + " " + std::to_string(value) + " us is not a whole number of physics steps of " +
         std::to_string(step_us) + " us; set " + key + "." + what + "_us";
}

}  // namespace

std::string defaultTimingMisfit(const SensorTiming& t, TimeUs step_us) {
  const std::pair<const char*, std::pair<TimeUs, TimeUs>> sensors[] = {
      {"ft", {t.ft_period_us, t.ft_phase_us}},
      {"tactile", {t.tactile_period_us, t.tactile_phase_us}},
      {"camera", {t.camera_period_us, t.camera_phase_us}},
      {"controller", {t.controller_period_us, 0}},
      {"gripper", {t.gripper_period_us, t.gripper_phase_us}}};
  for (const auto& [key, period_phase] : sensors) {
    const std::string misfit = defaultStepMisfit(std::string("sensors.timing.") + key, period_phase.first, period_phase.second, step_us);
    if (!misfit.empty()) return misfit;
  }
  return "";
}

SensorTiming loadSensorTiming(const ConfigNode& node, TimeUs step_us, const SensorTiming& defaults) {
  if (step_us <= 0) throw InputError(node.file(), node.path(), "physics step must be positive, found " + std::to_string(step_us) + " us");
  node.allowOnly({"ft", "tactile", "camera", "controller", "gripper", "fusion"});
  SensorTiming t = defaults;
  struct Sensor {
    const char* key;
    TimeUs* period;
    TimeUs* latency;
    TimeUs* phase;
  };
  const Sensor sensors[] = {{"ft", &t.ft_period_us, &t.ft_latency_us, &t.ft_phase_us},
                            {"tactile", &t.tactile_period_us, &t.tactile_latency_us, &t.tactile_phase_us},
                            {"camera", &t.camera_period_us, &t.camera_latency_us, &t.camera_phase_us},
                            {"controller", &t.controller_period_us, &t.controller_latency_us, nullptr},
                            {"gripper", &t.gripper_period_us, &t.gripper_latency_us, &t.gripper_phase_us}};
  for (const Sensor& s : sensors) {
    const auto sub = node.optionalMap(s.key);
    if (!sub) {
      const std::string misfit =
          defaultStepMisfit(std::string("sensors.timing.") + s.key, *s.period, s.phase ? *s.phase : 0, step_us);
      if (!misfit.empty()) node.fail(s.key, misfit);
      continue;
    }
    if (s.phase) sub->allowOnly({"rate_Hz", "period_us", "latency_ms", "phase_us"});
    else sub->allowOnly({"rate_Hz", "period_us", "latency_ms"});
    readPeriod(*sub, step_us, *s.period);
    readLatency(*sub, *s.latency);
    if (s.phase) {
      readPhase(*sub, *s.phase);
      if (*s.phase % step_us != 0) sub->fail("phase_us", "must be a whole number of physics steps of " + std::to_string(step_us) + " us");
      // The phase places the captures within one period; a longer one would only delay (or, past
      // the episode, silently switch off) the sensor.
      if (*s.phase >= *s.period)
        sub->fail("phase_us", "must be below the period (" + std::to_string(*s.period) + " us), found " + std::to_string(*s.phase) +
                                  (sub->has("phase_us") ? " us" : " us, the default: set phase_us"));
    }
  }
  if (const auto f = node.optionalMap("fusion")) {
    f->allowOnly({"latency_ms"});
    readLatency(*f, t.fusion_latency_us);
  }
  return t;
}

}  // namespace twin
