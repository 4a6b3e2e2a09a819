#pragma once
// One worker thread that runs jobs in the order they were submitted. The sensor rig gives it the
// image synthesis of measurements whose inputs it has already sampled from the physics state, and
// waits for a job only when its measurement is due for delivery: the work overlaps the physics
// steps of the sensor's latency, as a real sensor's own processing does. Because one thread runs
// the jobs in order, a stateful model (noise stream, shear integration) sees the same sequence as
// if it ran inline, and results are bit-identical.
//
// A job that throws is not lost: the exception is re-thrown by the wait for it (or a later one).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace twin {

class OrderedWorker {
 public:
  using Ticket = std::uint64_t;
  OrderedWorker();
  /// Finishes the queued jobs, then stops the thread.
  ~OrderedWorker();
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  /// Queues a job; the returned ticket identifies it for wait().
  Ticket submit(std::function<void()> job);
  /// Blocks until the job with this ticket (and every earlier one) has run; re-throws a job's error.
  void wait(Ticket ticket);

 private:
  void run();
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  Ticket submitted_ = 0, done_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace twin
