#include "core/message_checks.h"

#include <cmath>
#include <utility>

namespace twin {

std::string nonFiniteField(const WrenchMsg& m) {
  if (!m.force_S_N.allFinite()) return "force_S_N";
  if (!m.torque_S_Nm.allFinite()) return "torque_S_Nm";
  return "";
}

std::string nonFiniteField(const TactileMsg& m) {
  const std::pair<const char*, double> scalars[] = {{"contact_area_mm2", m.contact_area_mm2},
                                                    {"normal_force_estimate_N", m.normal_force_estimate_N},
                                                    {"max_indentation_mm", m.max_indentation_mm},
                                                    {"slip_indicator", m.slip_indicator}};
  for (const auto& [name, value] : scalars)
    if (!std::isfinite(value)) return name;
  if (!m.contact_centroid_mm.allFinite()) return "contact_centroid_mm";
  if (!m.mean_shear_mm.allFinite()) return "mean_shear_mm";
  for (const Eigen::Vector4f& marker : m.markers)
    if (!marker.allFinite()) return "markers";
  return "";
}

}  // namespace twin
