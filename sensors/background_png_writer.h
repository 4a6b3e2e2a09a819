#pragma once
// Writes PNG files on one worker thread, so that compressing an episode's images (most of the cost
// of `twin run --dump`) runs beside the simulation instead of inside its tick. The files and their
// bytes are exactly those of writePngRgb8 / writePngGrey16; only when they are written changes.
//
// The queue is bounded: when the worker falls behind, write calls wait, so a long run holds at most
// `max_queued` images in memory. A failed write is not lost: the first error is re-thrown by the
// next write call or by finish().
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace twin::sensors {

class BackgroundPngWriter {
 public:
  explicit BackgroundPngWriter(std::size_t max_queued = 32);
  /// Waits for every queued image (errors then are swallowed: call finish() to see them).
  ~BackgroundPngWriter();
  BackgroundPngWriter(const BackgroundPngWriter&) = delete;
  BackgroundPngWriter& operator=(const BackgroundPngWriter&) = delete;

  /// Queue an image; the data are copied. Throws the worker's first error, if any.
  void writeRgb8(const std::string& path, int width_px, int height_px, const std::vector<std::uint8_t>& rgb);
  void writeGrey16(const std::string& path, int width_px, int height_px, const std::vector<std::uint16_t>& grey);
  /// Blocks until the queue is empty and every file is on disk; throws the first error, if any.
  void finish();

 private:
  struct Job {
    std::string path;
    int width_px = 0, height_px = 0;
    std::vector<std::uint8_t> rgb;
    std::vector<std::uint16_t> grey;  // non-empty: a 16-bit grey image
  };
  void enqueue(Job job);
  void run();
  void rethrowError();  // with mutex_ held

  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace twin::sensors
