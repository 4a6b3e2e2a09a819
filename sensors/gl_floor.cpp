#include "sensors/gl_floor.h"

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "sensors/egl_context.h"
#include "sensors/gl_shader.h"

namespace twin::sensors {
namespace {

double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

double glFloorFrameMs(int targets, int width, int height, int triangles, int frames) {
  TWIN_DEMAND(targets >= 1 && targets <= 3, "GL floor: targets must be 1, 2 or 3");
  TWIN_DEMAND(width >= 1 && width <= 8192 && height >= 1 && height <= 8192, "GL floor: image size out of range");
  TWIN_DEMAND(triangles >= 2 && frames >= 1, "GL floor: needs at least 2 triangles and 1 frame");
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
  const GLuint shaders[2] = {compileShaderOrThrow(GL_VERTEX_SHADER, vs, "GL floor"),
                             compileShaderOrThrow(GL_FRAGMENT_SHADER, fs, "GL floor")};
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
  const int centre_red = colour[centre];
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(prog);
  glDeleteRenderbuffers(4, rbs);
  glDeleteFramebuffers(1, &fbo);
  if (err != GL_NO_ERROR || centre_red < 127 || centre_red > 128)
    throw EglError("GL floor: GL error " + glEnumHex(err) + " or nothing drawn (centre red " +
                   std::to_string(centre_red) + ", expected 127 or 128)");
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

}  // namespace twin::sensors
