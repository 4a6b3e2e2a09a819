#pragma once
// The inputs of `twin calibrate` (apps/calibrate_command.cpp): its options, the data they name and
// the checks made on them before any work, so that a wrong path or value fails at once with a
// message naming the file or option, the field and what was expected (InputError, exit code 2).
#ifdef TWIN_HAVE_CALIBRATION

#include <map>
#include <string>
#include <vector>

#include "calibration/hyperelastic_fit.h"
#include "calibration/squeeze_trial.h"

namespace twin::calibrate_cli {

struct CalibrateArgs {
  std::string data_dir;
  std::string out;
  std::string overlay;
  std::string model;
  std::string category;
  double until_force_N = 0;
  std::string until_force_list;  // "kiwi=1,banana=4"
  std::vector<std::string> files;
  std::vector<std::string> extra_trials;
  double node_step_N = 0.5;
  int repeat = 3;
  std::string fruits;           // replay: "kiwi,mango" (empty: every category)
  int max_trials = 0;           // replay: first N trials per category in trials.csv order (0: all)
  std::string modulus = "twin"; // replay: which E goes into the simulated squeeze
  bool no_twin_mapping = false; // fit: skip the Bullet reference squeezes (the overlay then cannot be loaded)
  // squeeze-check: one simulated squeeze against Hertz. density 0 keeps the declared set-up's
  // 4000 kg/m^3 (twin_squeeze_setup.h); the closing rate defaults to 10 mm/s, where the docs' mesh
  // table was measured, not to the replay's 20 mm/s.
  double radius_mm = 25.0, youngs_Pa = 2.7e5, density = 0, poisson = 0.3, closure_mm = 3.0, pad_friction = 0.8, rate_mm_s = 10.0;
  int cells = 8;
  double polar_grading = 0.3, depth_grading = 0.6;
  bool full_sphere = false;
};

struct LoadedData {
  std::string fruit_dir;
  std::vector<calibration::SqueezeTrial> trials;
  std::vector<calibration::TensileCurve> curves;
};

/// The real trials (and the --trials extras, and the silicone curves when present). A data folder
/// that does not exist, one that is a plain file, and one without fruit-squeeze/trials.csv are told
/// apart, naming where the folder came from (--data, TWIN_DATA_DIR or the compiled-in default).
LoadedData loadData(const CalibrateArgs& a);

/// F per category: the --until-force list (each category once, a finite force > 0, a category with
/// trials), else the largest multiple of 0.5 N strictly below the category's lowest labelled
/// rupture force, so every trial is still intact at F.
std::map<std::string, double> untilForces(const CalibrateArgs& a, const std::vector<calibration::SqueezeTrial>& trials);

/// True when the two paths name the same file (after making them absolute and normal).
bool samePath(const std::string& a, const std::string& b);

}  // namespace twin::calibrate_cli

#endif  // TWIN_HAVE_CALIBRATION
