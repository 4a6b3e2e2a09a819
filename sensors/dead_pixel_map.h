#pragma once
// Defective-pixel correction, as a camera's image pipeline does it: the pixels stuck black in the
// reference frame (every channel 0) are learned once, and in every later frame each is replaced by
// the mean of its nearest working neighbours. The tactile pipeline works on the corrected frame, so
// a dead pixel neither reads as a dark marker nor as a difference from the background; the frame
// the sensor delivers (and dumps) keeps its dead pixels.
#include <cstdint>
#include <vector>

namespace twin {

class DeadPixelMap {
 public:
  /// Learns the dead pixels of a W x H interleaved-RGB reference frame. A frame more than half
  /// black (LEDs off) teaches nothing: there would be too few working pixels to correct from.
  void learn(const std::vector<std::uint8_t>& rgb, int width_px, int height_px);
  bool empty() const { return dead_.empty(); }
  int count() const { return static_cast<int>(dead_.size()); }

  /// `rgb` itself when no pixel is dead; else a copy with each dead pixel replaced, per channel, by
  /// the rounded mean of the nearest working pixel to its left and to its right within kReach
  /// (those found), or else above and below; a pixel with none stays 0. Valid until the next call.
  const std::vector<std::uint8_t>& corrected(const std::vector<std::uint8_t>& rgb);

  static constexpr int kReach = 3;

 private:
  int width_ = 0, height_ = 0;
  std::vector<int> dead_;             // pixel indices, ascending
  std::vector<std::uint8_t> is_dead_;  // per pixel
  std::vector<std::uint8_t> out_;
};

}  // namespace twin
