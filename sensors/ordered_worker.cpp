#include "sensors/ordered_worker.h"

namespace twin {

OrderedWorker::OrderedWorker(std::size_t max_queued)
    : max_queued_(max_queued > 0 ? max_queued : 1), thread_([this] { run(); }) {}

OrderedWorker::~OrderedWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void OrderedWorker::rethrowError() {
  if (!error_) return;
  std::exception_ptr e = error_;
  error_ = nullptr;  // reported once
  std::rethrow_exception(e);
}

OrderedWorker::Ticket OrderedWorker::submit(std::function<void()> job) {
  Ticket t;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
    rethrowError();
    queue_.push_back(std::move(job));
    t = ++submitted_;
  }
  changed_.notify_all();
  return t;
}

void OrderedWorker::wait(Ticket ticket) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return done_ >= ticket; });
  rethrowError();
}

void OrderedWorker::waitAll() {
  Ticket last;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last = submitted_;
  }
  wait(last);
}

void OrderedWorker::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;
    std::function<void()> job = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();  // a queue slot is free
    std::exception_ptr failed;
    try {
      job();
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    if (failed && !error_) error_ = failed;
    ++done_;
    changed_.notify_all();
  }
}

}  // namespace twin
