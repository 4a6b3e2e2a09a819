#pragma once
// The object-catalog overlay (format twin-catalog-overlay-v1), loaded by the twin through
// sim/catalog_overlay_loader.h. Per category it carries the values the Bullet twin should use:
//   youngs_modulus_Pa              E mapped through the twin's own force-closure law (basis
//                                  twin_contact_law), for the declared squeeze set-up it names
//   damage.contact_pressure_kPa    the bruise threshold in the twin's own measure (peak node
//                                  pressure at the rupture label, at each trial's twin E)
// and, for reference only (the loader never applies them), the Hertz-equivalent values
// (youngs_modulus_hertz_Pa, damage.hertz_peak_pressure_at_rupture_Pa), damping, the rupture-force
// logistics. Why the two differ: docs/calibration.md, "Into the twin". Each value names the data and
// the method it came from; values the data cannot support (damping from quasi-static ramps) are
// written as null with the reason.
#include <map>
#include <string>

#include "calibration/calibration_model.h"

namespace twin::calibration {

/// The twin-mapped values of one category. Computed by calibration/twin/twin_catalog_mapping.h (a
/// Bullet squeeze); plain data here so that twin_calibration stays free of the simulator.
struct TwinCatalogValues {
  Distribution youngs_modulus_Pa;      ///< E_twin over the mapped trials
  Distribution bruise_pressure_kPa;    ///< twin node pressure at the rupture label, at each trial's E_twin
  Distribution twin_over_hertz_E;      ///< E_twin / E_hertz per trial
  int trials_beyond_cap = 0;           ///< not mapped: needed more closure than the set-up simulates
  int trials_failed = 0;               ///< not mapped: the Hertz or the twin-law fit failed
  int trials_implausible = 0;          ///< not mapped: E_twin or the bruise pressure outside what the twin accepts
  double radius_mm = 0, poisson_ratio = 0;
  double reference_E_Pa = 0;           ///< modulus of the noise-free reference squeeze (no trial's)
  double reference_closure_mm = 0;
  int reference_nodes = 0, reference_substeps = 0;
  double reference_wall_s = 0;        ///< reported by `fit`, not written (the file stays reproducible)
  std::string setup;                   ///< the declared mesh and squeeze, in words
};

/// Why a category with `trials` trials has no twin values (v.youngs_modulus_Pa.n == 0): "none of its
/// 1 trials could be mapped to the twin (fits failed: 1, beyond the set-up's closure cap: 0, values
/// outside what the twin accepts: 0); ...".
std::string notMappedReason(const TwinCatalogValues& v, int trials);

/// The overlay text. A category missing from `twin` (no mapping computed: `fit --no-twin-mapping`)
/// gets youngs_modulus_Pa and the damage threshold as null with the reason, so that loading it
/// fails loudly instead of applying Hertz values. A category whose mapping was computed but mapped
/// no trial is left out of `objects` (the twin keeps the catalog's values for it) and listed under
/// `not_mapped` with notMappedReason: one unusable trial of a new category no longer makes the
/// whole overlay unloadable.
std::string formatCatalogOverlay(const CalibrationModel& model, const std::map<std::string, TwinCatalogValues>& twin);
void writeCatalogOverlay(const std::string& path, const CalibrationModel& model,
                         const std::map<std::string, TwinCatalogValues>& twin);

}  // namespace twin::calibration
