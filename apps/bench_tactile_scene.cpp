#include "apps/bench_tactile_scene.h"

#include <array>
#include <cstdio>
#include <memory>
#include <sstream>
#include <vector>

#include "apps/bench_clock.h"
#include "sim/episode.h"
#include "sim/scenario.h"

#ifdef TWIN_HAVE_SENSORS
#include "sensors/gelsight_model.h"
#include "sensors/rig/pad_contact_input.h"
#include "sensors/rig/sensor_rig_config.h"
#endif

namespace twin {

#ifdef TWIN_HAVE_SENSORS
namespace {

struct FrameCosts {
  std::vector<double> input_ms, sense_wall_ms, sense_cpu_ms;
  std::vector<double> triangles;  // per pad input
  // Per stage (GelSightModel::stageMs), both pads summed: indentation, spreading, markers,
  // shading, image, features.
  std::array<std::vector<double>, 6> stage_ms;
};

constexpr const char* kStageNames[6] = {"indentation (rasteriser, Winkler solve)", "gel spreading", "markers",
                                        "shading", "lighting, noise, quantisation", "pipeline features"};

/// At each tactile period, samples both pads' contact from the scene and synthesises their frames
/// on this thread (the rig does the second part on a worker), physics paused meanwhile.
class TactileCostProbe : public StepListener {
 public:
  explicit TactileCostProbe(const SensorRigSettings& settings)
      : settings_(settings),
        pads_{GelSightModel(settings.gelsight, Rng(1).substream("tactile_left"), 0),
              GelSightModel(settings.gelsight, Rng(1).substream("tactile_right"), 1)} {}
  void start(const GraspScene& scene) override {
    for (int f = 0; f < 2; ++f) inputs_[f] = std::make_unique<PadContactInput>(scene, f);
  }
  void afterStep(const GraspScene& scene, TimeUs now_us) override {
    const SensorTiming& t = settings_.timing;
    if (!isDue(now_us, t.tactile_period_us, t.tactile_phase_us)) return;
    const double i0 = threadCpuMs();
    const TactileContactInput* in[2] = {&inputs_[0]->build(scene), &inputs_[1]->build(scene)};
    const double w0 = wallMs(), c0 = threadCpuMs();
    for (int f = 0; f < 2; ++f) pads_[f].sense(now_us, *in[f]);
    const double w1 = wallMs(), c1 = threadCpuMs();
    const bool touching = !pads_[0].truth().contact_box.empty() || !pads_[1].truth().contact_box.empty();
    FrameCosts& c = touching ? contact : untouched;
    c.input_ms.push_back(c0 - i0);
    c.sense_wall_ms.push_back(w1 - w0);
    c.sense_cpu_ms.push_back(c1 - c0);
    for (int f = 0; f < 2; ++f) c.triangles.push_back(static_cast<double>(in[f]->triangles.size()));
    const TactileStageMs &a = pads_[0].stageMs(), &b = pads_[1].stageMs();
    const double both[6] = {a.indentation + b.indentation, a.spreading + b.spreading, a.markers + b.markers,
                            a.shading + b.shading,         a.image + b.image,         a.features + b.features};
    for (int k = 0; k < 6; ++k) c.stage_ms[k].push_back(both[k]);
  }
  void finish(const GraspScene&) override {}

  FrameCosts contact, untouched;

 private:
  SensorRigSettings settings_;
  std::array<GelSightModel, 2> pads_;
  std::array<std::unique_ptr<PadContactInput>, 2> inputs_;
};

void printRow(const char* what, const FrameCosts& c) {
  if (c.sense_wall_ms.empty()) {
    std::printf("| %s | 0 | | | | |\n", what);
    return;
  }
  std::printf("| %s | %zu | %.0f | %.2f / %.2f | %.2f / %.2f | %.2f / %.2f |\n", what, c.sense_wall_ms.size(),
              quantile(c.triangles, 0.5), quantile(c.input_ms, 0.5), quantile(c.input_ms, 0.9),
              quantile(c.sense_cpu_ms, 0.5), quantile(c.sense_cpu_ms, 0.9), quantile(c.sense_wall_ms, 0.5),
              quantile(c.sense_wall_ms, 0.9));
}

}  // namespace

void benchTactileScene(const std::string& scenario_path) {
  const Scenario s = loadScenario(scenario_path);
  const SensorRigSettings settings = sensorRigSettingsFor(s);
  TactileCostProbe probe(settings);
  std::ostringstream trace;
  runScriptedEpisode(s, trace, nullptr, &probe);
  const TactileGrid& g = settings.gelsight.grid;
  std::printf("\n## Tactile frame on the scenario's own contacts (%s; both pads, %dx%d each)\n\n", s.name.c_str(),
              g.width_px, g.height_px);
  std::printf("At every tactile period of the scripted grasp, on one thread. Contact input: sampling both pads'\n");
  std::printf("contact from the scene (the physics thread's share in the rig). Frame: image + features of both\n");
  std::printf("pads (the rig's worker). Medians / p90s, ms.\n\n");
  std::printf("| frames | count | triangles per pad | contact input, thread CPU | frame, thread CPU | frame, wall |\n");
  std::printf("|---|---|---|---|---|---|\n");
  printRow("object on a gel", probe.contact);
  printRow("no contact", probe.untouched);
  std::printf("\nFrame by stage (wall time, both pads), median ms:\n\n| stage | object on a gel | no contact |\n|---|---|---|\n");
  for (int k = 0; k < 6; ++k) {
    const auto med = [&](const FrameCosts& c) { return c.stage_ms[k].empty() ? 0.0 : quantile(c.stage_ms[k], 0.5); };
    std::printf("| %s | %.2f | %.2f |\n", kStageNames[k], med(probe.contact), med(probe.untouched));
  }
}
#else
void benchTactileScene(const std::string&) {
  std::printf("\n## Tactile frame cost\n\nThis build has no sensor emulators (configure with -DTWIN_WITH_SENSORS=ON).\n");
}
#endif

}  // namespace twin
