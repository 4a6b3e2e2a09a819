#include "sensors/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

namespace twin::sensors {
namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: {
      std::ostringstream s;
      s << "EGL error 0x" << std::hex << e;
      return s.str();
    }
  }
}

bool hasToken(const char* list, const char* token) {
  if (!list) return false;
  const std::size_t n = std::strlen(token);
  for (const char* p = list; (p = std::strstr(p, token)) != nullptr; p += n) {
    const bool start_ok = (p == list || p[-1] == ' ');
    const bool end_ok = (p[n] == ' ' || p[n] == '\0');
    if (start_ok && end_ok) return true;
  }
  return false;
}

// eglTerminate tears a display down for every context in the process, and EGL hands out the same
// display handle to every caller asking with the same arguments: count users per display so that
// destroying the camera's context does not kill, say, the tactile renderer's.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

struct Candidate {
  std::string platform;
  EGLDisplay display = EGL_NO_DISPLAY;
};

// An EGL device's display: an NVIDIA device if the driver exposes one (EGL_NV_device_cuda marks
// NVIDIA's devices), else, unless `nvidia_only`, the first device listed. "auto" asks for NVIDIA
// only: Mesa's software device (EGL_MESA_device_software) is the same llvmpipe as the surfaceless
// platform, not worth choosing over it. An explicit "device" takes it, so that the device
// platform's code path runs, and is tested, on a machine without a GPU.
EGLDisplay deviceDisplay(const char* client_ext, bool nvidia_only, std::string& why_not) {
  if (!hasToken(client_ext, "EGL_EXT_platform_device") ||
      !(hasToken(client_ext, "EGL_EXT_device_enumeration") || hasToken(client_ext, "EGL_EXT_device_base"))) {
    why_not = "EGL client lacks EGL_EXT_platform_device/EGL_EXT_device_enumeration";
    return EGL_NO_DISPLAY;
  }
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!queryDevices || !queryDeviceString || !getPlatformDisplay) {
    why_not = "eglQueryDevicesEXT/eglGetPlatformDisplayEXT not resolvable";
    return EGL_NO_DISPLAY;
  }
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) {
    why_not = "no EGL devices enumerated";
    return EGL_NO_DISPLAY;
  }
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  queryDevices(count, devices.data(), &count);
  for (const bool want_nvidia : {true, false}) {
    if (!want_nvidia && nvidia_only) break;
    for (EGLint i = 0; i < count; ++i) {
      const EGLDeviceEXT device = devices[static_cast<std::size_t>(i)];
      if (want_nvidia && !hasToken(queryDeviceString(device, EGL_EXTENSIONS), "EGL_NV_device_cuda")) continue;
      EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      if (d != EGL_NO_DISPLAY) return d;
    }
  }
  why_not = std::to_string(count) + " EGL device(s), " +
            (nvidia_only ? "none of them NVIDIA (EGL_NV_device_cuda)" : "none of them gave a display");
  return EGL_NO_DISPLAY;
}

EGLDisplay surfacelessDisplay(const char* client_ext, std::string& why_not) {
  if (!hasToken(client_ext, "EGL_MESA_platform_surfaceless")) {
    why_not = "EGL client lacks EGL_MESA_platform_surfaceless";
    return EGL_NO_DISPLAY;
  }
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) {
    why_not = "eglGetPlatformDisplayEXT not resolvable";
    return EGL_NO_DISPLAY;
  }
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) why_not = "eglGetPlatformDisplayEXT(SURFACELESS_MESA) failed: " + eglErrorName(eglGetError());
  return d;
}

const char* glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

void applyMallocTrimFix() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "trim_threshold")) return;  // the user chose already
    // 512 MiB: larger than anything llvmpipe frees per frame at camera resolutions, so freed
    // tiles and scene bins stay mapped and are reused instead of being returned and re-faulted.
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    // Setting the trim threshold turns off glibc's adaptive mmap threshold, which would otherwise
    // have learned to serve the sensors' per-frame image buffers (0.2-1 MB each) from the heap.
    // Left at 128 KiB, every camera and tactile frame mmaps, page-faults and unmaps its buffers:
    // perf put that at 3.5 % of the default grasp's samples. 32 MiB is the adaptive ceiling.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
  });
}

std::shared_ptr<EglContext> EglContext::create(const EglContextOptions& options) {
  std::string platform = options.platform;
  if (const char* env = std::getenv("TWIN_EGL_PLATFORM"); env && *env) platform = env;
  if (platform != "auto" && platform != "device" && platform != "surfaceless")
    throw EglError("EGL platform '" + platform + "' unknown: expected auto, device or surfaceless "
                   "(from EglContextOptions::platform or TWIN_EGL_PLATFORM)");

  if (options.malloc_trim_fix) applyMallocTrimFix();

  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_ext)
    throw EglError("no EGL display: EGL client extensions unavailable (" + eglErrorName(eglGetError()) +
                   "); install libegl1 and a vendor library: libegl-mesa0 for software rendering, "
                   "or the NVIDIA driver's EGL for the GPU");

  std::unique_ptr<EglContext> ctx(new EglContext());
  std::vector<std::string> tried;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;

  auto tryInit = [&](EGLDisplay d, const std::string& name) -> bool {
    if (d == EGL_NO_DISPLAY) return false;
    if (!eglInitialize(d, &major, &minor)) {
      tried.push_back(name + ": eglInitialize failed (" + eglErrorName(eglGetError()) + ")");
      return false;
    }
    display = d;
    ctx->platform_ = name;
    return true;
  };

  if (platform == "auto" || platform == "device") {
    std::string why;
    EGLDisplay d = deviceDisplay(client_ext, platform == "auto", why);
    if (d == EGL_NO_DISPLAY) tried.push_back("device: " + why);
    tryInit(d, "device");
  }
  if (display == EGL_NO_DISPLAY && (platform == "auto" || platform == "surfaceless")) {
    std::string why;
    EGLDisplay d = surfacelessDisplay(client_ext, why);
    if (d == EGL_NO_DISPLAY) tried.push_back("surfaceless: " + why);
    tryInit(d, "surfaceless");
  }
  if (display == EGL_NO_DISPLAY) {
    std::string msg = "no EGL display: install libegl-mesa0 (Mesa's EGL with the surfaceless platform, "
                      "software rendering by llvmpipe) and libgl1-mesa-dri; tried ";
    for (std::size_t i = 0; i < tried.size(); ++i) msg += (i ? "; " : "") + tried[i];
    msg += ". EGL client extensions: ";
    msg += client_ext;
    throw EglError(msg);
  }
  if (platform == "auto" && ctx->platform_ == "surfaceless" && !tried.empty()) ctx->fallback_reason_ = tried.front();
  ctx->display_ = display;
  {
    std::lock_guard<std::mutex> lock(g_display_mutex);
    ++g_display_users[display];
  }

  const char* dpy_ext = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasToken(dpy_ext, "EGL_KHR_surfaceless_context"))
    throw EglError("EGL display (" + ctx->platform_ + ") lacks EGL_KHR_surfaceless_context: cannot make a "
                   "context current without a surface");
  if (!eglBindAPI(EGL_OPENGL_ES_API))
    throw EglError("eglBindAPI(EGL_OPENGL_ES_API) failed (" + eglErrorName(eglGetError()) + "): install libgles2 / libgles-dev");

  // A config is only needed to create the context; nothing is ever drawn to an EGL surface.
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
  if (!eglChooseConfig(display, config_attribs, &config, 1, &num_configs) || num_configs < 1) {
    if (hasToken(dpy_ext, "EGL_KHR_no_config_context")) {
      config = EGL_NO_CONFIG_KHR;
    } else {
      throw EglError("EGL (" + ctx->platform_ + "): no config renders OpenGL ES 3 (" + eglErrorName(eglGetError()) + ")");
    }
  }
  EGLContext context = EGL_NO_CONTEXT;
  for (EGLint minor_version : {2, 1, 0}) {
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, minor_version, EGL_NONE};
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, ctx_attribs);
    if (context != EGL_NO_CONTEXT) break;
  }
  if (context == EGL_NO_CONTEXT)
    throw EglError("EGL (" + ctx->platform_ + "): cannot create an OpenGL ES 3.x context (" +
                   eglErrorName(eglGetError()) + ")");
  ctx->context_ = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    throw EglError("EGL (" + ctx->platform_ + "): eglMakeCurrent without surface failed (" +
                   eglErrorName(eglGetError()) + ")");

  ctx->renderer_ = glString(GL_RENDERER);
  ctx->version_ = glString(GL_VERSION);
  GLint n_ext = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n_ext);
  for (GLint i = 0; i < n_ext; ++i) {
    const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (e) ctx->gl_extensions_ += std::string(" ") + reinterpret_cast<const char*>(e);
  }
  ctx->gl_extensions_ += " ";
  return std::shared_ptr<EglContext>(ctx.release());
}

EglContext::~EglContext() {
  auto display = static_cast<EGLDisplay>(display_);
  if (display == EGL_NO_DISPLAY) return;
  if (context_) {
    if (eglGetCurrentContext() == static_cast<EGLContext>(context_))
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, static_cast<EGLContext>(context_));
  }
  std::lock_guard<std::mutex> lock(g_display_mutex);
  if (--g_display_users[display] == 0) {
    g_display_users.erase(display);
    eglTerminate(display);
  }
}

void EglContext::makeCurrent() {
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) return;
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_)))
    throw EglError("eglMakeCurrent failed (" + eglErrorName(eglGetError()) +
                   "): is the context current on another thread?");
}

bool EglContext::hasGlExtension(const std::string& name) const {
  return gl_extensions_.find(" " + name + " ") != std::string::npos;
}

bool EglContext::isSoftware() const {
  for (const char* s : {"llvmpipe", "softpipe", "swrast", "SwiftShader"})
    if (renderer_.find(s) != std::string::npos) return true;
  return false;
}

}  // namespace twin::sensors
