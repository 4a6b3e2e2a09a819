#pragma once
// Applies a catalog overlay (format twin-catalog-overlay-v1, written by `twin calibrate fit`,
// docs/calibration.md) to a loaded ObjectCatalog: for each category it lists, the nominal Young's
// modulus (and its per-trial range) and the threshold of the damage criterion it gives replace the
// catalog's. Only the values fitted for the twin are applied:
//   objects.<name>.youngs_modulus_Pa.value       E mapped through the twin's own contact law; the file
//                                                must say so (basis: twin_contact_law), so that an
//                                                older overlay carrying Hertz E is refused, not used
//   objects.<name>.youngs_modulus_Pa.p10 / p90   become the range the per-trial draw takes; without
//                                                them the catalog's range is scaled with the nominal
//   objects.<name>.damage.<criterion>.value      e.g. contact_pressure_kPa for bruise_pressure; the
//                                                criterion must belong to the category's rule
// The Hertz-equivalent fields, damping, Poisson ratio and the materials section are reference data
// and are read for nothing but their names (a misspelt key is an error, as in the catalog itself).
// Every problem is an InputError naming the overlay file and the field, e.g.
// "objects.kiwi.youngs_modulus_Pa.value", and what was expected; nothing is applied then.
#include <string>
#include <vector>

#include "sim/object_catalog.h"

namespace twin {

/// What an overlay may set (the catalog's own bounds, sim/object_catalog.cpp): E in
/// [kOverlayMinModulus_Pa, kOverlayMaxModulus_Pa], a contact-pressure threshold in
/// (0, kOverlayMaxPressure_kPa], any other threshold in (0, kOverlayMaxOtherThreshold]. The fit
/// (calibration/twin/twin_catalog_mapping.h) leaves out trials whose values fall outside.
inline constexpr double kOverlayMinModulus_Pa = 100, kOverlayMaxModulus_Pa = 1e10;
inline constexpr double kOverlayMaxPressure_kPa = 1e4, kOverlayMaxOtherThreshold = 50;

/// Applies the overlay file at `path`; returns the names of the categories it changed.
std::vector<std::string> applyCatalogOverlay(ObjectCatalog& catalog, const std::string& path);
/// The same from YAML text; `origin` names it in errors.
std::vector<std::string> applyCatalogOverlayText(ObjectCatalog& catalog, const std::string& yaml_text,
                                                 const std::string& origin);
/// loadObjectCatalog(catalog_path) with the overlay at `overlay_path` applied (none when empty).
ObjectCatalog loadObjectCatalogWithOverlay(const std::string& catalog_path, const std::string& overlay_path);

}  // namespace twin
