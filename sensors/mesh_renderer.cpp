#include "sensors/mesh_renderer.h"

#include <GLES3/gl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/error.h"
#include "sensors/camera_shaders.h"
#include "sensors/gl_shader.h"

namespace twin::sensors {
namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void checkGl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw EglError("mesh renderer: GL error " + glEnumHex(e) + " in " + where);
}

float encodeSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

struct MeshRenderer::GpuMesh {
  GLuint vao = 0, vbo_pos = 0, vbo_nrm = 0, ibo = 0;
  std::size_t n_vertices = 0, n_indices = 0;
  bool has_normals = false;
  std::uint64_t last_frame = 0;
};

struct MeshRenderer::Program {
  GLuint id = 0;
  GLint X_CM, R_CM, P, albedo, specular, shininess, face_normals, mesh_code, light_vec, light_rgb, ambient_rgb,
      gain_rgb, glare;
  std::uint64_t frame_uniforms_set = 0;  // the frame whose camera, lights and imaging it holds
};

MeshRenderer::MeshRenderer(std::shared_ptr<EglContext> context, DepthReadFormat depth_read)
    : context_(std::move(context)), force_rgba_depth_read_(depth_read == DepthReadFormat::kRgbaFloat) {
  TWIN_DEMAND(context_ != nullptr, "MeshRenderer needs an EGL context");
  context_->makeCurrent();
  const bool es32 = context_->glVersion().find("OpenGL ES 3.2") != std::string::npos;
  if (!es32 && !context_->hasGlExtension("GL_EXT_color_buffer_float"))
    throw EglError("mesh renderer: " + context_->glRenderer() + " (" + context_->glVersion() +
                   ") cannot render to float targets (needs OpenGL ES 3.2 or GL_EXT_color_buffer_float) "
                   "for the linear depth image");
  // Compile one variant now, so that a driver that cannot build the shaders fails here, not in
  // the first frame; the others are compiled when a scene first needs them.
  program(ShadingVariant{0, 0, true});
  checkGl("program setup");
}

MeshRenderer::Program& MeshRenderer::program(const ShadingVariant& variant) {
  auto it = programs_.find(variant.key());
  if (it != programs_.end()) return *it->second;
  const std::string vs_source = cameraVertexShader(variant);
  GLuint vs = compileShaderOrThrow(GL_VERTEX_SHADER, vs_source, "mesh renderer");
  const std::string fs_source = cameraFragmentShader(variant);
  GLuint fs = compileShaderOrThrow(GL_FRAGMENT_SHADER, fs_source, "mesh renderer");
  auto p = std::make_unique<Program>();
  p->id = glCreateProgram();
  glAttachShader(p->id, vs);
  glAttachShader(p->id, fs);
  glLinkProgram(p->id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p->id, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(p->id, sizeof(log), nullptr, log);
    glDeleteProgram(p->id);
    throw EglError(std::string("mesh renderer: program link failed: ") + log);
  }
  // A uniform that a variant does not use has location -1, and setting it is a no-op.
  auto loc = [&](const char* name) { return glGetUniformLocation(p->id, name); };
  p->X_CM = loc("u_X_CM");
  p->R_CM = loc("u_R_CM");
  p->P = loc("u_P");
  p->albedo = loc("u_albedo");
  p->specular = loc("u_specular");
  p->shininess = loc("u_shininess");
  p->face_normals = loc("u_face_normals");
  p->mesh_code = loc("u_mesh_code");
  p->light_vec = loc("u_light_vec");
  p->light_rgb = loc("u_light_rgb");
  p->ambient_rgb = loc("u_ambient_rgb");
  p->gain_rgb = loc("u_gain_rgb");
  p->glare = loc("u_glare");
  return *programs_.emplace(variant.key(), std::move(p)).first->second;
}

MeshRenderer::~MeshRenderer() {
  // The context may be current elsewhere at destruction; skip GL calls rather than throw.
  try {
    context_->makeCurrent();
  } catch (...) {
    return;
  }
  if (pending_) glFinish();
  for (auto& [id, m] : meshes_) {
    glDeleteVertexArrays(1, &m->vao);
    GLuint bufs[3] = {m->vbo_pos, m->vbo_nrm, m->ibo};
    glDeleteBuffers(3, bufs);
  }
  GLuint rbs[4] = {rb_colour_, rb_depth_lin_, rb_material_, rb_zbuffer_};
  glDeleteRenderbuffers(4, rbs);
  glDeleteFramebuffers(1, &fbo_);
  for (auto& [key, p] : programs_) glDeleteProgram(p->id);
}

void MeshRenderer::ensureTargets(int width_px, int height_px) {
  if (width_px == width_px_ && height_px == height_px_ && fbo_) return;
  TWIN_DEMAND(width_px > 0 && height_px > 0 && width_px <= 8192 && height_px <= 8192,
              "image size " + std::to_string(width_px) + "x" + std::to_string(height_px) + " out of range");
  if (fbo_) {
    GLuint rbs[4] = {rb_colour_, rb_depth_lin_, rb_material_, rb_zbuffer_};
    glDeleteRenderbuffers(4, rbs);
    glDeleteFramebuffers(1, &fbo_);
  }
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  auto makeRb = [&](GLenum format, GLenum attachment) {
    GLuint rb = 0;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, width_px, height_px);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
    return rb;
  };
  rb_colour_ = makeRb(GL_RGBA8, GL_COLOR_ATTACHMENT0);
  rb_depth_lin_ = makeRb(GL_R32F, GL_COLOR_ATTACHMENT1);
  rb_material_ = makeRb(GL_RGBA8, GL_COLOR_ATTACHMENT2);
  rb_zbuffer_ = makeRb(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw EglError("mesh renderer: framebuffer (RGBA8 + R32F + RGBA8 + DEPTH32F) incomplete, status " +
                   glEnumHex(status) + " on " + context_->glRenderer());
  const GLenum draw_buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, draw_buffers);
  // GLES only guarantees RGBA/FLOAT reads of float targets; reading R32F as GL_RED (4x less data)
  // needs the implementation's blessing, which Mesa gives. Without it, read RGBA and keep red.
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  GLint fmt = 0, type = 0;
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &fmt);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE, &type);
  depth_as_rgba_ = force_rgba_depth_read_ || !(fmt == GL_RED && type == GL_FLOAT);
  glViewport(0, 0, width_px, height_px);
  width_px_ = width_px;
  height_px_ = height_px;
  checkGl("render targets");
}

MeshRenderer::GpuMesh& MeshRenderer::upload(const RenderMesh& mesh) {
  auto it = meshes_.find(mesh.id);
  const bool has_normals = !mesh.normals_M.empty();
  const bool exists = it != meshes_.end();
  GpuMesh* g = exists ? it->second.get() : nullptr;
  const bool same_shape = exists && g->n_vertices == mesh.positions_M.size() && g->n_indices == mesh.indices.size() &&
                          g->has_normals == has_normals;
  if (exists && same_shape && !mesh.dynamic) return *g;  // static and cached: nothing to send

  const std::size_t pos_bytes = mesh.positions_M.size() * sizeof(Eigen::Vector3f);
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f must be packed");
  if (exists && same_shape) {  // dynamic, same topology: overwrite in place
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo_pos);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(pos_bytes), mesh.positions_M.data());
    timings_.uploaded_bytes += pos_bytes;
    if (has_normals) {
      glBindBuffer(GL_ARRAY_BUFFER, g->vbo_nrm);
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(pos_bytes), mesh.normals_M.data());
      timings_.uploaded_bytes += pos_bytes;
    }
    return *g;
  }

  // New mesh or changed topology: validate once, then (re)create the buffers.
  if (mesh.indices.size() % 3 != 0)
    throw InvariantError("render mesh " + std::to_string(mesh.id) + ": index count " +
                         std::to_string(mesh.indices.size()) + " is not a multiple of 3");
  if (has_normals && mesh.normals_M.size() != mesh.positions_M.size())
    throw InvariantError("render mesh " + std::to_string(mesh.id) + ": " + std::to_string(mesh.normals_M.size()) +
                         " normals for " + std::to_string(mesh.positions_M.size()) + " vertices");
  for (std::uint32_t i : mesh.indices)
    if (i >= mesh.positions_M.size())
      throw InvariantError("render mesh " + std::to_string(mesh.id) + ": index " + std::to_string(i) +
                           " out of range (" + std::to_string(mesh.positions_M.size()) + " vertices)");
  if (!exists) {
    auto fresh = std::make_unique<GpuMesh>();
    glGenVertexArrays(1, &fresh->vao);
    GLuint bufs[3];
    glGenBuffers(3, bufs);
    fresh->vbo_pos = bufs[0];
    fresh->vbo_nrm = bufs[1];
    fresh->ibo = bufs[2];
    g = fresh.get();
    meshes_[mesh.id] = std::move(fresh);
  }
  const GLenum usage = mesh.dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW;
  glBindVertexArray(g->vao);
  glBindBuffer(GL_ARRAY_BUFFER, g->vbo_pos);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pos_bytes), mesh.positions_M.data(), usage);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  if (has_normals) {
    glBindBuffer(GL_ARRAY_BUFFER, g->vbo_nrm);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pos_bytes), mesh.normals_M.data(), usage);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  } else {
    glDisableVertexAttribArray(1);
    glVertexAttrib3f(1, 0.f, 0.f, 1.f);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  g->n_vertices = mesh.positions_M.size();
  g->n_indices = mesh.indices.size();
  g->has_normals = has_normals;
  timings_.uploaded_bytes += pos_bytes * (has_normals ? 2 : 1) + mesh.indices.size() * sizeof(std::uint32_t);
  return *g;
}

void MeshRenderer::submit(const RenderScene& scene, const RenderCamera& camera, const ImagingParams& imaging) {
  const double t0 = nowSeconds();
  context_->makeCurrent();
  if (pending_) glFinish();  // a frame nobody read back: drop it
  const CameraIntrinsics& K = camera.intrinsics;
  TWIN_DEMAND(K.fx > 0 && K.fy > 0, "camera intrinsics need fx, fy > 0");
  TWIN_DEMAND(camera.near_m > 0 && camera.far_m > camera.near_m, "camera needs 0 < near < far");
  TWIN_DEMAND(scene.lights.size() <= static_cast<std::size_t>(kMaxLights),
              "at most " + std::to_string(kMaxLights) + " lights, got " + std::to_string(scene.lights.size()));
  ensureTargets(K.width_px, K.height_px);
  ++frame_;
  timings_ = RenderTimings{};

  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_px_, height_px_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // The projection keeps the optical frame's handedness with image rows running up the
  // framebuffer, so a face whose outward normal points at the camera is clockwise in window space.
  glFrontFace(GL_CW);
  glCullFace(GL_BACK);
  bool culling = false;
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  const Eigen::Vector3f gain = imaging.gain_rgb * scene.exposure;
  const Eigen::Vector3f bg = scene.background.cwiseProduct(gain) * imaging.light_scale;
  const GLfloat bg_srgb[4] = {encodeSrgb(bg.x()), encodeSrgb(bg.y()), encodeSrgb(bg.z()), 1.0f};
  const GLfloat zero4[4] = {0, 0, 0, 0};
  const GLfloat one = 1.0f;
  glClearBufferfv(GL_COLOR, 0, bg_srgb);
  glClearBufferfv(GL_COLOR, 1, zero4);
  glClearBufferfv(GL_COLOR, 2, zero4);
  glClearBufferfv(GL_DEPTH, 0, &one);

  // Projection straight from the optical frame (x right, y down, z forward) to clip space: image
  // row v lands on framebuffer row v, so glReadPixels (bottom row first) returns the image top row
  // first with no flip. OpenCV pixel centres: u = fx x/z + cx is the centre of pixel column u.
  const double W = width_px_, H = height_px_, n = camera.near_m, f = camera.far_m;
  Eigen::Matrix4f P = Eigen::Matrix4f::Zero();
  P(0, 0) = static_cast<float>(2.0 * K.fx / W);
  P(0, 2) = static_cast<float>(2.0 * (K.cx + 0.5) / W - 1.0);
  P(1, 1) = static_cast<float>(2.0 * K.fy / H);
  P(1, 2) = static_cast<float>(2.0 * (K.cy + 0.5) / H - 1.0);
  P(2, 2) = static_cast<float>((f + n) / (f - n));
  P(2, 3) = static_cast<float>(-2.0 * f * n / (f - n));
  P(3, 2) = 1.0f;

  const Eigen::Isometry3d X_CW = camera.X_WC.inverse();
  GLfloat light_vec[4 * kMaxLights] = {0};
  GLfloat light_rgb[3 * kMaxLights] = {0};
  ShadingVariant variant;
  variant.num_lights = static_cast<int>(scene.lights.size());
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& L = scene.lights[i];
    Eigen::Vector3d v;
    float w;
    if (L.kind == Light::Kind::Directional) {
      TWIN_DEMAND(L.vector_W.norm() > 0, "directional light needs a non-zero direction");
      v = -(X_CW.linear() * L.vector_W).normalized();  // towards the light
      w = 0.0f;
    } else {
      v = X_CW * L.vector_W;
      w = 1.0f;
      variant.point_lights |= 1u << i;
    }
    const Eigen::Vector3f e = L.colour * (L.intensity * imaging.light_scale);
    for (int k = 0; k < 3; ++k) {
      light_vec[4 * i + k] = static_cast<float>(v[k]);
      light_rgb[3 * i + k] = e[k];
    }
    light_vec[4 * i + 3] = w;
  }
  const Eigen::Vector3f ambient = scene.ambient * imaging.light_scale;
  // Each program holds its own uniforms: a variant's camera, lights and imaging are set the first
  // time this frame draws with it.
  Program* current = nullptr;
  auto use = [&](Program& p) {
    if (&p == current) return;
    current = &p;
    glUseProgram(p.id);
    if (p.frame_uniforms_set == frame_) return;
    p.frame_uniforms_set = frame_;
    glUniformMatrix4fv(p.P, 1, GL_FALSE, P.data());
    glUniform4fv(p.light_vec, kMaxLights, light_vec);
    glUniform3fv(p.light_rgb, kMaxLights, light_rgb);
    glUniform3fv(p.ambient_rgb, 1, ambient.data());
    glUniform3fv(p.gain_rgb, 1, gain.data());
    glUniform1f(p.glare, imaging.glare);
  };

  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const RenderMesh& mesh = scene.meshes[i];
    if (mesh.indices.empty()) continue;
    GpuMesh& g = upload(mesh);
    if (g.last_frame == frame_)
      throw InvariantError("render scene: mesh id " + std::to_string(mesh.id) + " appears twice in one scene");
    g.last_frame = frame_;
    const Eigen::Isometry3d X_CM = X_CW * mesh.X_WM;
    const Eigen::Matrix4f X_CM_f = X_CM.matrix().cast<float>();
    const Eigen::Matrix3f R_CM_f = X_CM.linear().cast<float>();
    variant.specular = mesh.specular > 0.0f;
    Program& prog = program(variant);
    use(prog);
    glUniformMatrix4fv(prog.X_CM, 1, GL_FALSE, X_CM_f.data());
    glUniformMatrix3fv(prog.R_CM, 1, GL_FALSE, R_CM_f.data());
    glUniform3fv(prog.albedo, 1, mesh.albedo.data());
    glUniform1f(prog.specular, mesh.specular);
    glUniform1f(prog.shininess, std::max(mesh.shininess, 1.0f));
    glUniform1i(prog.face_normals, g.has_normals ? 0 : 1);
    glUniform1f(prog.mesh_code, static_cast<float>((i % 255) + 1) / 255.0f);
    if (mesh.cull_back_faces != culling) {
      culling = mesh.cull_back_faces;
      if (culling) glEnable(GL_CULL_FACE);
      else glDisable(GL_CULL_FACE);
    }
    glBindVertexArray(g.vao);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(g.n_indices), GL_UNSIGNED_INT, nullptr);
    timings_.triangles += g.n_indices / 3;
  }
  glBindVertexArray(0);
  // Hand the binned scene to the rasteriser threads now, so that they work while the caller does.
  glFlush();
  pending_ = true;
  timings_.submit_ms = (nowSeconds() - t0) * 1e3;
}

void MeshRenderer::readback(RenderOutput& out) {
  TWIN_DEMAND(pending_, "readback() without a submit()");
  const double t0 = nowSeconds();
  context_->makeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  const std::size_t n = static_cast<std::size_t>(width_px_) * static_cast<std::size_t>(height_px_);
  out.width_px = width_px_;
  out.height_px = height_px_;
  out.rgba.resize(4 * n);
  out.depth_m.resize(n);
  out.material.resize(4 * n);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  if (depth_as_rgba_) {
    depth_rgba_.resize(4 * n);
    glReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_FLOAT, depth_rgba_.data());
    for (std::size_t i = 0; i < n; ++i) out.depth_m[i] = depth_rgba_[4 * i];
  } else {
    glReadPixels(0, 0, width_px_, height_px_, GL_RED, GL_FLOAT, out.depth_m.data());
  }
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, out.material.data());
  pending_ = false;
  checkGl("readback");
  timings_.readback_ms = (nowSeconds() - t0) * 1e3;
}

void MeshRenderer::render(const RenderScene& scene, const RenderCamera& camera, const ImagingParams& imaging,
                          RenderOutput& out) {
  submit(scene, camera, imaging);
  readback(out);
}

void MeshRenderer::releaseMesh(std::uint64_t id) {
  auto it = meshes_.find(id);
  if (it == meshes_.end()) return;
  context_->makeCurrent();
  glDeleteVertexArrays(1, &it->second->vao);
  GLuint bufs[3] = {it->second->vbo_pos, it->second->vbo_nrm, it->second->ibo};
  glDeleteBuffers(3, bufs);
  meshes_.erase(it);
}

void computeVertexNormals(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::uint32_t>& indices,
                          std::vector<Eigen::Vector3f>& normals) {
  normals.assign(positions.size(), Eigen::Vector3f::Zero());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    // The unnormalised cross product weights each face by twice its area.
    const Eigen::Vector3f fn = (positions[b] - positions[a]).cross(positions[c] - positions[a]);
    normals[a] += fn;
    normals[b] += fn;
    normals[c] += fn;
  }
  for (auto& nrm : normals) {
    const float len = nrm.norm();
    nrm = len > 0 ? Eigen::Vector3f(nrm / len) : Eigen::Vector3f::UnitZ();
  }
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W, const Eigen::Vector3d& up_W) {
  const Eigen::Vector3d z = (target_W - eye_W).normalized();
  // x = forward x up is image right, and then y = z x x points image-down.
  Eigen::Vector3d x = z.cross(up_W);
  if (x.norm() < 1e-9) x = z.unitOrthogonal();  // looking straight along up: any right will do
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = eye_W;
  return X;
}

}  // namespace twin::sensors
