#pragma once
// Per-row kernels of the D435i depth model (d435i_model.h), written for the vectoriser: a 640x480
// frame is 307,200 depth pixels at 30 Hz, and the model's first form, one pixel at a time with
// early exits and a serial scan for stereo occlusion, cost 2.2 ms per frame (1.3 ms now, on a
// synthetic frame, one core). Each output value is computed with the same operations as one pixel of
// the definition (depthValue), so the vectorised rows and the pixel-by-pixel borders give the same
// bits; tests/sensors/test_d435i_rows.cpp compares every pixel with the definition.
#include <cstdint>
#include <vector>

namespace twin::sensors::d435i_rows {

/// splitmix64 of (seed, counter): independent 64-bit values per pixel, any order, no state.
inline std::uint64_t hash64(std::uint64_t seed, std::uint64_t counter) {
  std::uint64_t z = seed + (counter + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr int kGaussBits = 12;  ///< the noise table has 2^12 equiprobable quantiles of N(0, 1)
constexpr std::uint64_t kGaussMask = (std::uint64_t{1} << kGaussBits) - 1;

/// Everything one depth pixel needs besides its own data, precomputed once per frame.
struct DepthPixelParams {
  float z_min = 0, z_max = 0;    ///< valid range, metres
  float noise_k = 0;             ///< noise RMS = noise_k * Z^2
  float edge_rel = 0;            ///< a neighbour nearer than Z (1 - edge_rel) marks a depth edge
  float ret_hi = 0, inv_ret_span = 0;  ///< IR-return dropout ramp: p = (ret_hi - return) / span
  int spec_thr = 256;            ///< specular byte at or above which a surface can saturate
  float cos_mirror = 1, cos_grazing = 0;
};

/// A pixel's two random numbers, from its hash r: a standard normal draw (the noise) from the
/// quantile table gauss (depthNoiseQuantiles), and a uniform in [0, 1) (the weak-return dropout).
// An int index: the vectoriser's gathers take signed ones.
inline float normalDraw(std::uint64_t r, const float* gauss) { return gauss[static_cast<int>(r & kGaussMask)]; }
inline float uniformDraw(std::uint64_t r) { return static_cast<float>((r >> 32) & 0xffff) * (1.0f / 65536.0f); }

/// Output rows of depthDrawsRow.
struct DepthDraws {
  float* normal;
  float* uniform;
};
/// The draws of pixels first .. first + n - 1 (a pixel's counter is its index in the image).
void depthDrawsRow(std::uint64_t seed, std::uint64_t first, const float* gauss, DepthDraws draws, int n);

/// One pixel's output (uint16 mm, 0 = invalid) from its depth z (m), its draws, its material
/// bytes m (d435i_model.h) and whether stereo occlusion or a depth edge already rules it out.
inline std::uint16_t depthValue(float z, float normal, float u01, const std::uint8_t* m, bool ruled_out,
                                const DepthPixelParams& p) {
  // Weak IR return: a stochastic dropout ramp, so marginal surfaces get speckled holes.
  const float ir_return = static_cast<float>(m[0] * (255 - m[1]) * m[2]) * (1.0f / (255.0f * 255.0f * 255.0f));
  const float p_drop = (p.ret_hi - ir_return) * p.inv_ret_span;  // <= 0: never, >= 1: always
  const float cos_i = static_cast<float>(m[2]) * (1.0f / 255.0f);
  // Bitwise, not short-circuit: every pixel takes the same path, which the vectoriser needs.
  const bool specular = (m[1] >= p.spec_thr) & ((cos_i > p.cos_mirror) | (cos_i < p.cos_grazing));
  // The range limits apply to the depth as measured (noise included): the stereo search finds no
  // disparity beyond its range, so a noisy value below the minimum range is no return, not 1 mm
  // (a coarse setting, subpixel 1 on a 1 mm baseline, had put 38k valid pixels below it).
  const float z_measured = z + p.noise_k * z * z * normal;
  const bool valid = (z > 0) & (z_measured >= p.z_min) & (z_measured <= p.z_max) & !ruled_out & !(u01 < p_drop) &
                     !specular;
  // Round half up; the value is positive where valid (z_measured >= z_min > 0).
  const float mm = z_measured * 1000.0f + 0.5f;
  const float clamped = mm < 1.0f ? 1.0f : (mm > 65535.0f ? 65535.0f : mm);
  return valid ? static_cast<std::uint16_t>(clamped) : std::uint16_t{0};
}

/// Scratch of stereoOcclusionRow, sized on first use.
struct StereoScratch {
  std::vector<float> xr, suffix_min, right_min;
};

/// Stereo occlusion of one row, exact: the right imager sees the point at column u at
/// x_r = u - f*B/Z(u). It is hidden if a point further right in the left image lands at or left of
/// x_r (a nearer surface covers it): x_r(u) > min over v > u of x_r(v) + 1e-3; and out of view if
/// x_r < -0.5 (the left invalid band). Pixels without a hit (z <= 0) change no minimum.
void stereoOcclusionRow(const float* z, int n, float fB, StereoScratch& scratch, std::uint8_t* occluded);

/// depthValue for pixels u in [u0, u1) of an interior row (it has rows above and below, and
/// u0 >= 1, u1 <= width - 1) with a one-pixel edge band: a pixel is on the far side of an edge when
/// one of its four neighbours is nearer than z (1 - edge_rel).
void depthRowInterior(const float* z_row, int width, const float* normal, const float* uniform,
                      const std::uint8_t* material,
                      const std::uint8_t* occluded, const DepthPixelParams& p, int u0, int u1,
                      std::uint16_t* out_row);

}  // namespace twin::sensors::d435i_rows
