#pragma once
// The camera's GLSL ES 3.00 shaders. The fragment shader is generated per shading variant: the
// lights' count and kinds and whether the surface has a specular term are compile-time constants
// of the variant, so each light is one straight-line block of code with no loop, no branch on
// its kind and, on matte surfaces, no highlight. On llvmpipe, which shades on the CPU, that
// saved about a third of the camera frame (measured in docs/sensors.md). The images are the same
// as from one general shader, because every variant does the same arithmetic on the terms it
// keeps and a term it drops is exactly zero. The vertex shader is generated per variant too: it
// passes the draw's constants, the lights' among them, to the fragment shader as flat varyings,
// which llvmpipe reads for less than fragment-shader uniforms (camera_shaders.cpp).
#include <cstdint>
#include <string>

namespace twin::sensors {

/// What a fragment-shader variant is specialised for.
struct ShadingVariant {
  int num_lights = 0;               ///< 0 .. kMaxLights
  std::uint32_t point_lights = 0;   ///< bit i set: light i is a point light, else directional
  bool specular = false;            ///< the surface's specular reflectance is > 0
  /// A key unique to the variant (for caching compiled programs).
  std::uint32_t key() const {
    return static_cast<std::uint32_t>(num_lights) | (point_lights << 4) | (specular ? 1u << 12 : 0u);
  }
};

/// The vertex shader of one variant: positions and normals into the camera's optical frame C,
/// clip coordinates, and the draw's constants passed on as flat varyings.
std::string cameraVertexShader(const ShadingVariant& variant);

/// The fragment shader of one variant. Outputs: location 0 sRGB colour, 1 linear depth (m, z in
/// C), 2 material (albedo luminance, specular, |cos| of incidence, mesh code).
std::string cameraFragmentShader(const ShadingVariant& variant);

}  // namespace twin::sensors
