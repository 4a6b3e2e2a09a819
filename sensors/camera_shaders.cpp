#include "sensors/camera_shaders.h"

namespace twin::sensors {
namespace {

// Everything is shaded in the camera's optical frame C: the CPU composes X_CM = X_CW * X_WM in
// double precision, so float precision is spent on camera-relative metres, not on world offsets.
//
// The per-draw constants (surface, lights, imaging) are uniforms of the vertex shader, which
// hands them to the fragment shader as flat varyings: the same values, bit for bit. On llvmpipe
// (Mesa 22.3) uniforms read in the fragment shader proved costly (a load from the constant buffer
// for every 8-pixel vector, by the timings), while a flat varying is set up once per triangle;
// the twin's camera frame lost about 1.5 ms (docs/sensors.md).
const char* kVertexHead = R"(#version 300 es
layout(location = 0) in vec3 a_pos_M;
layout(location = 1) in vec3 a_normal_M;
uniform mat4 u_X_CM;
uniform mat3 u_R_CM;
uniform mat4 u_P;
uniform vec3 u_albedo;
uniform float u_specular;
uniform float u_shininess;
uniform int u_face_normals;
uniform float u_mesh_code;
uniform vec4 u_light_vec[4];  // directional: unit direction towards the light; point: position (C)
uniform vec3 u_light_rgb[4];  // colour * intensity * light scale
uniform vec3 u_ambient_rgb;
uniform vec3 u_gain_rgb;
uniform float u_glare;
out vec3 v_pos_C;
out vec3 v_normal_C;
// Packed into few vectors: with four lights the shaders use 14 varying vectors, inside the 15 that
// every OpenGL ES 3.0 implementation offers.
flat out vec4 f_surface;  // albedo, specular
flat out vec4 f_params;   // shininess, glare, mesh code, face normals (1) or vertex normals (0)
flat out vec3 f_ambient_rgb;
flat out vec3 f_gain_rgb;
)";

const char* kVertexMain = R"(void main() {
  vec4 p = u_X_CM * vec4(a_pos_M, 1.0);
  v_pos_C = p.xyz;
  v_normal_C = u_R_CM * a_normal_M;
  gl_Position = u_P * p;
  f_surface = vec4(u_albedo, u_specular);
  f_params = vec4(u_shininess, u_glare, u_mesh_code, float(u_face_normals));
  f_ambient_rgb = u_ambient_rgb;
  f_gain_rgb = u_gain_rgb;
)";

// Fragment cost dominates on llvmpipe (it is shaded on the CPU, 8 lanes at a time), so the
// shader avoids transcendental functions where an exact identity or a tight fit exists: the sharp
// highlight lobe is the glare lobe raised to the 16th power (4 squarings instead of a second pow),
// and sRGB encoding is a degree-5 polynomial in sqrt(c) instead of pow(c, 1/2.4). On llvmpipe a
// square root is a full-precision vector sqrt (the costly part: the earlier fit's three nested
// roots per channel took about 1.2 ms of the twin's frame), a polynomial is a few multiply-adds.
// The coefficients are the minimax fit of 1.055 s^(5/6) - 0.055 over s = sqrt(c) in
// [sqrt(0.0031308), 1] (Lawson's iteration); its largest error is 0.083 of one 8-bit level.
const char* kFragmentHead = R"(#version 300 es
precision highp float;
in vec3 v_pos_C;
in vec3 v_normal_C;
flat in vec4 f_surface;
flat in vec4 f_params;
flat in vec3 f_ambient_rgb;
flat in vec3 f_gain_rgb;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_depth_m;
layout(location = 2) out vec4 o_material;
vec3 encodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 s = sqrt(c);
  vec3 fit = -0.0401096114 +
             s * (1.51795085 + s * (-1.40273699 + s * (2.03157712 + s * (-1.62366193 + s * 0.517304358))));
  return mix(c * 12.92, fit, step(vec3(0.0031308), c));
}
void main() {
  vec3 albedo = f_surface.rgb;
  float specular = f_surface.a;
  vec3 n = (f_params.w != 0.0) ? cross(dFdx(v_pos_C), dFdy(v_pos_C)) : v_normal_C;
  n = normalize(n);
  vec3 v = normalize(-v_pos_C);
  float ndv = dot(n, v);
  if (ndv < 0.0) { n = -n; ndv = -ndv; }  // two-sided: mesh winding is not trusted
  vec3 diffuse_w = albedo * (1.0 - specular);
  vec3 radiance = f_ambient_rgb * albedo;
)";

const char* kFragmentTail = R"(  o_colour = vec4(encodeSrgb(radiance * f_gain_rgb), 1.0);
  o_depth_m = v_pos_C.z;
  float lum = dot(albedo, vec3(0.2126, 0.7152, 0.0722));
  o_material = vec4(lum, specular, ndv, f_params.z);
}
)";

/// One light's contribution, as a block of its own: `l` towards the light, `e` its irradiance.
std::string lightBlock(int i, bool point, bool specular) {
  const std::string k = std::to_string(i);
  std::string s = "  {\n";
  if (point) {
    s += "    vec3 d = f_light_vec_" + k + ".xyz - v_pos_C;\n";
    s += "    float d2 = max(dot(d, d), 1e-6);\n";
    s += "    vec3 l = d * inversesqrt(d2);\n";
    s += "    vec3 e = f_light_rgb_" + k + " / d2;\n";
  } else {
    s += "    vec3 l = f_light_vec_" + k + ".xyz;\n";
    s += "    vec3 e = f_light_rgb_" + k + ";\n";
  }
  s += "    float ndl = max(dot(n, l), 0.0);\n";
  if (specular) {
    s += "    float ndh = max(dot(n, normalize(l + v)), 0.0);\n";
    s += "    float broad = pow(ndh, f_params.x * 0.0625);\n";
    s += "    float b2 = broad * broad, b4 = b2 * b2, b8 = b4 * b4;\n";
    s += "    float lobe = b8 * b8 + f_params.y * broad;\n";
    s += "    radiance += e * (ndl * (diffuse_w + vec3(specular * lobe)));\n";
  } else {
    // specular = 0: diffuse_w is the albedo and the highlight term is exactly zero.
    s += "    radiance += e * (ndl * diffuse_w);\n";
  }
  return s + "  }\n";
}

/// The varyings that carry light i's direction or position and its irradiance.
std::string lightVaryings(int i, const char* qualifier) {
  const std::string k = std::to_string(i);
  return std::string(qualifier) + " vec4 f_light_vec_" + k + ";\n" + qualifier + " vec3 f_light_rgb_" + k + ";\n";
}

}  // namespace

std::string cameraVertexShader(const ShadingVariant& variant) {
  std::string s = kVertexHead;
  for (int i = 0; i < variant.num_lights; ++i) s += lightVaryings(i, "flat out");
  s += kVertexMain;
  for (int i = 0; i < variant.num_lights; ++i) {
    const std::string k = std::to_string(i);
    s += "  f_light_vec_" + k + " = u_light_vec[" + k + "];\n  f_light_rgb_" + k + " = u_light_rgb[" + k + "];\n";
  }
  return s + "}\n";
}

std::string cameraFragmentShader(const ShadingVariant& variant) {
  std::string s = kFragmentHead;
  std::string lights;
  for (int i = 0; i < variant.num_lights; ++i) lights += lightVaryings(i, "flat in");
  s.insert(s.find("layout(location = 0) out"), lights);
  for (int i = 0; i < variant.num_lights; ++i) s += lightBlock(i, (variant.point_lights >> i) & 1u, variant.specular);
  return s + kFragmentTail;
}

}  // namespace twin::sensors
