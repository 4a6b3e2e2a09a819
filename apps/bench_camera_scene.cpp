#include "apps/bench_camera_scene.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <vector>

#include "apps/bench_clock.h"
#include "sim/episode.h"
#include "sim/scenario.h"

#ifdef TWIN_HAVE_SENSORS
#include "sensors/egl_context.h"
#include "sensors/gl_floor.h"
#include "sensors/rgbd_camera.h"
#include "sensors/rig/scene_render.h"
#include "sensors/rig/sensor_rig_config.h"
#include "sim/grasp_scene.h"
#endif

namespace twin {

#ifdef TWIN_HAVE_SENSORS
namespace {

/// Captures a camera frame synchronously at each camera period. Physics is paused meanwhile (same
/// thread), so the process CPU time spent in a capture is the camera's: calling thread plus
/// llvmpipe's rasteriser threads.
class CameraCostProbe : public StepListener {
 public:
  explicit CameraCostProbe(const SensorRigSettings& settings)
      : timing_(settings.timing), lights_(settings.lights), object_(settings.object_appearance),
        camera_(settings.camera), rng_(Rng(1).substream("camera")) {
    camera_.setPose(settings.camera.X_WC);
  }
  void start(const GraspScene& scene) override { render_ = std::make_unique<SceneRender>(scene, lights_, object_); }
  void afterStep(const GraspScene& scene, TimeUs now_us) override {
    if (!isDue(now_us, timing_.camera_period_us, timing_.camera_phase_us)) return;
    const sensors::RenderScene& rs = render_->update(scene);
    const double w0 = wallMs(), c0 = processCpuMs();
    camera_.capture(rs, now_us, rng_, msg_);
    wall_ms.push_back(wallMs() - w0);
    cpu_ms.push_back(processCpuMs() - c0);
    const sensors::CaptureTimings& t = camera_.lastTimings();
    submit_ms.push_back(t.submit_ms);
    readback_ms.push_back(t.readback_ms);
    model_ms.push_back(t.model_ms);
    triangles = camera_.renderer().lastTimings().triangles;
  }
  void finish(const GraspScene&) override {}
  std::string renderer() const { return camera_.rendererAndPlatform(); }

  std::vector<double> wall_ms, cpu_ms, submit_ms, readback_ms, model_ms;
  std::size_t triangles = 0;

 private:
  SensorTiming timing_;
  std::vector<sensors::Light> lights_;
  SceneRender::Appearance object_;
  sensors::RgbdCamera camera_;
  Rng rng_;
  std::unique_ptr<SceneRender> render_;
  CameraFrameMsg msg_;
};

}  // namespace

void benchCameraScene(const std::string& scenario_path) {
  const Scenario s = loadScenario(scenario_path);
  const SensorRigSettings settings = sensorRigSettingsFor(s);
  if (!settings.camera_enabled) {
    std::printf("\n## Camera frame cost\n\nThe scenario's camera is disabled (sensors: camera_enabled: false).\n");
    return;
  }
  CameraCostProbe probe(settings);
  std::ostringstream trace;
  runScriptedEpisode(s, trace, nullptr, &probe);
  if (probe.wall_ms.size() < 2) {
    std::printf("\n## Camera frame cost\n\nFewer than two frames were captured.\n");
    return;
  }
  // The first frame carries EGL start-up and shader compilation: reported apart.
  const double first = probe.wall_ms.front();
  probe.wall_ms.erase(probe.wall_ms.begin());
  for (auto* v : {&probe.cpu_ms, &probe.submit_ms, &probe.readback_ms, &probe.model_ms}) v->erase(v->begin());
  const CameraIntrinsics& K = settings.camera.intrinsics;
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf("\n## Camera frame on the scenario's own scene (%s; %dx%d; %zu triangles; %s, LP_NUM_THREADS=%s)\n\n",
              s.name.c_str(), K.width_px, K.height_px, probe.triangles, probe.renderer().c_str(), lp ? lp : "unset");
  std::printf("Synchronous capture (render + readback + D435i model) at every camera period of the scripted grasp;\n");
  std::printf("%zu frames after the first (%.0f ms, with EGL start-up and shader compilation).\n\n", probe.wall_ms.size(), first);
  std::printf("| per frame | median ms | p90 ms |\n|---|---|---|\n");
  std::printf("| wall time | %.2f | %.2f |\n", quantile(probe.wall_ms, 0.5), quantile(probe.wall_ms, 0.9));
  std::printf("| - submit: uploads + draw calls | %.2f | %.2f |\n", quantile(probe.submit_ms, 0.5), quantile(probe.submit_ms, 0.9));
  std::printf("| - wait for rasterisation + readback | %.2f | %.2f |\n", quantile(probe.readback_ms, 0.5),
              quantile(probe.readback_ms, 0.9));
  std::printf("| - D435i model (depth + RGB) | %.2f | %.2f |\n", quantile(probe.model_ms, 0.5), quantile(probe.model_ms, 0.9));
  // The camera goal (<= 4 ms) is stated for render + readback alone: each frame's sum, so
  // that its median is a frame's, not a sum of two medians.
  std::vector<double> render_ms(probe.submit_ms.size());
  for (std::size_t i = 0; i < render_ms.size(); ++i) render_ms[i] = probe.submit_ms[i] + probe.readback_ms[i];
  std::printf("| render + readback (submit + wait) | %.2f | %.2f |\n", quantile(render_ms, 0.5), quantile(render_ms, 0.9));
  std::printf("| process CPU time (all threads) | %.2f | %.2f |\n", quantile(probe.cpu_ms, 0.5), quantile(probe.cpu_ms, 0.9));
  // The driver's floor in the same minutes, on a context of its own: on a shared machine both
  // figures move with the load, their ratio less.
  auto floor_context = sensors::EglContext::create();
  const double floor_ms = sensors::glFloorFrameMs(3, K.width_px, K.height_px, 6000, 100);
  std::printf("\nThe driver's floor, measured right after on the same thread (three targets of this size filled with\n");
  std::printf("a constant by 6000 triangles and read back, median of 100 frames; twin_bench_gl_floor):\n\n");
  std::printf("| floor ms | render + readback / floor |\n|---|---|\n| %.2f | %.2f |\n", floor_ms,
              quantile(render_ms, 0.5) / floor_ms);
}
#else
void benchCameraScene(const std::string&) {
  std::printf("\n## Camera frame cost\n\nThis build has no sensor emulators (configure with -DTWIN_WITH_SENSORS=ON).\n");
}
#endif

}  // namespace twin
