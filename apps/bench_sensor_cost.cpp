#include "apps/bench_sensor_cost.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "apps/thread_time.h"
#include "sim/episode.h"
#include "sim/scenario.h"

#ifdef TWIN_HAVE_SENSORS
#include "sensors/rig/episode_dump.h"
#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#endif

namespace twin {

#ifdef TWIN_HAVE_SENSORS
namespace {

/// Takes every delivered message and drops it: the cost of the sensors without any consumer.
class CountingSink : public MessageSink {
 public:
  void onWrench(const WrenchMsg&, TimeUs) override { ++messages; }
  void onTactile(const TactileMsg&, TimeUs) override { ++messages; }
  void onCameraFrame(const CameraFrameMsg&, TimeUs) override { ++messages; }
  long messages = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// "+32 % (+29 to +49 %)": the median and range of the per-repeat overheads. Each repeat's runs
/// follow one another, so its ratio is taken under one machine load; on a shared machine that
/// is steadier than the ratio of the medians.
std::string pairedOverhead(const std::vector<double>& base, const std::vector<double>& with) {
  std::vector<double> pct;
  for (std::size_t r = 0; r < base.size(); ++r) pct.push_back(100.0 * (with[r] / base[r] - 1.0));
  char buf[96];
  const auto [lo, hi] = std::minmax_element(pct.begin(), pct.end());
  if (pct.size() == 1) std::snprintf(buf, sizeof(buf), "%+.0f %%", pct[0]);
  else std::snprintf(buf, sizeof(buf), "%+.0f %% (%+.0f to %+.0f %%)", median(pct), *lo, *hi);
  return buf;
}

/// Runs one episode and adds where the physics thread's time went (when the kernel reports it).
struct PhysicsThreadSpans {
  std::vector<double> on_cpu_s, waiting_core_s, blocked_s;
  template <class Run>
  double time(Run run) {
    const auto t0 = currentThreadTime();
    const auto w0 = std::chrono::steady_clock::now();
    run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const auto t1 = currentThreadTime();
    if (t0 && t1) {
      on_cpu_s.push_back(t1->on_cpu_s - t0->on_cpu_s);
      waiting_core_s.push_back(t1->waiting_core_s - t0->waiting_core_s);
      blocked_s.push_back(std::max(0.0, wall - on_cpu_s.back() - waiting_core_s.back()));
    }
    return wall;
  }
};

}  // namespace

void benchSensorCost(const std::string& scenario_path, int repeats) {
  const Scenario s = loadScenario(scenario_path);
  const SensorRigSettings settings = sensorRigSettingsFor(s);
  // The process's own folder: two benches at once (or two users) must not remove each other's dump.
  const std::filesystem::path dump_dir =
      std::filesystem::temp_directory_path() / ("twin_bench_dump_" + std::to_string(::getpid()));
  std::vector<double> off, on, dumped;
  long messages = 0;
  int camera_frames = 0, tactile_frames = 0;
  std::string renderer;
  PhysicsThreadSpans spans_off, spans_on;
  for (int r = 0; r < repeats; ++r) {
    std::ostringstream trace;
    spans_off.time([&] { off.push_back(runScriptedEpisode(s, trace).wall_time_s); });
    {
      std::ostringstream t;
      CountingSink sink;
      SensorRig rig(settings, s.seed, sink);
      renderer = rig.rendererName();
      spans_on.time([&] { on.push_back(runScriptedEpisode(s, t, nullptr, &rig).wall_time_s); });
      messages = sink.messages;
    }
    {
      std::ostringstream t;
      std::filesystem::remove_all(dump_dir);
      EpisodeDump dump(dump_dir.string());
      SensorRig rig(settings, s.seed, dump);
      // The run's wall time includes waiting for the last images to be written.
      const auto t0 = std::chrono::steady_clock::now();
      runScriptedEpisode(s, t, nullptr, &rig);
      dump.finish();
      dumped.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      camera_frames = dump.cameraFrames();
      tactile_frames = dump.tactileFrames();
    }
    std::fprintf(stderr, "twin bench: sensor cost run %d/%d done\n", r + 1, repeats);
  }
  std::filesystem::remove_all(dump_dir);
  const double base = median(off), with = median(on), with_dump = median(dumped);
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf("\n## Sensor cost on the scripted grasp (%s, %.2f s simulated, median of %d; camera by %s, "
              "LP_NUM_THREADS=%s)\n\n",
              s.name.c_str(), s.durationSeconds(), repeats, renderer.c_str(), lp ? lp : "unset");
  std::printf("| run | median wall time s | overhead vs no sensors: median of the repeats (range) |\n|---|---|---|\n");
  std::printf("| no sensors | %.2f | - |\n", base);
  std::printf("| all sensors emulated (%ld messages delivered) | %.2f | %s |\n", messages, with,
              pairedOverhead(off, on).c_str());
  // Frames, not files: a camera frame is an RGB and a depth PNG, a tactile frame one pad's image.
  std::printf("| sensors + --dump (%d camera and %d tactile frames, PNGs written on a worker thread) | %.2f | %s |\n",
              camera_frames, tactile_frames, with_dump, pairedOverhead(off, dumped).c_str());
  if (!spans_on.on_cpu_s.empty() && !spans_off.on_cpu_s.empty()) {
    // Why the sensors cost what they cost: the physics thread either works (its own stepping plus
    // sampling the sensors' inputs), waits for a core the workers hold, or waits for an image.
    std::printf("\nPhysics thread, medians, s (Linux scheduler accounting): no sensors: on a core %.2f, waiting for a "
                "core %.2f; all sensors: on a core %.2f, waiting for a core %.2f, waiting for sensor images %.2f.\n",
                median(spans_off.on_cpu_s), median(spans_off.waiting_core_s), median(spans_on.on_cpu_s),
                median(spans_on.waiting_core_s), median(spans_on.blocked_s));
  }
}
#else
void benchSensorCost(const std::string&, int) {
  std::printf("\n## Sensor cost\n\nThis build has no sensor emulators (configure with -DTWIN_WITH_SENSORS=ON).\n");
}
#endif

}  // namespace twin
