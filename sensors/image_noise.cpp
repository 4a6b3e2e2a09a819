#include "sensors/image_noise.h"

#include <algorithm>

#include "sensors/vector_clones.h"

namespace twin {
namespace {

constexpr int kLanes = 16;

std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline std::uint8_t quantise(float x) { return static_cast<std::uint8_t>(std::clamp(x + 0.5f, 0.f, 255.f)); }

}  // namespace

TWIN_VECTOR_CLONES
void quantiseWithNoise(const float* clean, std::uint8_t* out, int count, float sigma, std::uint64_t seed) {
  if (!(sigma > 0)) {
    for (int j = 0; j < count; ++j) out[j] = quantise(clean[j]);
    return;
  }
  std::uint32_t lane[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    const std::uint32_t w = static_cast<std::uint32_t>(splitmix64(seed) >> 32);
    lane[l] = w ? w : 0x9e3779b9u;  // xorshift32 must not start at 0
  }
  constexpr float kMean = 510.f, kInvStd = 1.f / 147.80054f;  // 4 * 127.5, sqrt(4 * (256^2 - 1) / 12)
  const float scale = sigma * kInvStd, offset = -kMean * scale + 0.5f;
  int j = 0;
  for (; j + kLanes <= count; j += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      std::uint32_t x = lane[l];
      x ^= x << 13;
      x ^= x >> 17;
      x ^= x << 5;
      lane[l] = x;
      const float bytes = static_cast<float>((x & 0xffu) + ((x >> 8) & 0xffu) + ((x >> 16) & 0xffu) + (x >> 24));
      // +0.5 is folded into the offset: truncation after clamping to [0, 255] rounds.
      out[j + l] = static_cast<std::uint8_t>(std::clamp(clean[j + l] + bytes * scale + offset, 0.f, 255.f));
    }
  }
  for (int l = 0; j < count; ++j, ++l) {
    std::uint32_t x = lane[l];
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    const float bytes = static_cast<float>((x & 0xffu) + ((x >> 8) & 0xffu) + ((x >> 16) & 0xffu) + (x >> 24));
    out[j] = static_cast<std::uint8_t>(std::clamp(clean[j] + bytes * scale + offset, 0.f, 255.f));
  }
}

}  // namespace twin
