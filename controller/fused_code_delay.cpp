#include "controller/fused_code_delay.h"

#include "core/error.h"

namespace twin {

FusedCodeDelay::FusedCodeDelay(int dim, TimeUs latency_us, TimeUs period_us) : latency_us_(latency_us) {
  TWIN_DEMAND(dim > 0 && latency_us >= 0 && period_us > 0, "fused code delay: dim > 0, latency >= 0, period > 0");
  // Codes queued a period apart, each in flight for the latency: latency / period + 1 at once.
  const int slots = static_cast<int>(latency_us / period_us) + 2;
  codes_ = Eigen::MatrixXd::Zero(dim, slots);
  due_us_.assign(static_cast<std::size_t>(slots), 0);
}

Eigen::Ref<Eigen::VectorXd> FusedCodeDelay::queue(TimeUs now_us) {
  const int slots = static_cast<int>(due_us_.size());
  if (size_ == slots) head_ = (head_ + 1) % slots, --size_;
  const int slot = (head_ + size_) % slots;
  ++size_;
  due_us_[static_cast<std::size_t>(slot)] = now_us + latency_us_;
  return codes_.col(slot);
}

bool FusedCodeDelay::release(TimeUs now_us, Eigen::VectorXd& out) {
  const int slots = static_cast<int>(due_us_.size());
  int newest_due = -1;
  while (size_ > 0 && due_us_[static_cast<std::size_t>(head_)] <= now_us) {
    newest_due = head_;
    head_ = (head_ + 1) % slots;
    --size_;
  }
  if (newest_due < 0) return false;
  out = codes_.col(newest_due);
  return true;
}

}  // namespace twin
