#pragma once
// Ground truth of a trial, for the evaluator only (never for the controller): the object's pose,
// per-finger contact force and patch, contact pressure, indentation, strain and volume, energy,
// and blow-up detection (NaN, runaway energy, escaped nodes), which is reported as a simulation
// failure and never counted as a success.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/enclosed_volume.h"
#include "sim/node_contacts.h"

class btCollisionObject;

namespace twin {

class SoftBody;

struct ContactSample {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  ///< total force of this finger's pad on the object (N)
  int nodes = 0;                                     ///< contacting nodes
  double patch_area_mm2 = 0;                         ///< tributary surface area of the contacting nodes
  double peak_pressure_kPa = 0;                      ///< largest node force / tributary area
  double indentation_mm = 0;                         ///< deepest inward surface displacement under the pad
};

struct GroundTruthSample {
  double t_s = 0;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  ///< best-fit rigid pose of the object (Kabsch)
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();
  ContactSample finger[2];
  double table_force_N = 0;            ///< normal force of the table on the object
  double kinetic_energy_J = 0;
  double elastic_energy_J = 0;
  double max_principal_strain = 0;     ///< largest |principal Green strain| over tets
  double max_tensile_strain = 0;       ///< largest positive principal Green strain over tets
  double max_compressive_strain = 0;   ///< largest 1 - (smallest principal stretch) over tets
  /// Largest von Mises stress over tets (kPa), from the Green strain through the small-strain
  /// linear-elastic law sigma = 2 G E + lambda tr(E) I: a summary, not the Neo-Hookean stress.
  double max_von_mises_kPa = 0;
  /// Current / rest volume enclosed by the outer surface: material plus cavity, an open cavity
  /// capped at its rim (sim/enclosed_volume.h); for a solid body, its material volume ratio.
  double volume_ratio = 1;
};

class GroundTruthObserver {
 public:
  /// `pads` are the two finger pads' colliders; `table` the support.
  GroundTruthObserver(const SoftBody& object, const btCollisionObject* pad_left, const btCollisionObject* pad_right,
                      const btCollisionObject* table);
  /// Takes a sample from the world's last step; `strain` adds the per-tet strain pass (costlier).
  GroundTruthSample sample(double t_s, const std::vector<NodeContact>& contacts, bool strain) const;
  /// What the runners check after every step (OutcomeMeter::endsTrial ends the trial on either).
  struct StepHealth {
    /// Why the simulation failed, empty if it did not: NaN or runaway energy in the object, a node
    /// 2 m from its start or 5 cm below the table top (unless the whole object fell off), or a
    /// non-finite pad pose (the robot's state went NaN).
    std::string blow_up;
    /// The object's centre of mass is below the table's top and outside its footprint: it slid or
    /// was pushed off the edge and is falling. A physical outcome, a failed grasp, not a blow-up.
    /// Never without a table.
    bool fell_off_table = false;
  };
  StepHealth checkStep() const;

 private:
  bool fellOffTable() const;
  std::string blowUpReason(bool fell_off_table) const;
  Eigen::Isometry3d fitPose() const;
  const SoftBody& object_;
  const btCollisionObject* pads_[2];
  const btCollisionObject* table_;
  std::vector<double> tributary_area_m2_;  // per node, a third of each adjacent rest surface triangle
  std::vector<Eigen::Matrix3d> Dm_inv_;    // per tet, inverse rest edge matrix
  EnclosedVolume enclosed_;
  double rest_volume_m3_ = 0;              // enclosed by the outer surface at rest
  double energy_limit_J_ = 0;
  double shear_modulus_Pa_ = 0, lame_lambda_Pa_ = 0;
  Eigen::Vector3d rest_centroid_O_ = Eigen::Vector3d::Zero();
};

}  // namespace twin
