#pragma once
// One worker thread that runs jobs in the order they were submitted: the sensors' work that may
// overlap the simulation. The sensor rig gives it the image synthesis of measurements whose inputs
// it has already sampled from the physics state, and waits for a job only when its measurement is
// due for delivery, as a real sensor's own processing overlaps the world; the image dump gives it
// PNG compression. Because one thread runs the jobs in order, a stateful model (noise stream,
// shear integration) sees the same sequence as if it ran inline, and results are bit-identical.
//
// A job that throws is not lost: its exception is re-thrown once, by the next submit() or wait().
// With a bound, submit() waits while that many jobs are queued, so a producer that outruns the
// worker holds at most `max_queued` jobs' data in memory.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>

namespace twin {

class OrderedWorker {
 public:
  using Ticket = std::uint64_t;
  explicit OrderedWorker(std::size_t max_queued = std::numeric_limits<std::size_t>::max());
  /// Finishes the queued jobs, then stops the thread (an error then is dropped: wait() first).
  ~OrderedWorker();
  OrderedWorker(const OrderedWorker&) = delete;
  OrderedWorker& operator=(const OrderedWorker&) = delete;

  /// Queues a job (waiting while the queue is full); the ticket identifies it for wait().
  Ticket submit(std::function<void()> job);
  /// Blocks until the job with this ticket (and every earlier one) has run.
  void wait(Ticket ticket);
  /// Blocks until every job submitted so far has run.
  void waitAll();

 private:
  void run();
  void rethrowError();  // with mutex_ held
  std::size_t max_queued_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  Ticket submitted_ = 0, done_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace twin
