#include "sensors/background_png_writer.h"

#include "sensors/png_writer.h"

namespace twin::sensors {

BackgroundPngWriter::BackgroundPngWriter(std::size_t max_queued)
    : max_queued_(max_queued > 0 ? max_queued : 1), worker_([this] { run(); }) {}

BackgroundPngWriter::~BackgroundPngWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundPngWriter::rethrowError() {
  if (!error_) return;
  std::exception_ptr e = error_;
  error_ = nullptr;  // reported once
  std::rethrow_exception(e);
}

void BackgroundPngWriter::enqueue(Job job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
  rethrowError();
  queue_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void BackgroundPngWriter::writeRgb8(const std::string& path, int width_px, int height_px,
                                    const std::vector<std::uint8_t>& rgb) {
  enqueue(Job{path, width_px, height_px, rgb, {}});
}

void BackgroundPngWriter::writeGrey16(const std::string& path, int width_px, int height_px,
                                      const std::vector<std::uint16_t>& grey) {
  enqueue(Job{path, width_px, height_px, {}, grey});
}

void BackgroundPngWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  rethrowError();
}

void BackgroundPngWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, and nothing left to write
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();  // a slot is free
    std::exception_ptr failed;
    try {
      if (!job.grey.empty()) writePngGrey16(job.path, job.width_px, job.height_px, job.grey);
      else writePngRgb8(job.path, job.width_px, job.height_px, job.rgb);
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failed && !error_) error_ = failed;
    changed_.notify_all();
  }
}

}  // namespace twin::sensors
