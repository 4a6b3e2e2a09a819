#pragma once
// Plausible ranges of the columns of a squeeze log (fruit-squeeze, twin-trial-v1, rig-export-v1).
// The readers accept any finite number, and a value such as -1e308 N then went into the Ceres fits,
// whose covariance crashed on the non-finite Jacobian (found by a fuzz of the rig-export reader,
// 2026-12-13). The bounds are wide, a factor of ten or more past what a gripper and a wrist sensor
// measure, so that they catch unit mix-ups and corrupt cells, never a real trial.
#include "calibration/csv_table.h"

namespace twin::calibration {

/// Throws an InputError naming the file, the line, the column and its range for the first value
/// of a known squeeze column (those present in `t`) outside its range.
void requirePlausibleSqueezeColumns(const NumericTable& t);

}  // namespace twin::calibration
