#pragma once
// A bounded set of an episode's frames, evenly spread over however long it turns out to be, from
// which the dump's contact sheet and depth preview are chosen at its end. Spacing them by the
// episode's expected length instead misses both ends of a closed-loop trial that stops long before
// its time limit (a 23 s trial under a 60 s limit got two sheet frames and no depth preview), and
// the last slot of any episode (its last frame comes a period before its end).
//
// Every stride-th frame is kept; when more than `capacity` are, every other one is dropped and the
// stride doubles, so the kept frames stay evenly spaced in frame index and between capacity/2 and
// capacity in number. The newest frame is held apart, so the episode's end can be chosen too.
// Frame: any type with a `TimeUs capture_us`; frames are offered in time order.
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/time.h"

namespace twin {

template <class Frame>
class EvenlySpacedFrames {
 public:
  explicit EvenlySpacedFrames(std::size_t capacity = 12) : capacity_(capacity) {
    TWIN_DEMAND(capacity >= 2, "keep at least two frames");
  }

  void offer(Frame frame) {
    TWIN_DEMAND(offered_ == 0 || frame.capture_us >= newestUs(), "frames must be offered in time order");
    if (offered_++ % stride_ != 0) {
      newest_ = std::move(frame);
      return;
    }
    newest_.reset();  // the kept frame is now the newest
    kept_.push_back(std::move(frame));
    if (kept_.size() <= capacity_) return;
    // The frame just kept is dropped when it sits at an odd place; it is still the newest.
    if (kept_.size() % 2 == 0) newest_ = std::move(kept_.back());
    std::vector<Frame> halved;
    for (std::size_t i = 0; i < kept_.size(); i += 2) halved.push_back(std::move(kept_[i]));
    kept_ = std::move(halved);
    stride_ *= 2;
  }

  bool empty() const { return kept_.empty(); }

  /// `count` (>= 2) frames nearest to evenly spaced times from the first frame to the newest, both
  /// included, in time order and none twice (all of them when fewer are held).
  std::vector<const Frame*> evenlySpaced(std::size_t count) const {
    TWIN_DEMAND(count >= 2, "ask for at least two frames");
    const std::vector<const Frame*> all = candidates();
    if (all.size() <= count) return all;
    const double t0 = static_cast<double>(all.front()->capture_us), t1 = static_cast<double>(all.back()->capture_us);
    std::vector<const Frame*> out;
    std::size_t next = 0;  // the first candidate not yet taken
    for (std::size_t k = 0; k < count; ++k) {
      const double target = t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(count - 1);
      // Leave enough candidates for the slots still to fill, so none is taken twice.
      const std::size_t last = all.size() - (count - k);
      std::size_t best = next;
      for (std::size_t i = next; i <= last; ++i)
        if (distance(all[i], target) < distance(all[best], target)) best = i;
      out.push_back(all[best]);
      next = best + 1;
    }
    return out;
  }

  /// The frame nearest to time t (the earlier of two as near); nullptr when none was offered.
  const Frame* nearest(double t_us) const {
    const Frame* best = nullptr;
    for (const Frame* f : candidates())
      if (!best || distance(f, t_us) < distance(best, t_us)) best = f;
    return best;
  }

  TimeUs firstUs() const { return kept_.front().capture_us; }
  TimeUs newestUs() const { return newest_ ? newest_->capture_us : kept_.back().capture_us; }

 private:
  static double distance(const Frame* f, double t_us) {
    const double d = static_cast<double>(f->capture_us) - t_us;
    return d < 0 ? -d : d;
  }
  std::vector<const Frame*> candidates() const {
    std::vector<const Frame*> all;
    for (const Frame& f : kept_) all.push_back(&f);
    if (newest_) all.push_back(&*newest_);
    return all;
  }

  std::size_t capacity_;
  std::vector<Frame> kept_;
  std::optional<Frame> newest_;
  long long offered_ = 0, stride_ = 1;
};

}  // namespace twin
