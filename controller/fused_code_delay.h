#pragma once
// The fusion's pipeline delay: a fused code computed at a fusion step reaches the impedance law
// fusion_latency after it. A latency longer than the fusion period keeps several codes in flight
// (20 ms at the 8 ms period: three), so each waits in its own slot of a ring allocated once (the
// 2 ms update must not touch the heap). A single pending slot, as before 2026-12-25, was taken by
// every new fusion step before its predecessor was due: with a latency above the period no code
// was ever delivered.
#include <Eigen/Core>

#include <vector>

#include "core/time.h"

namespace twin {

class FusedCodeDelay {
 public:
  /// Codes of `dim` entries, delivered latency_us (>= 0) after they are queued, queued at most
  /// once per period_us (> 0).
  FusedCodeDelay(int dim, TimeUs latency_us, TimeUs period_us);
  /// Forgets every code in flight.
  void clear() { size_ = 0; }
  /// The slot for a code computed at now_us, to be written by the caller; due at now_us + latency.
  /// Queued more often than once per period (a full ring) drops the oldest code in flight.
  Eigen::Ref<Eigen::VectorXd> queue(TimeUs now_us);
  /// Copies the newest code due by now_us into `out` and forgets it and every older one; false
  /// (out untouched) when none is due.
  bool release(TimeUs now_us, Eigen::VectorXd& out);

 private:
  TimeUs latency_us_;
  Eigen::MatrixXd codes_;     // one column per slot
  std::vector<TimeUs> due_us_;
  int head_ = 0, size_ = 0;   // the oldest code in flight, and how many there are
};

}  // namespace twin
