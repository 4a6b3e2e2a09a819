#pragma once
// Writes PNG files on a worker thread (sensors/ordered_worker.h), so that compressing an episode's
// images (most of the cost of `twin run --dump`) runs beside the simulation instead of inside its
// tick. The files and their bytes are exactly those of writePngRgb8 / writePngGrey16; only when
// they are written changes.
//
// The queue is bounded: when the worker falls behind, write calls wait, so a long run holds at most
// `max_queued` images in memory. A failed write is not lost: the first error is re-thrown by the
// next write call or by finish().
#include <cstdint>
#include <string>
#include <vector>

#include "sensors/ordered_worker.h"

namespace twin::sensors {

class BackgroundPngWriter {
 public:
  explicit BackgroundPngWriter(std::size_t max_queued = 32) : worker_(max_queued) {}
  /// Queue an image; the data are copied. Throws an earlier write's error, if any.
  void writeRgb8(const std::string& path, int width_px, int height_px, const std::vector<std::uint8_t>& rgb);
  void writeGrey16(const std::string& path, int width_px, int height_px, const std::vector<std::uint16_t>& grey);
  /// Blocks until every queued image is on disk; throws the first error, if any.
  void finish() { worker_.waitAll(); }

 private:
  OrderedWorker worker_;
};

}  // namespace twin::sensors
