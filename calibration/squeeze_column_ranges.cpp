#include "calibration/squeeze_column_ranges.h"

#include <string>

#include "core/error.h"

namespace twin::calibration {
namespace {

struct ColumnRange {
  const char* name;
  double lo, hi;
  const char* what;  // the quantity and its unit, for the message
};

// Forces: grippers and wrist sensors measure up to a few hundred newtons. Apertures and positions:
// a gripper opens to at most a few hundred millimetres; a value past a metre is most likely metres
// or micrometres written as millimetres. Time: any clock, up to 300 years of seconds.
constexpr ColumnRange kRanges[] = {
    {"t_s", -1e10, 1e10, "a time in seconds"},
    {"force_N", -1e4, 1e4, "a squeeze force in newtons"},
    {"goal_force_N", -1e4, 1e4, "a force goal in newtons"},
    {"gelsight_force_N", -1e4, 1e4, "a squeeze force in newtons"},
    {"gripper_force_N", -1e4, 1e4, "a squeeze force in newtons"},
    {"tactile_force_N", -1e4, 1e4, "a squeeze force in newtons"},
    {"position_mm", -1e3, 1e3, "a position in millimetres"},
    {"gripper_aperture_mm", -1e3, 1e3, "an aperture in millimetres"},
    {"ft_fx_N", -1e4, 1e4, "a wrist force in newtons"},
    {"ft_fy_N", -1e4, 1e4, "a wrist force in newtons"},
    {"ft_fz_N", -1e4, 1e4, "a wrist force in newtons"},
    {"ft_tx_Nm", -1e3, 1e3, "a wrist torque in newton metres"},
    {"ft_ty_Nm", -1e3, 1e3, "a wrist torque in newton metres"},
    {"ft_tz_Nm", -1e3, 1e3, "a wrist torque in newton metres"},
};

}  // namespace

void requirePlausibleSqueezeColumns(const NumericTable& t) {
  for (const ColumnRange& r : kRanges) {
    if (!t.has(r.name)) continue;
    const std::vector<double>& values = t.column(r.name);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] >= r.lo && values[i] <= r.hi) continue;
      throw InputError(t.file, r.name,
                       "line " + std::to_string(t.line_of_row[i]) + ": " + numberForMessage(values[i]) + " is outside [" +
                           numberForMessage(r.lo) + ", " + numberForMessage(r.hi) + "]; expected " + r.what);
    }
  }
}

}  // namespace twin::calibration
