#pragma once
// The emulated RGB-D camera: renders the scene from its pose (MeshRenderer), applies the D435i-like
// sensor model and stamps a CameraFrameMsg. The message is what the controller may see (after the
// delay line); groundTruth() keeps the noise-free render for the evaluator and tests only.
#include <memory>

#include "core/messages.h"
#include "core/rng.h"
#include "core/time.h"
#include "sensors/d435i_model.h"
#include "sensors/egl_context.h"
#include "sensors/mesh_renderer.h"

namespace twin::sensors {

struct CaptureTimings {
  double submit_ms = 0;    ///< uploads + draw calls (calling thread)
  double readback_ms = 0;  ///< wait for rasterisation + read of the targets
  double model_ms = 0;     ///< depth + RGB sensor model on the CPU
};

class RgbdCamera {
 public:
  /// Creates its own EGL context when `context` is null (share one between renderers of a thread).
  explicit RgbdCamera(const CameraSettings& settings, std::shared_ptr<EglContext> context = nullptr);

  /// The pose used by the next capture (e.g. a wrist camera following the flange). Optical frame.
  void setPose(const Eigen::Isometry3d& X_WC) { X_WC_ = X_WC; }
  const Eigen::Isometry3d& pose() const { return X_WC_; }

  /// Renders `scene` now and returns the frame stamped with capture time t. Draws two numbers from
  /// `rng` (pass the camera's own substream, e.g. rng.substream("camera")).
  CameraFrameMsg capture(const RenderScene& scene, TimeUs t, Rng& rng);
  /// The same into an existing message, reusing its buffers.
  void capture(const RenderScene& scene, TimeUs t, Rng& rng, CameraFrameMsg& out);

  /// Split capture: begin renders the scene as it is at t (the scene may then change), finish
  /// waits for the images and applies the sensor model. Physics stepped in between overlaps with
  /// rasterisation, which the camera's ~18 ms latency leaves room for. capture() = begin + finish.
  void beginCapture(const RenderScene& scene, TimeUs t);
  void finishCapture(Rng& rng, CameraFrameMsg& out);
  CameraFrameMsg finishCapture(Rng& rng);
  bool capturePending() const { return pending_; }

  /// The noise-free render behind the last finished capture: ground truth, never for the controller.
  const RenderOutput& groundTruth() const { return render_; }
  const CaptureTimings& lastTimings() const { return timings_; }
  const CameraSettings& settings() const { return model_.settings(); }
  const D435iModel& model() const { return model_; }
  MeshRenderer& renderer() { return renderer_; }
  const std::string& rendererName() const { return context_->glRenderer(); }
  /// GL_RENDERER and the EGL platform, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) on the EGL surfaceless
  /// platform": llvmpipe runs under both surfaceless and device, so the renderer alone is ambiguous.
  std::string rendererAndPlatform() const {
    return context_->glRenderer() + " on the EGL " + context_->platform() + " platform";
  }

 private:
  std::shared_ptr<EglContext> context_;
  MeshRenderer renderer_;
  D435iModel model_;
  Eigen::Isometry3d X_WC_;
  RenderOutput render_;
  CaptureTimings timings_;
  TimeUs pending_t_ = 0;
  Eigen::Isometry3d pending_X_WC_ = Eigen::Isometry3d::Identity();
  bool pending_ = false;
};

}  // namespace twin::sensors
