#include "apps/bench_sensor_cost.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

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
  return v[v.size() / 2];
}

}  // namespace

void benchSensorCost(const std::string& scenario_path, int repeats) {
  const Scenario s = loadScenario(scenario_path);
  const SensorRigSettings settings =
      s.sensors ? loadSensorRigSettings(*s.sensors, s.physics.step_us) : defaultSensorRigSettings();
  const std::filesystem::path dump_dir =
      std::filesystem::temp_directory_path() / ("twin_bench_dump_" + std::to_string(s.seed));
  std::vector<double> off, on, dumped;
  long messages = 0;
  int frames = 0;
  std::string renderer;
  for (int r = 0; r < repeats; ++r) {
    std::ostringstream trace;
    off.push_back(runScriptedEpisode(s, trace).wall_time_s);
    {
      std::ostringstream t;
      CountingSink sink;
      SensorRig rig(settings, s.seed, sink);
      renderer = rig.rendererName();
      on.push_back(runScriptedEpisode(s, t, nullptr, &rig).wall_time_s);
      messages = sink.messages;
    }
    {
      std::ostringstream t;
      std::filesystem::remove_all(dump_dir);
      EpisodeDump dump(dump_dir.string(), s.durationSeconds());
      SensorRig rig(settings, s.seed, dump);
      // The run's wall time includes waiting for the last images to be written.
      const auto t0 = std::chrono::steady_clock::now();
      runScriptedEpisode(s, t, nullptr, &rig);
      dump.finish();
      dumped.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      frames = dump.cameraFrames() + dump.tactileFrames();
    }
    std::fprintf(stderr, "twin bench: sensor cost run %d/%d done\n", r + 1, repeats);
  }
  std::filesystem::remove_all(dump_dir);
  const double base = median(off), with = median(on), with_dump = median(dumped);
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf("\n## Sensor cost on the scripted grasp (%s, %.2f s simulated, median of %d; camera by %s, "
              "LP_NUM_THREADS=%s)\n\n",
              s.name.c_str(), s.durationSeconds(), repeats, renderer.c_str(), lp ? lp : "unset");
  std::printf("| run | wall time s | overhead vs no sensors |\n|---|---|---|\n");
  std::printf("| no sensors | %.2f | - |\n", base);
  std::printf("| all sensors emulated (%ld messages delivered) | %.2f | %+.0f %% |\n", messages, with,
              100.0 * (with / base - 1.0));
  std::printf("| sensors + --dump (%d images, PNG on a worker thread) | %.2f | %+.0f %% |\n", frames, with_dump,
              100.0 * (with_dump / base - 1.0));
}
#else
void benchSensorCost(const std::string&, int) {
  std::printf("\n## Sensor cost\n\nThis build has no sensor emulators (configure with -DTWIN_WITH_SENSORS=ON).\n");
}
#endif

}  // namespace twin
