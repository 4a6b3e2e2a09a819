#pragma once
// Headless OpenGL ES context through EGL: no window system, no DISPLAY, no pbuffer. Rendering goes
// to framebuffer objects (see mesh_renderer.h). On a machine with an NVIDIA driver the EGL device
// platform is tried first (the GPU renders); everywhere else Mesa's surfaceless platform is used
// (llvmpipe renders on the CPU). See docs/sensors.md and ../shared/reference/sensors.md.
#include <memory>
#include <stdexcept>
#include <string>

namespace twin::sensors {

/// EGL or GL could not give us a context; the message says what is missing and how to fix it.
class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EglContextOptions {
  /// Which EGL platform to use: "auto" (device platform when an NVIDIA EGL device is present, else
  /// Mesa surfaceless), "device" or "surfaceless" (either one only, error if it fails). "device"
  /// takes an NVIDIA device if there is one, else the first device listed: on a machine without a
  /// GPU, Mesa's software device (llvmpipe, as surfaceless), which is how CI runs this path. The
  /// environment variable TWIN_EGL_PLATFORM overrides this, so a run can be forced onto llvmpipe.
  std::string platform = "auto";
  /// Keep freed heap memory instead of trimming it (mallopt M_TRIM_THRESHOLD, process-wide): llvmpipe
  /// frees and re-faults its per-frame buffers, which costs up to ~10 ms a frame at glibc's default;
  /// and serve image-sized buffers from the heap (M_MMAP_THRESHOLD 32 MiB), not fresh mappings.
  bool malloc_trim_fix = true;
};

class EglContext {
 public:
  /// Creates a GLES 3.x context (3.2 preferred) and makes it current on the calling thread.
  /// Throws EglError with a message that names the failing step.
  static std::shared_ptr<EglContext> create(const EglContextOptions& options = {});
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes this context current on the calling thread (cheap when it already is). A context may
  /// be current on only one thread at a time: the renderers using it must share that thread.
  void makeCurrent();

  const std::string& platform() const { return platform_; }   ///< "device" or "surfaceless"
  const std::string& glRenderer() const { return renderer_; } ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& glVersion() const { return version_; }   ///< GL_VERSION
  /// Space-separated GL extensions, for feature checks (e.g. EXT_color_buffer_float).
  bool hasGlExtension(const std::string& name) const;
  /// True when rendering runs in software (llvmpipe/softpipe/swrast): costs scale with pixels on the CPU.
  bool isSoftware() const;
  /// Why the device platform was not used, when "auto" fell back to surfaceless (empty otherwise).
  const std::string& fallbackReason() const { return fallback_reason_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_, renderer_, version_, gl_extensions_, fallback_reason_;
};

/// Applies mallopt(M_TRIM_THRESHOLD, 512 MiB) and mallopt(M_MMAP_THRESHOLD, 32 MiB) once per
/// process (unless GLIBC_TUNABLES already sets a trim threshold). Called by EglContext::create before eglInitialize; exposed for tools.
void applyMallocTrimFix();

}  // namespace twin::sensors
