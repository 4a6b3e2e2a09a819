#pragma once
// Scenes shared by the camera tests (test_camera_*.cpp): squares and spheres in front of a camera
// at the world origin looking along +z, one EGL context per test process, and sRGB decoding.
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "sensors/rgbd_camera.h"

namespace twin::sensors::test {

// An axis-aligned square facing the camera (normal -z) at depth z_m, centred at (x_m, y_m).
inline RenderMesh square(std::uint64_t id, double z_m, double half_m, float albedo, double x_m = 0, double y_m = 0) {
  RenderMesh m;
  m.id = id;
  const float h = static_cast<float>(half_m);
  m.positions_M = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.X_WM.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  m.albedo = Eigen::Vector3f::Constant(albedo);
  return m;
}

inline RenderMesh uvSphere(std::uint64_t id, double radius_m, const Eigen::Vector3d& centre, int stacks = 96, int slices = 192) {
  RenderMesh m;
  m.id = id;
  for (int i = 0; i <= stacks; ++i) {
    const double th = M_PI * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double ph = 2 * M_PI * j / slices;
      const Eigen::Vector3f n(static_cast<float>(std::sin(th) * std::cos(ph)), static_cast<float>(std::sin(th) * std::sin(ph)),
                              static_cast<float>(std::cos(th)));
      m.positions_M.push_back(n * static_cast<float>(radius_m));
      m.normals_M.push_back(n);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * (slices + 1) + j, b = a + 1, c = a + slices + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  m.X_WM.translation() = centre;
  return m;
}

// Camera at the world origin looking along +z (optical frame = world frame), lit from behind it.
inline RenderScene frontLitScene() {
  RenderScene s;
  Light l;
  l.vector_W = Eigen::Vector3d(0, 0, 1);  // travels away from the camera onto what it sees
  l.intensity = 1.0f;
  s.lights.push_back(l);
  s.ambient = Eigen::Vector3f::Constant(0.15f);
  return s;
}

inline std::shared_ptr<EglContext> sharedContext() {
  static std::shared_ptr<EglContext> ctx = EglContext::create();
  return ctx;
}

inline double decodeSrgb(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

inline double meanLinearRgb(const std::vector<std::uint8_t>& rgb) {
  double sum = 0;
  for (std::uint8_t v : rgb) sum += decodeSrgb(v / 255.0);
  return sum / static_cast<double>(rgb.size());
}

}  // namespace twin::sensors::test
