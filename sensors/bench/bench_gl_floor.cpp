// The least a camera frame can cost on this GL driver: clear, fill the whole image with a grid of
// triangles whose fragment shader writes constants, and read the targets back, for 1, 2 and 3 of
// the camera's targets (RGBA8 colour, R32F linear depth, RGBA8 material; see mesh_renderer.h).
// No lighting, no sensor model: what is left is the driver's per-pixel floor, against which the
// camera's frame cost (twin_bench_camera, `twin bench --camera`) can be judged.
//
//   twin_bench_gl_floor [--frames N] [--width 640 --height 480] [--triangles 6000]
//
// Run it as LP_NUM_THREADS=1 taskset -c 1 ... for llvmpipe on one core.
#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sensors/bench/bench_args.h"
#include "sensors/egl_context.h"

using namespace twin::sensors;

namespace {

double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

GLuint compile(GLenum type, const std::string& src) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {0};
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    std::fprintf(stderr, "twin_bench_gl_floor: shader compile failed: %s\n", log);
    std::exit(1);
  }
  return s;
}

// Median frame time (ms) with the first `targets` of the camera's three colour targets.
double floorMs(int targets, int width, int height, int triangles, int frames) {
  GLuint fbo = 0, rbs[4] = {0, 0, 0, 0};
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(4, rbs);
  const GLenum formats[3] = {GL_RGBA8, GL_R32F, GL_RGBA8};
  const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  for (int i = 0; i < targets; ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, rbs[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, rbs[i]);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, rbs[3]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbs[3]);
  glDrawBuffers(targets, attachments);

  std::string fs = "#version 300 es\nprecision highp float;\nlayout(location = 0) out vec4 o0;\n";
  if (targets > 1) fs += "layout(location = 1) out float o1;\n";
  if (targets > 2) fs += "layout(location = 2) out vec4 o2;\n";
  fs += "void main() { o0 = vec4(0.5, 0.2, 0.1, 1.0);";
  if (targets > 1) fs += " o1 = 0.7;";
  if (targets > 2) fs += " o2 = vec4(0.1, 0.2, 0.3, 0.4);";
  fs += " }\n";
  const std::string vs = "#version 300 es\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n";
  GLuint prog = glCreateProgram();
  const GLuint shaders[2] = {compile(GL_VERTEX_SHADER, vs), compile(GL_FRAGMENT_SHADER, fs)};
  for (GLuint sh : shaders) glAttachShader(prog, sh);
  glLinkProgram(prog);
  for (GLuint sh : shaders) glDeleteShader(sh);
  glUseProgram(prog);

  // A grid of n x n quads over the whole image, so that per-triangle costs count as in a scene.
  int n = 1;
  while (2 * n * n < triangles) ++n;
  std::vector<float> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float x0 = -1.f + 2.f * i / n, x1 = -1.f + 2.f * (i + 1) / n;
      const float y0 = -1.f + 2.f * j / n, y1 = -1.f + 2.f * (j + 1) / n;
      const float quad[18] = {x0, y0, 0.5f, x1, y0, 0.5f, x1, y1, 0.5f, x0, y0, 0.5f, x1, y1, 0.5f, x0, y1, 0.5f};
      v.insert(v.end(), quad, quad + 18);
    }
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glViewport(0, 0, width, height);  // surfaceless: there is no default surface to size it
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);

  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  std::vector<std::uint8_t> colour(4 * pixels), material(4 * pixels);
  std::vector<float> depth(pixels);
  std::vector<double> ms;
  for (int f = 0; f < frames + 5; ++f) {  // the first 5 warm the JIT and the allocator
    const double t0 = nowMs();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 3));
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, colour.data());
    if (targets > 1) {
      glReadBuffer(GL_COLOR_ATTACHMENT1);
      glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, depth.data());
    }
    if (targets > 2) {
      glReadBuffer(GL_COLOR_ATTACHMENT2);
      glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, material.data());
    }
    if (f >= 5) ms.push_back(nowMs() - t0);
  }
  const GLenum err = glGetError();
  // The centre pixel proves the triangles were drawn (a silent no-op would time nothing): red 0.5
  // is 127 or 128, as the driver rounds.
  const std::size_t centre = 4 * (static_cast<std::size_t>(height / 2) * width + width / 2);
  if (err != GL_NO_ERROR || colour[centre] < 127 || colour[centre] > 128) {
    std::fprintf(stderr, "twin_bench_gl_floor: GL error 0x%x or nothing drawn (centre red %d, expected 127 or 128)\n",
                 err, colour[centre]);
    std::exit(1);
  }
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(prog);
  glDeleteRenderbuffers(4, rbs);
  glDeleteFramebuffers(1, &fbo);
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

namespace {

constexpr const char* kUsage =
    "usage: twin_bench_gl_floor [--frames N] [--width W --height H] [--triangles T]\n"
    "  --frames N     timed frames per target count, a whole number in 1 .. 1000000 (default 200)\n"
    "  --width W      image width, a whole number in 1 .. 8192 (default 640)\n"
    "  --height H     image height, a whole number in 1 .. 8192 (default 480)\n"
    "  --triangles T  triangles over the image, a whole number in 2 .. 10000000 (default 6000)\n"
    "  -h, --help     this help\n"
    "llvmpipe's rasteriser threads come from the environment: LP_NUM_THREADS=1 taskset -c 1 ...\n";

[[noreturn]] void usageError(const std::string& message) {
  std::fprintf(stderr, "twin_bench_gl_floor: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 200, width = 640, height = 480, triangles = 6000;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // A whole number in [lo, hi] or a usage error that says so.
    auto value = [&](long lo, long hi) {
      if (i + 1 >= argc) usageError(a + " needs a value");
      const std::string v = argv[++i];
      long x = 0;
      if (!twin::bench::parseWholeNumber(v, lo, hi, x))
        usageError(a + ": expected a whole number in " + std::to_string(lo) + " .. " + std::to_string(hi) + ", got '" + v + "'");
      return static_cast<int>(x);
    };
    if (a == "--frames") frames = value(1, 1000000);
    else if (a == "--width") width = value(1, 8192);
    else if (a == "--height") height = value(1, 8192);
    else if (a == "--triangles") triangles = value(2, 10000000);
    else if (a == "--threads")
      usageError("unknown argument '--threads' (this benchmark takes llvmpipe's threads from LP_NUM_THREADS in the "
                 "environment)");
    else usageError("unknown argument '" + a + "'");
  }
  try {
    auto ctx = EglContext::create();
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::printf("renderer=\"%s\"  platform=%s  LP_NUM_THREADS=%s  %dx%d  %d frames\n", ctx->glRenderer().c_str(),
                ctx->platform().c_str(), lp ? lp : "(unset)", width, height, frames);
    const char* names[3] = {"colour", "colour + linear depth", "colour + linear depth + material"};
    for (int targets = 1; targets <= 3; ++targets)
      std::printf("  constant shader, full frame, %-33s median %6.2f ms (clear + draw + readback)\n", names[targets - 1],
                  floorMs(targets, width, height, triangles, frames));
  } catch (const EglError& e) {
    std::fprintf(stderr, "twin_bench_gl_floor: %s\n", e.what());
    return 1;
  }
  return 0;
}
