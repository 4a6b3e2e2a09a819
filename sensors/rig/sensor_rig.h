#pragma once
// The emulated sensors attached to a grasp scene: each samples the physics state when its period
// is due (tick step 1 of docs/physics.md), pushes the stamped measurement into its delay line, and
// delivered messages (capture + latency <= now) go to a sink: the controller's inbox, or a dump.
// The images are made off the physics thread, during their sensor's latency: the GelSight images
// on one worker, the camera frame (render, readback, D435i model) on another that owns the camera
// and its EGL context. Each worker runs its jobs in order, so every image is bit-identical to an
// inline run; the rig waits for a frame only when it is due for delivery.
#include <deque>
#include <memory>
#include <optional>

#include "core/messages.h"
#include "core/rng.h"
#include "sensors/d435i_model.h"
#include "sensors/delay_line.h"
#include "sensors/ft_sensor_model.h"
#include "sensors/gelsight_model.h"
#include "sensors/gripper_status.h"
#include "sensors/rgbd_camera.h"
#include "sensors/ordered_worker.h"
#include "sensors/rig/pad_contact_input.h"
#include "sensors/rig/scene_render.h"
#include "sensors/rig/scene_wrench.h"
#include "sensors/sensor_timing.h"
#include "sim/episode.h"

namespace twin {

/// Receives messages at their delivery time.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  virtual void onWrench(const WrenchMsg& msg, TimeUs delivered_us) = 0;
  virtual void onTactile(const TactileMsg& msg, TimeUs delivered_us) = 0;
  virtual void onCameraFrame(const CameraFrameMsg& msg, TimeUs delivered_us) = 0;
};

/// A key light from above the table, front right, and a weaker fill from the left.
std::vector<sensors::Light> defaultSceneLights();

struct SensorRigSettings {
  SensorTiming timing;
  FtSensorParams ft;
  GelSightParams gelsight;
  sensors::CameraSettings camera;   ///< X_WC defaults to a view of the table from the robot's left
  bool camera_enabled = true;
  /// The scene's lights as the camera sees them (at most MeshRenderer::kMaxLights), world frame.
  std::vector<sensors::Light> lights = defaultSceneLights();
  /// How the object looks to the camera (sensors.object_appearance).
  SceneRender::Appearance object_appearance;
  /// The gripper status's resolutions (sensors.gripper); its rate and latency are in timing.
  GripperStatusSettings gripper;
};

/// The default camera pose: about 0.43 m from the default object, looking down at it from the front left.
Eigen::Isometry3d defaultCameraPose();

class SensorRig : public StepListener {
 public:
  SensorRig(const SensorRigSettings& settings, std::uint64_t seed, MessageSink& sink);
  ~SensorRig() override;
  void start(const GraspScene& scene) override;
  void afterStep(const GraspScene& scene, TimeUs now_us) override;
  void finish(const GraspScene& scene) override;
  /// GL_RENDERER and the EGL platform, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) on the EGL surfaceless platform".
  const std::string& rendererName() const { return renderer_name_; }

 private:
  void deliver(TimeUs now_us);
  /// Hands the scene as it is now to the camera worker.
  void submitCameraFrame(const GraspScene& scene, TimeUs now_us);
  /// Move finished frames that are due (or all of them) into their delay line, in order.
  void collectTactile(TimeUs now_us, bool all);
  void collectCamera(TimeUs now_us, bool all);
  SensorRigSettings settings_;
  MessageSink& sink_;
  Rng camera_rng_;
  FtSensorModel ft_;
  std::unique_ptr<GelSightModel> pads_[2];
  std::unique_ptr<sensors::RgbdCamera> camera_;
  std::unique_ptr<SceneWrench> wrench_;
  std::unique_ptr<PadContactInput> pad_inputs_[2];
  std::unique_ptr<SceneRender> render_;
  DelayLine<WrenchMsg> ft_line_;
  DelayLine<TactileMsg> tactile_line_;
  DelayLine<CameraFrameMsg> camera_line_;
  std::string renderer_name_;
  // Tactile frames sampled and handed to the worker, oldest first.
  struct PendingTactile {
    TimeUs capture_us = 0;
    TactileContactInput input[2];
    TactileMsg msg[2];
    OrderedWorker::Ticket ticket = 0;
  };
  std::deque<PendingTactile> pending_tactile_;
  struct PendingCamera {
    TimeUs capture_us = 0;
    CameraFrameMsg msg;
    OrderedWorker::Ticket ticket = 0;
  };
  std::deque<PendingCamera> pending_camera_;
  // Last: destroyed (joined) first, while what their jobs use still exists. The camera worker
  // creates, uses and destroys camera_: an EGL context is current on one thread only.
  OrderedWorker camera_worker_;
  OrderedWorker worker_;
};

}  // namespace twin
