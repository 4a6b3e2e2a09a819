#pragma once
// The values the Bullet twin needs for a category's catalog entry (issue #6, point 4: "write the
// fitted parameters as a catalog overlay file the twin can load"), mapped through the twin's own
// force-closure law rather than through Hertz.
//
// Per category, ONE noise-free reference squeeze of the declared set-up (twin_squeeze_setup.h:
// the 405-node pole-graded hemisphere of the category's assumed radius and Poisson ratio) at
// kTwinReferenceModulus_Pa, a modulus no trial uses, closed far enough to cover the trials
// (referenceClosure_mm). From its law (twin_contact_law.h, scaled by E), per trial:
//   E_twin          fitTwinContactLaw on the loading curve up to rupture (compliance removed)
//   bruise pressure the law's peak node pressure at the rupture label, at E_twin
// Trials whose compression + twin d_pre exceeds the set-up's closure cap are not mapped (counted),
// as in the replay. The result belongs to that mesh: a catalog object meshed differently (e.g. the
// kiwi's coarse ellipsoid) sees a somewhat different force for the same E.
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "calibration/calibration_model.h"
#include "calibration/catalog_overlay.h"
#include "calibration/squeeze_trial.h"

namespace twin::calibration {

/// Reference modulus of the mapping's squeezes. Similarity in E (twin_contact_law.h) makes the
/// choice immaterial up to Bullet's own deviation from it (E_fit/E 1.2715 at 2.7e5 Pa vs 1.2717 at
/// 1e6 Pa, twin_squeeze_setup.h); it is low so that the stable step needs few substeps. It is the
/// twin recovery test's E_ref, which that test validated over 1.6e5-9e5 Pa.
constexpr double kTwinReferenceModulus_Pa = 3.5e5;

/// One category. `trials` are its trials in the order fitCategoryModel saw them (its curve_fits are
/// reused when they match, else the Hertz fits are redone).
TwinCatalogValues mapCategoryToTwin(const CategoryModel& category, const std::vector<const SqueezeTrial*>& trials,
                                    double reference_E_Pa = kTwinReferenceModulus_Pa);

/// Every category of `model` (one reference squeeze each); `progress` (may be null) gets one line per
/// category with the squeeze's time.
std::map<std::string, TwinCatalogValues> mapModelToTwin(const CalibrationModel& model,
                                                        const std::vector<SqueezeTrial>& trials, std::ostream* progress);

}  // namespace twin::calibration
