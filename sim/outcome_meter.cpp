#include "sim/outcome_meter.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "sim/damage_model.h"
#include "sim/grasp_scene.h"

namespace twin {

void OutcomeMeter::add(const GroundTruthSample& gt, const Eigen::Isometry3d& X_WT, bool in_hold, bool has_strain) {
  for (const auto& f : gt.finger) {
    acc_.peak_contact_pressure_kPa = std::max(acc_.peak_contact_pressure_kPa, f.peak_pressure_kPa);
    acc_.max_indentation_mm = std::max(acc_.max_indentation_mm, f.indentation_mm);
  }
  if (has_strain) {
    acc_.max_principal_strain = std::max(acc_.max_principal_strain, gt.max_principal_strain);
    acc_.max_tensile_strain = std::max(acc_.max_tensile_strain, gt.max_tensile_strain);
    acc_.max_compressive_strain = std::max(acc_.max_compressive_strain, gt.max_compressive_strain);
    acc_.min_volume_ratio = std::min(acc_.min_volume_ratio, gt.volume_ratio);
    acc_.max_von_mises_kPa = std::max(acc_.max_von_mises_kPa, gt.max_von_mises_kPa);
  }
  if (!in_hold) return;
  const Eigen::Vector3d p_T = X_WT.inverse() * gt.com_W;
  if (!hold_started_) p_T_hold_start_ = p_T, hold_started_ = true;
  acc_.slip_m = std::max(acc_.slip_m, (p_T - p_T_hold_start_).norm());
  double normal = 0, area = 0;
  for (const auto& f : gt.finger) {
    normal += f.force_W.norm();
    area += f.patch_area_mm2;
  }
  if (area > 0) pressure_sum_ += normal / (area * 1e-6) * 1e-3;
  grip_sum_ += normal / 2;
  ++hold_samples_;
  held_at_end_ = gt.finger[0].nodes > 0 && gt.finger[1].nodes > 0;
  acc_.lift_height_m = gt.com_W.z() - z0_;
}

bool OutcomeMeter::endsTrial(const GroundTruthObserver::StepHealth& health, double t_s, EpisodeSummary& sum) {
  if (!health.blow_up.empty()) {
    sum.sim_failure = true;
    sum.failure_reason = "simulation failure at t = " + std::to_string(t_s) + " s: " + health.blow_up;
    return true;
  }
  if (health.fell_off_table) {  // nothing below the table catches it
    fell_off_table_s_ = t_s;
    return true;
  }
  return false;
}

void OutcomeMeter::finish(const GraspPlan& plan, const ResolvedObject& object, EpisodeSummary& sum) const {
  sum.peak_contact_pressure_kPa = acc_.peak_contact_pressure_kPa;
  sum.max_indentation_mm = acc_.max_indentation_mm;
  sum.max_principal_strain = acc_.max_principal_strain;
  sum.max_tensile_strain = acc_.max_tensile_strain;
  sum.max_compressive_strain = acc_.max_compressive_strain;
  sum.min_volume_ratio = acc_.min_volume_ratio;
  sum.max_von_mises_kPa = acc_.max_von_mises_kPa;
  // Slip is measured over the hold: a trial that never reached it has none (NaN, null in the summary).
  sum.slip_m = hold_started_ ? acc_.slip_m : std::numeric_limits<double>::quiet_NaN();
  // So is the lift, its rise at the end of the hold: 0 would read as "not lifted".
  sum.lift_height_m = hold_started_ ? acc_.lift_height_m : std::numeric_limits<double>::quiet_NaN();
  if (hold_samples_ > 0) {
    sum.mean_contact_pressure_kPa = pressure_sum_ / hold_samples_;
    sum.mean_grip_force_N = grip_sum_ / hold_samples_;
  }
  if (object.has_damage_rule) {
    DamageEvidence e;
    e.peak_contact_pressure_kPa = sum.peak_contact_pressure_kPa;
    e.max_principal_strain = sum.max_tensile_strain;
    e.max_compressive_strain = sum.max_compressive_strain;
    e.volume_loss_fraction = 1.0 - sum.min_volume_ratio;
    e.max_indentation_mm = sum.max_indentation_mm;
    const DamageVerdict v = evaluateDamage(object.damage_rule, object.damage_thresholds, e);
    sum.damage_evaluated = true;
    sum.damaged = v.damaged;
    sum.damage_rule = v.rule_fired.empty() ? std::string(toString(object.damage_rule)) : v.rule_fired;
    sum.damage_margin = v.margin;
  }
  if (sum.sim_failure) return;  // never a success, whatever was measured before the blow-up
  const double need = plan.lift_height_m - plan.max_slip_m;
  sum.success = held_at_end_ && sum.lift_height_m >= need && sum.slip_m < plan.max_slip_m;
  if (sum.success) return;
  if (!hold_started_) sum.failure_reason = "never reached the hold";
  else if (!held_at_end_) sum.failure_reason = "object not held by both pads at the end of the hold";
  else if (sum.lift_height_m < need)
    sum.failure_reason = "lifted " + std::to_string(sum.lift_height_m) + " m < " + std::to_string(need) + " m";
  else sum.failure_reason = "slip " + std::to_string(sum.slip_m) + " m >= " + std::to_string(plan.max_slip_m) + " m";
  if (fell_off_table_s_ >= 0) {
    char when[64];
    std::snprintf(when, sizeof when, "; the object fell off the table at t = %.3f s", fell_off_table_s_);
    sum.failure_reason += when;
  }
}

}  // namespace twin
