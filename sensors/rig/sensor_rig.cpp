#include "sensors/rig/sensor_rig.h"

#include "sensors/mesh_renderer.h"
#include "sim/grasp_scene.h"

namespace twin {

Eigen::Isometry3d defaultCameraPose() {
  return sensors::lookAt(Eigen::Vector3d(-0.62, 0.18, 0.30), Eigen::Vector3d(-0.45, -0.13, 0.06));
}

std::vector<sensors::Light> defaultSceneLights() {
  sensors::Light key;
  key.vector_W = Eigen::Vector3d(0.3, 0.4, -1.0);
  key.intensity = 0.9f;
  sensors::Light fill;
  fill.vector_W = Eigen::Vector3d(-0.5, -0.2, -0.6);
  fill.intensity = 0.3f;
  return {key, fill};
}

SensorRig::SensorRig(const SensorRigSettings& settings, std::uint64_t seed, MessageSink& sink)
    : settings_(settings),
      sink_(sink),
      camera_rng_(Rng(seed).substream("camera")),
      ft_(settings.ft, Rng(seed).substream("ft")),
      ft_line_(settings.timing.ft_latency_us),
      tactile_line_(settings.timing.tactile_latency_us),
      camera_line_(settings.timing.camera_latency_us) {
  for (int f = 0; f < 2; ++f)
    pads_[f] = std::make_unique<GelSightModel>(settings.gelsight, Rng(seed).substream(f == 0 ? "tactile_left" : "tactile_right"), f);
  if (settings.camera_enabled) {
    camera_worker_.wait(camera_worker_.submit([this] {
      camera_ = std::make_unique<sensors::RgbdCamera>(settings_.camera);
      renderer_name_ = camera_->rendererAndPlatform();
    }));
  }
}

SensorRig::~SensorRig() {
  if (!camera_) return;
  try {
    camera_worker_.waitAll();  // frames still in flight use camera_
  } catch (...) {
    // The frame's error was the episode's to report; the camera must still go.
  }
  try {
    camera_worker_.wait(camera_worker_.submit([this] { camera_.reset(); }));
  } catch (...) {
    // Releasing the GL objects failed: nothing more can be done in a destructor.
  }
}

void SensorRig::start(const GraspScene& scene) {
  wrench_ = std::make_unique<SceneWrench>(scene);
  for (int f = 0; f < 2; ++f) pad_inputs_[f] = std::make_unique<PadContactInput>(scene, f);
  if (camera_) render_ = std::make_unique<SceneRender>(scene, settings_.lights, settings_.object_appearance);
}

void SensorRig::afterStep(const GraspScene& scene, TimeUs now_us) {
  const SensorTiming& t = settings_.timing;
  // The inertial part of the wrench needs every step's pose, so the wrench is tracked each step
  // and sampled when the F/T period is due.
  const FlangeWrench w = wrench_->measure(scene, now_us);
  if (isDue(now_us, t.ft_period_us, t.ft_phase_us)) ft_line_.push(ft_.sample(now_us, w.force_S_N, w.torque_S_Nm), now_us);
  if (isDue(now_us, t.tactile_period_us, t.tactile_phase_us)) {
    // The contact is sampled now; the GelSight images are made on the worker meanwhile.
    pending_tactile_.emplace_back();
    PendingTactile* p = &pending_tactile_.back();  // deque elements keep their address
    p->capture_us = now_us;
    for (int f = 0; f < 2; ++f) p->input[f] = pad_inputs_[f]->build(scene);
    p->ticket = worker_.submit([this, p] {
      for (int f = 0; f < 2; ++f) p->msg[f] = pads_[f]->sense(p->capture_us, p->input[f]);
    });
  }
  collectTactile(now_us, false);
  if (camera_ && isDue(now_us, t.camera_period_us, t.camera_phase_us)) submitCameraFrame(scene, now_us);
  collectCamera(now_us, false);
  deliver(now_us);
}

void SensorRig::submitCameraFrame(const GraspScene& scene, TimeUs now_us) {
  // The job gets its own copy of the scene as it is now: physics moves on while it renders.
  auto snapshot = std::make_shared<const sensors::RenderScene>(render_->update(scene));
  pending_camera_.emplace_back();
  PendingCamera* p = &pending_camera_.back();  // deque elements keep their address
  p->capture_us = now_us;
  p->ticket = camera_worker_.submit([this, p, snapshot] { camera_->capture(*snapshot, p->capture_us, camera_rng_, p->msg); });
}

void SensorRig::collectTactile(TimeUs now_us, bool all) {
  const TimeUs latency = settings_.timing.tactile_latency_us;
  while (!pending_tactile_.empty() && (all || now_us >= pending_tactile_.front().capture_us + latency)) {
    PendingTactile& p = pending_tactile_.front();
    worker_.wait(p.ticket);
    for (int f = 0; f < 2; ++f) tactile_line_.push(std::move(p.msg[f]), p.capture_us);
    pending_tactile_.pop_front();
  }
}

void SensorRig::collectCamera(TimeUs now_us, bool all) {
  const TimeUs latency = settings_.timing.camera_latency_us;
  while (!pending_camera_.empty() && (all || now_us >= pending_camera_.front().capture_us + latency)) {
    PendingCamera& p = pending_camera_.front();
    camera_worker_.wait(p.ticket);
    camera_line_.push(std::move(p.msg), p.capture_us);
    pending_camera_.pop_front();
  }
}

void SensorRig::deliver(TimeUs now_us) {
  ft_line_.popDue(now_us, [&](WrenchMsg&& m, TimeUs) { sink_.onWrench(m, now_us); });
  tactile_line_.popDue(now_us, [&](TactileMsg&& m, TimeUs) { sink_.onTactile(m, now_us); });
  camera_line_.popDue(now_us, [&](CameraFrameMsg&& m, TimeUs) { sink_.onCameraFrame(m, now_us); });
}

void SensorRig::finish(const GraspScene&) {
  // Measurements whose delivery time lies past the episode's end.
  collectTactile(0, true);
  collectCamera(0, true);
}

}  // namespace twin
