#pragma once
// `twin calibrate report`: a Markdown file with PNG plots (written into <stem>_plots/ beside it):
// each category's force-compression curves with their Hertz fits, rupture force against early
// stiffness with the fitted regression and its 95 % prediction interval, the leave-one-out table
// against the source's method, and the silicone stress-strain curves with the three hyperelastic
// fits. All files are staged and renamed together, the Markdown last, so it never links a missing plot.
#include <map>
#include <string>
#include <vector>

#include "calibration/calibration_model.h"
#include "calibration/leave_one_out.h"
#include "calibration/squeeze_trial.h"

namespace twin::calibration {

struct ReportInputs {
  const CalibrationModel* model = nullptr;
  const std::vector<SqueezeTrial>* trials = nullptr;
  std::vector<LooCategoryResult> loo;  ///< one per category, at its until-force
  std::string command_line;
  double fit_seconds = 0;
};

/// The plot folder of a report: <stem>_plots/ beside the Markdown file.
std::string reportPlotsFolder(const std::string& markdown_path);

/// Checks, before any work, that the Markdown file and its plot folder can be written
/// (atomic_file.h); InputError naming the path and `option` otherwise.
void checkReportOutputs(const std::string& markdown_path, const std::string& option);

/// Returns the paths of the PNGs written. Nothing is replaced unless every file could be written;
/// quantities not measured (a leave-one-out that predicted nothing) are printed as n/a.
std::vector<std::string> writeCalibrationReport(const std::string& markdown_path, const ReportInputs& in);

}  // namespace twin::calibration
