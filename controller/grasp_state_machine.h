#pragma once
// The grasp's state machine: perceive, pre-grasp above the chosen grasp, approach, contact
// (close until both pads touch), load to f_d, lift, hold and transport, place, release, retreat.
// A failure while the object is in the hand (slip beyond the limit or lost contact), or no contact
// when closing, leads to ONE regrasp (open, back off, perceive again); a second failure, a
// timeout or no object ends in kFailed. Every transition is recorded with its time and reason in a
// fixed ring buffer the runner can log. Pure logic over GraspObservations, so it is tested with
// scripted sequences; the controller computes the observations from its sensors.
#include <array>

#include "core/time.h"

namespace twin {

enum class GraspState {
  kPerceive, kPreGrasp, kApproach, kContact, kLoad, kLift, kHoldTransport, kPlace, kRelease, kRetreat,
  kRegrasp, kDone, kFailed
};
constexpr int kNumGraspStates = 13;
const char* graspStateName(GraspState s);
/// The states in which the fingers carry the object: load to place.
inline bool holdsObject(GraspState s) {
  return s == GraspState::kLoad || s == GraspState::kLift || s == GraspState::kHoldTransport || s == GraspState::kPlace;
}

struct GraspObservations {
  bool object_perceived = false;  ///< perception has a grasp candidate
  bool at_target = false;         ///< the reference segment ended and the tcp is near it
  bool contact_any = false, contact_both = false;
  bool force_reached = false;     ///< grip force settled at f_d
  bool slip_failure = false;      ///< slip beyond the limit
  bool contact_lost = false;      ///< the object left the hand
  bool gripper_open = false;
  bool placed = false;            ///< the object is supported by the table again
};

struct StateMachineSettings {
  double hold_s = 2.0;
  int max_regrasps = 1;
  bool regrasp_enabled = true;
  /// Per-state timeouts (s), indexed by GraspState; <= 0 means none.
  std::array<double, kNumGraspStates> timeout_s{{3.0, 10.0, 10.0, 4.0, 3.0, 8.0, 0.0, 10.0, 2.0, 6.0, 10.0, 0.0, 0.0}};
};

struct TransitionRecord {
  TimeUs t_us = 0;
  GraspState from = GraspState::kPerceive, to = GraspState::kPerceive;
  const char* reason = "";  ///< a string literal
};

/// Fixed-capacity log: the newest kCapacity transitions (oldest overwritten).
class TransitionLog {
 public:
  static constexpr int kCapacity = 64;
  void clear() { count_ = 0; }
  void push(const TransitionRecord& r) { buffer_[count_ % kCapacity] = r; ++count_; }
  /// Number stored (<= kCapacity); total() counts the overwritten ones too.
  int size() const { return count_ < kCapacity ? count_ : kCapacity; }
  int total() const { return count_; }
  /// i = 0 is the oldest stored.
  const TransitionRecord& at(int i) const { return buffer_[(count_ - size() + i) % kCapacity]; }

 private:
  std::array<TransitionRecord, kCapacity> buffer_{};
  int count_ = 0;
};

class GraspStateMachine {
 public:
  void reset(const StateMachineSettings& settings, TimeUs now_us);
  /// One evaluation; returns the (possibly new) state.
  GraspState step(TimeUs now_us, const GraspObservations& obs);
  GraspState state() const { return state_; }
  /// True if the last step() (or reset()) entered the current state.
  bool justEntered() const { return just_entered_; }
  TimeUs stateEntered_us() const { return entered_us_; }
  int regrasps() const { return regrasps_; }
  bool finished() const { return state_ == GraspState::kDone || state_ == GraspState::kFailed; }
  const TransitionLog& log() const { return log_; }
  /// Force a transition (e.g. a controller-level fault); recorded like any other.
  void transition(TimeUs now_us, GraspState to, const char* reason);

 private:
  void failOrRegrasp(TimeUs now_us, const char* reason);
  StateMachineSettings settings_;
  GraspState state_ = GraspState::kPerceive;
  TimeUs entered_us_ = 0;
  bool just_entered_ = true;
  int regrasps_ = 0;
  TransitionLog log_;
};

}  // namespace twin
