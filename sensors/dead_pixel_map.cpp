#include "sensors/dead_pixel_map.h"

#include "core/error.h"

namespace twin {

void DeadPixelMap::learn(const std::vector<std::uint8_t>& rgb, int width_px, int height_px) {
  const int N = width_px * height_px;
  TWIN_DEMAND(static_cast<int>(rgb.size()) == 3 * N, "reference frame size");
  width_ = width_px;
  height_ = height_px;
  dead_.clear();
  is_dead_.assign(static_cast<std::size_t>(N), 0);
  for (int i = 0; i < N; ++i)
    if ((rgb[3 * i] | rgb[3 * i + 1] | rgb[3 * i + 2]) == 0) dead_.push_back(i);
  if (2 * dead_.size() > static_cast<std::size_t>(N)) dead_.clear();
  for (int i : dead_) is_dead_[static_cast<std::size_t>(i)] = 1;
}

const std::vector<std::uint8_t>& DeadPixelMap::corrected(const std::vector<std::uint8_t>& rgb) {
  if (dead_.empty()) return rgb;
  TWIN_DEMAND(static_cast<int>(rgb.size()) == 3 * width_ * height_, "frame size differs from the reference");
  out_ = rgb;
  for (int i : dead_) {
    const int u = i % width_, v = i / width_;
    // The nearest working pixel in one direction (du, dv), or -1.
    const auto nearest = [&](int du, int dv) {
      for (int s = 1; s <= kReach; ++s) {
        const int uu = u + s * du, vv = v + s * dv;
        if (uu < 0 || uu >= width_ || vv < 0 || vv >= height_) return -1;
        const int j = vv * width_ + uu;
        if (!is_dead_[static_cast<std::size_t>(j)]) return j;
      }
      return -1;
    };
    int from[2] = {nearest(-1, 0), nearest(1, 0)};
    if (from[0] < 0 && from[1] < 0) from[0] = nearest(0, -1), from[1] = nearest(0, 1);
    for (int c = 0; c < 3; ++c) {
      int sum = 0, n = 0;
      for (int j : from)
        if (j >= 0) sum += rgb[3 * static_cast<std::size_t>(j) + c], ++n;
      out_[3 * static_cast<std::size_t>(i) + c] = static_cast<std::uint8_t>(n > 0 ? (sum + n / 2) / n : 0);
    }
  }
  return out_;
}

}  // namespace twin
