#pragma once
// Rasterises a scene given as plain data (triangle meshes with poses, lights) into a colour image,
// a linear depth image and a per-pixel material image in one multiple-render-target pass. It knows
// nothing of Bullet: the simulator (or a test) fills a RenderScene. Static meshes are uploaded once
// and kept on the GPU by id; dynamic ones (a deforming soft-body surface) are re-uploaded each frame.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/messages.h"
#include "sensors/camera_shaders.h"
#include "sensors/egl_context.h"

namespace twin::sensors {

struct RenderMesh {
  /// Key of the GPU copy: a static mesh with a known id is not uploaded again. Must be unique within
  /// one scene. Reusing an id for different static geometry with the same vertex and index counts is
  /// a caller bug that the renderer cannot see: call MeshRenderer::releaseMesh(id) first.
  std::uint64_t id = 0;
  std::vector<Eigen::Vector3f> positions_M;   ///< vertices in the mesh frame M, metres
  /// Optional per-vertex normals in M. When empty, each face is shaded with its own geometric normal
  /// (computed per fragment from screen-space derivatives: no CPU cost, exact per face).
  std::vector<Eigen::Vector3f> normals_M;
  std::vector<std::uint32_t> indices;         ///< triangles, three per face
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  ///< pose of M in the world W (rigid)
  Eigen::Vector3f albedo = Eigen::Vector3f::Constant(0.5f); ///< linear diffuse reflectance per channel, [0, 1]
  float specular = 0.0f;     ///< specular reflectance [0, 1] (0 matte, ~0.5 glossy plastic, ~0.9 wet/metal)
  float shininess = 32.0f;   ///< Blinn-Phong exponent of the highlight
  /// Re-uploaded every frame with glBufferSubData (positions and normals; topology must stay fixed,
  /// a change in the vertex or index count re-creates the buffers).
  bool dynamic = false;
  /// Skip triangles facing away from the camera: for closed meshes whose triangles run counter-
  /// clockwise seen from outside (outward normal by the right-hand rule). Halves the triangles
  /// llvmpipe bins and rasterises; leave false when the winding is not known.
  bool cull_back_faces = false;
};

struct Light {
  enum class Kind { Directional, Point };
  Kind kind = Kind::Directional;
  /// Directional: direction the light travels, in W (need not be unit). Point: position in W, metres.
  Eigen::Vector3d vector_W = Eigen::Vector3d(0, 0, -1);
  Eigen::Vector3f colour = Eigen::Vector3f::Ones();  ///< linear RGB, nominally [0, 1]
  /// Directional: irradiance scale. Point: irradiance at 1 m (falls off as 1/d^2).
  float intensity = 1.0f;
};

struct RenderScene {
  std::vector<RenderMesh> meshes;
  std::vector<Light> lights;  ///< at most MeshRenderer::kMaxLights
  Eigen::Vector3f ambient = Eigen::Vector3f::Constant(0.15f);   ///< linear RGB irradiance from everywhere
  Eigen::Vector3f background = Eigen::Vector3f::Constant(0.2f); ///< linear RGB where no geometry is hit
  float exposure = 1.0f;  ///< linear gain on radiance before encoding (scene-level)
};

/// Pinhole camera in the optical frame C (x right, y down, z forward), as in core/messages.h.
struct RenderCamera {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  double near_m = 0.05;
  double far_m = 20.0;
};

/// Per-capture imaging parameters that a camera model applies in the shader, at no CPU cost.
struct ImagingParams {
  float light_scale = 1.0f;                            ///< multiplies every light and the ambient
  Eigen::Vector3f gain_rgb = Eigen::Vector3f::Ones();  ///< exposure x white-balance gain per channel
  /// Glare: weight of a broad secondary specular lobe (exponent / 16) on shiny surfaces, so a
  /// highlight spreads over the lit side and saturates: a sheen on the surface itself; no light
  /// spills onto neighbouring pixels (a lens's veiling glare is not modelled).
  float glare = 0.0f;
};

/// What one render returns. Rows run top to bottom (row 0 = image top), as in CameraFrameMsg.
struct RenderOutput {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgba;     ///< sRGB-encoded colour, 4 bytes per pixel (alpha unused = 255)
  std::vector<float> depth_m;         ///< z along the optical axis, metres; 0 where nothing was hit
  /// Per pixel, 4 bytes: albedo luminance, specular, |cos| of the incidence angle between the
  /// surface normal and the viewing ray (all x255), and mesh code (scene index + 1, mod 255; 0 =
  /// background). The depth sensor model reads these to decide where a stereo match fails.
  std::vector<std::uint8_t> material;
};

/// Per-stage timings of the last frame, milliseconds of calling-thread wall time.
struct RenderTimings {
  double submit_ms = 0;    ///< uploads + draw calls + flush (vertex work runs here on llvmpipe)
  double readback_ms = 0;  ///< wait for rasterisation + glReadPixels of all targets
  std::size_t triangles = 0;
  std::size_t uploaded_bytes = 0;
};

/// How the linear depth target (R32F) is read back. OpenGL ES only guarantees RGBA/FLOAT for float
/// targets; the one-channel RED/FLOAT read moves a quarter of the data and is taken wherever the
/// driver offers it (GL_IMPLEMENTATION_COLOR_READ_FORMAT/TYPE; Mesa does). Both give the same bits.
enum class DepthReadFormat { kDriverChoice, kRgbaFloat };

class MeshRenderer {
 public:
  static constexpr int kMaxLights = 4;

  /// The context must be current on the calling thread (it is made current on each call).
  /// depth_read = kRgbaFloat forces the portable read (for tests of that path).
  explicit MeshRenderer(std::shared_ptr<EglContext> context,
                        DepthReadFormat depth_read = DepthReadFormat::kDriverChoice);
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  /// Uploads what changed, draws every mesh and flushes, then returns without waiting for the
  /// rasteriser: call readback() to get the images. Work done between the two overlaps with
  /// rasterisation on llvmpipe's threads (or the GPU). The scene may be modified after submit().
  void submit(const RenderScene& scene, const RenderCamera& camera, const ImagingParams& imaging = {});
  /// Waits for the frame of the last submit() and reads all targets into `out` (buffers reused).
  void readback(RenderOutput& out);
  /// submit() + readback().
  void render(const RenderScene& scene, const RenderCamera& camera, const ImagingParams& imaging,
              RenderOutput& out);

  /// Frees the GPU copy of a mesh (e.g. an object removed from the scene, or a static mesh whose
  /// geometry changed).
  void releaseMesh(std::uint64_t id);
  std::size_t cachedMeshCount() const { return meshes_.size(); }
  const RenderTimings& lastTimings() const { return timings_; }
  EglContext& context() { return *context_; }
  /// True when the depth target is read as RGBA/FLOAT (the driver offers no RED/FLOAT read, or
  /// kRgbaFloat was asked for). Known after the first frame.
  bool readsDepthAsRgba() const { return depth_as_rgba_; }

 private:
  struct GpuMesh;
  struct Program;
  /// The compiled program of a shading variant (compiled on first use, then cached).
  Program& program(const ShadingVariant& variant);
  void ensureTargets(int width_px, int height_px);
  GpuMesh& upload(const RenderMesh& mesh);
  std::shared_ptr<EglContext> context_;
  std::unordered_map<std::uint64_t, std::unique_ptr<GpuMesh>> meshes_;
  std::unordered_map<std::uint32_t, std::unique_ptr<Program>> programs_;
  unsigned fbo_ = 0, rb_colour_ = 0, rb_depth_lin_ = 0, rb_material_ = 0, rb_zbuffer_ = 0;
  int width_px_ = 0, height_px_ = 0;
  bool force_rgba_depth_read_ = false, depth_as_rgba_ = false;
  std::vector<float> depth_rgba_;  // readback scratch of the RGBA/FLOAT depth read
  bool pending_ = false;
  std::uint64_t frame_ = 0;
  RenderTimings timings_;
};

/// Smooth per-vertex normals: area-weighted average of the faces sharing each vertex. For callers
/// that want a deforming surface shaded smoothly (cost ~4 ns per triangle).
void computeVertexNormals(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::uint32_t>& indices,
                          std::vector<Eigen::Vector3f>& normals);

/// X_WC of a camera at `eye_W` looking at `target_W`, image "up" as close to `up_W` as possible,
/// in the optical convention (z forward, x right, y down).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& target_W,
                         const Eigen::Vector3d& up_W = Eigen::Vector3d::UnitZ());

}  // namespace twin::sensors
