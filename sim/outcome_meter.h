#pragma once
// The evaluator's running account of one trial from ground truth: contact peaks, strain and
// volume, and over the hold window the slip in the hand, grip force and contact pressure. At the
// end it declares success, damage (by the object's declared rule) and why a trial failed.
#include <Eigen/Geometry>

#include "sim/episode.h"
#include "sim/ground_truth_observer.h"

namespace twin {

struct ResolvedObject;

class OutcomeMeter {
 public:
  /// `z0_com_m`: the object's centre-of-mass height before the grasp.
  explicit OutcomeMeter(double z0_com_m) : z0_(z0_com_m) {}
  /// One ground-truth sample; X_WT is the tcp pose now; `in_hold` marks the hold window;
  /// `has_strain` says the sample carries the per-tet strain pass.
  void add(const GroundTruthSample& gt, const Eigen::Isometry3d& X_WT, bool in_hold, bool has_strain);
  /// Writes the outcome into `sum`: success needs both pads holding at the end of the hold, a rise
  /// of at least lift_height_m - max_slip_m and slip below max_slip_m.
  void finish(const GraspPlan& plan, const ResolvedObject& object, EpisodeSummary& sum) const;
  /// Whether the runner must end the trial after the step that ended at t_s: on a blow-up, `sum`
  /// becomes a simulation failure with its reason; on a fall off the table, finish() adds the
  /// fall's time to a failure's reason.
  bool endsTrial(const GroundTruthObserver::StepHealth& health, double t_s, EpisodeSummary& sum);

 private:
  double z0_;
  EpisodeSummary acc_;  // the running maxima and the hold's last values
  Eigen::Vector3d p_T_hold_start_ = Eigen::Vector3d::Zero();
  bool hold_started_ = false, held_at_end_ = false;
  double pressure_sum_ = 0, grip_sum_ = 0;
  int hold_samples_ = 0;
  double fell_off_table_s_ = -1;  // < 0: it did not
};

}  // namespace twin
