#include "apps/calibrate_command.h"

// Compiled into `twin` only when the calibration library exists (Ceres found).
#ifdef TWIN_HAVE_CALIBRATION

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "apps/calibrate_inputs.h"
#include "apps/cli_checks.h"
#include "calibration/calibration_model_io.h"
#include "calibration/calibration_pipeline.h"
#include "calibration/catalog_overlay.h"
#include "calibration/csv_table.h"
#include "calibration/data_location.h"
#include "calibration/hyperelastic_fit.h"
#include "calibration/leave_one_out.h"
#include "calibration/report_writer.h"
#include "calibration/trial_log_format.h"
#include "calibration/twin/hertz_check.h"
#include "calibration/twin/trial_replay.h"
#include "calibration/twin/twin_catalog_mapping.h"
#include "calibration/twin/twin_squeeze_setup.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace cal = twin::calibration;
using twin::calibrate_cli::CalibrateArgs;
using twin::calibrate_cli::LoadedData;
using twin::calibrate_cli::loadData;
using twin::calibrate_cli::untilForces;

namespace {

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Runs a handler; user errors go to stderr with exit code 2. Every output location is checked
/// before any work, and every output is staged in a temp file and renamed only once all are
/// written, so a failed run leaves the earlier files as they were.
void guarded(const std::function<void()>& body) {
  try {
    body();
  } catch (const twin::InputError& e) {
    std::cerr << "twin calibrate: " << e.what() << "\n";
    throw CLI::RuntimeError(2);
  } catch (const twin::InvariantError& e) {
    std::cerr << "twin calibrate: internal error: " << e.what() << "\n";
    throw CLI::RuntimeError(4);  // README "Exit codes": 3 is a simulation failure, 4 internal
  }
}

std::vector<cal::LooCategoryResult> runLoo(const std::vector<cal::SqueezeTrial>& trials,
                                           const std::map<std::string, double>& forces) {
  std::vector<cal::LooCategoryResult> out;
  for (const auto& [cat, F] : forces) {
    std::vector<const cal::SqueezeTrial*> list;
    for (const auto& t : trials)
      if (t.category == cat) list.push_back(&t);
    out.push_back(cal::leaveOneOutCategory(list, F));
  }
  return out;
}

std::string defaultOverlayPath(const std::string& model_path) {
  std::filesystem::path p(model_path);
  return (p.parent_path() / (p.stem().string() + ".catalog-overlay.yaml")).string();
}

/// `fit`: the Ceres fits, then the twin mapping of the overlay (one Bullet reference squeeze per
/// category, calibration/twin/twin_catalog_mapping.h), each timed on its own: the fit's < 5 s
/// target (`bench`) is about the fits; the mapping is simulation and is reported separately.
void runFit(const CalibrateArgs& a) {
  const std::string overlay = a.overlay.empty() ? defaultOverlayPath(a.out) : a.overlay;
  twin::checkOutputFile(a.out, "--out");
  twin::checkOutputFile(overlay, "--overlay");
  if (twin::calibrate_cli::samePath(a.out, overlay))
    throw twin::InputError(overlay, "--overlay", "is the same file as --out; expected two different files");
  const auto t0 = std::chrono::steady_clock::now();
  LoadedData d = loadData(a);
  cal::CalibrateOptions o;
  o.node_step_N = a.node_step_N;
  const auto t1 = std::chrono::steady_clock::now();
  cal::CalibrationModel model = cal::fitCalibrationModel(d.trials, d.curves, o);
  model.data_source = d.fruit_dir;
  const auto t2 = std::chrono::steady_clock::now();
  std::map<std::string, cal::TwinCatalogValues> twin_values;
  if (!a.no_twin_mapping) twin_values = cal::mapModelToTwin(model, d.trials, &std::cerr);
  const auto t3 = std::chrono::steady_clock::now();
  twin::StagedFiles outputs;  // both written before either replaces its earlier file
  outputs.stage(a.out, cal::formatCalibrationModel(model));
  outputs.stage(overlay, cal::formatCatalogOverlay(model, twin_values));
  outputs.commit();
  std::cout << "fitted " << d.trials.size() << " trials in " << model.categories.size() << " categories";
  if (model.silicone) std::cout << " and " << model.silicone->materials.size() << " silicone curves";
  std::printf(" in %.2f s (load %.2f s), twin mapping (%zu reference squeezes) %.2f s\nmodel: %s\ncatalog overlay: %s\n",
              seconds(t1, t2), seconds(t0, t1), twin_values.size(), seconds(t2, t3), a.out.c_str(), overlay.c_str());
}

void runPredict(const CalibrateArgs& a) {
  const cal::CalibrationModel model = cal::readCalibrationModel(a.model);
  if (const auto it = model.categories.find(a.category); it != model.categories.end() && !it->second.rupture_nodes.empty()) {
    const double top_N = it->second.rupture_nodes.back().until_force_N;
    if (a.until_force_N > top_N + 1e-9) {
      std::fprintf(stderr,
                   "twin calibrate: warning: --until-force %g N is above the model's last %s node (%g N): the "
                   "prediction uses that node, from the samples before %g N, and extrapolates beyond the forces "
                   "its trials were intact at\n",
                   a.until_force_N, a.category.c_str(), top_N, top_N);
    }
  }
  // Read (and so validate) every file before printing anything: no partial table on error.
  std::ostringstream out;
  out << "file,predicted_rupture_force_N,low_N,high_N\n";
  for (const std::string& f : a.files) {
    const cal::SqueezeTrial t = cal::readAnyTrialFile(f, a.category);
    const cal::RuptureForecast r = cal::predictRupture(model, a.category, t, a.until_force_N);
    char buf[128];
    std::snprintf(buf, sizeof buf, ",%.4f,%.4f,%.4f\n", r.prediction.value_N, r.prediction.low_N, r.prediction.high_N);
    out << f << buf;
  }
  std::cout << out.str();
}

void printLoo(const std::vector<cal::LooCategoryResult>& loo) {
  std::printf("fruit,until_force_N,trials,predicted,mae_ours_N,mae_source_N,mae_mean_N,interval_coverage\n");
  for (const auto& r : loo) {
    // A category with nothing predicted has no error to report: empty fields, not 0.
    std::printf("%s,%.2f,%d,%d,%s,%s,%s,%s\n", r.category.c_str(), r.until_force_N, r.trials, r.predicted,
                cal::csvNumber(r.mae_ours_N, "%.4f").c_str(), cal::csvNumber(r.mae_source_N, "%.4f").c_str(),
                cal::csvNumber(r.mae_mean_N, "%.4f").c_str(), cal::csvNumber(r.interval_coverage, "%.3f").c_str());
  }
}

void runLooCommand(const CalibrateArgs& a) {
  LoadedData d = loadData(a);
  printLoo(runLoo(d.trials, untilForces(a, d.trials)));
}

void runReport(const CalibrateArgs& a, const std::string& command_line) {
  cal::checkReportOutputs(a.out, "--out");
  LoadedData d = loadData(a);
  const std::map<std::string, double> forces = untilForces(a, d.trials);
  const auto t0 = std::chrono::steady_clock::now();
  cal::CalibrateOptions o;
  o.node_step_N = a.node_step_N;
  cal::CalibrationModel model = cal::fitCalibrationModel(d.trials, d.curves, o);
  const double fit_s = seconds(t0, std::chrono::steady_clock::now());
  model.data_source = d.fruit_dir;
  cal::ReportInputs in;
  in.model = &model;
  in.trials = &d.trials;
  in.loo = runLoo(d.trials, forces);
  in.command_line = command_line;
  in.fit_seconds = fit_s;
  const auto plots = cal::writeCalibrationReport(a.out, in);
  printLoo(in.loo);
  std::cout << "report: " << a.out << " (" << plots.size() << " plots)\n";
}

void runBench(const CalibrateArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadedData d = loadData(a);
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("load: %zu trials, %zu tensile curves in %.3f s\n", d.trials.size(), d.curves.size(), seconds(t0, t1));
  cal::CalibrateOptions o;
  o.node_step_N = a.node_step_N;
  double best = 1e9;
  for (int i = 0; i < std::max(1, a.repeat); ++i) {
    const auto s = std::chrono::steady_clock::now();
    const cal::CalibrationModel m = cal::fitCalibrationModel(d.trials, d.curves, o);
    const double dt = seconds(s, std::chrono::steady_clock::now());
    best = std::min(best, dt);
    std::printf("fit all (%zu trials + silicone): %.3f s\n", d.trials.size(), dt);
  }
  const auto s = std::chrono::steady_clock::now();
  runLoo(d.trials, untilForces(a, d.trials));
  std::printf("leave-one-out, all categories: %.3f s\nbest fit time: %.3f s (target < 5 s)\n",
              seconds(s, std::chrono::steady_clock::now()), best);
}

/// `replay`: every selected real trial squeezed again by the Bullet twin with its fitted modulus
/// (calibration/twin/trial_replay.h); per-trial CSV to --out, per-category summary on stdout,
/// progress on stderr.
void runReplay(const CalibrateArgs& a) {
  twin::checkOutputFile(a.out, "--out");
  LoadedData d = loadData(a);
  std::optional<cal::CalibrationModel> model;
  if (!a.model.empty()) model = cal::readCalibrationModel(a.model);
  std::map<std::string, std::vector<const cal::SqueezeTrial*>> by_category;
  for (const auto& t : d.trials) by_category[t.category].push_back(&t);
  std::vector<std::string> wanted;
  std::stringstream ss(a.fruits);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    if (!by_category.count(item)) throw twin::InputError("--fruit", item, "no trials of this category in " + d.fruit_dir);
    wanted.push_back(item);
  }
  if (wanted.empty())
    for (const auto& [name, list] : by_category) wanted.push_back(name);
  const cal::ReplayModulus modulus = a.modulus == "hertz" ? cal::ReplayModulus::hertz : cal::ReplayModulus::twin;
  std::vector<cal::CategoryReplay> results;
  for (const std::string& name : wanted) {
    std::vector<const cal::SqueezeTrial*> list = by_category[name];
    if (a.max_trials > 0 && static_cast<int>(list.size()) > a.max_trials) list.resize(static_cast<std::size_t>(a.max_trials));
    cal::SqueezeGeometry g = cal::defaultSqueezeGeometry(name);
    if (model) {
      auto it = model->categories.find(name);
      if (it == model->categories.end()) throw twin::InputError(a.model, "categories", "has no category '" + name + "'");
      g = it->second.geometry;
    }
    results.push_back(cal::replayCategory(name, list, g, modulus, &std::cerr));
  }
  twin::writeFileAtomically(a.out, cal::formatReplayCsv(results, modulus));
  std::printf("fruit,radius_mm,trials,replayed,reference_E_Pa,median_rms_N,mean_rms_N,p90_rms_N,median_rms_over_peak,"
              "median_E_twin_over_E_hertz,median_twin_pressure_at_rupture_kPa\n");
  for (const auto& c : results) {
    // A fruit with no trial replayed (or no reference squeeze) has no error to report: empty fields.
    auto stat = [&](double v, const char* f) { return cal::csvNumber(c.ok > 0 ? v : cal::kNotMeasured, f); };
    const std::string ref = cal::csvNumber(c.reference_E_Pa > 0 ? c.reference_E_Pa : cal::kNotMeasured, "%.3g");
    std::printf("%s,%.1f,%zu,%d,%s,%s,%s,%s,%s,%s,%s\n", c.category.c_str(), c.geometry.object_radius_mm, c.trials.size(),
                c.ok, ref.c_str(), stat(c.rms_N.median, "%.4f").c_str(), stat(c.rms_N.mean, "%.4f").c_str(),
                stat(c.rms_N.p90, "%.4f").c_str(), stat(c.rms_over_peak.median, "%.4f").c_str(),
                stat(c.twin_over_hertz_E.median, "%.4f").c_str(), stat(c.twin_pressure_at_rupture_kPa.median, "%.4g").c_str());
  }
  std::printf("per-trial replay (modulus: %s): %s\n", cal::toString(modulus).c_str(), a.out.c_str());
}

/// `squeeze-check`: one Bullet squeeze of the declared set-up (or a variant) against Hertz; its closing
/// rate defaults to 10 mm/s, not the replay's 20 mm/s (calibrate_inputs.h).
void runSqueezeCheck(const CalibrateArgs& a) {
  const cal::SqueezeGeometry g{a.radius_mm, a.poisson, "squeeze-check"};
  // Beyond the calibration squeezes' cap the mesh is crushed far past Hertz's range, and a closure
  // near the diameter runs for minutes before failing: refused before the simulation.
  const double cap_mm = cal::maxCalibrationClosure_mm(g);
  if (a.closure_mm > cap_mm + 1e-9) {
    char why[240];
    std::snprintf(why, sizeof why,
                  "expected at most %.1f mm (%.0f %% of the %.1f mm diameter, the most the calibration squeezes "
                  "close), found %g mm",
                  cap_mm, 100 * cal::kMaxClosureOfDiameter, 2 * a.radius_mm, a.closure_mm);
    throw twin::InputError("squeeze-check", "--closure-mm", why);
  }
  cal::SphereSqueezeSpec spec = cal::twinCalibrationSqueeze(g, a.youngs_Pa, a.closure_mm);
  spec.mesh.cells = a.cells;
  spec.mesh.polar_grading = a.polar_grading;
  spec.mesh.depth_grading = a.depth_grading;
  spec.mesh.hemisphere = !a.full_sphere;
  spec.pad_friction = a.pad_friction;
  spec.closure_rate_m_s = a.rate_mm_s * 1e-3;
  if (a.density > 0) spec.material.density_kg_m3 = a.density;
  spec.progress = &std::cerr;
  const cal::HertzCheck check = cal::checkAgainstHertz(spec);
  std::cout << cal::formatHertzCheck(check, spec);
  if (!check.squeeze.finite) {
    // The rows before the blow-up are printed above; what follows them is not a measurement.
    std::cerr << "twin calibrate: simulation failure: the squeeze went non-finite at t = "
              << twin::numberForMessage(check.squeeze.nonfinite_t_s) << " s\n";
    throw CLI::RuntimeError(3);  // README "Exit codes"
  }
}

std::string joinArgs(const std::string& sub, const CalibrateArgs& a) {
  std::string s = "twin calibrate " + sub;
  if (!a.data_dir.empty()) s += " --data " + a.data_dir;
  if (!a.out.empty()) s += " --out " + a.out;
  if (!a.until_force_list.empty()) s += " --until-force " + a.until_force_list;
  return s;
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cal_cmd = app.add_subcommand(
      "calibrate", "Fit object stiffness, damping and damage thresholds from real trial logs (docs/calibration.md)");
  cal_cmd->require_subcommand(1);
  const std::string data_help = "Data folder holding fruit-squeeze/ and silicone-tensile/ (default: $TWIN_DATA_DIR, else " +
                                cal::compiledDefaultDataDir() + ")";

  CLI::App* fit = cal_cmd->add_subcommand(
      "fit", "Fit a calibration model from all trials and write it, plus a catalog overlay with the values mapped "
             "through the twin's own contact law (one Bullet squeeze per category)");
  fit->add_option("--data", args->data_dir, data_help);
  fit->add_option("--out", args->out, "Model file to write (YAML)")->required();
  fit->add_option("--overlay", args->overlay, "Catalog overlay to write (default: <out stem>.catalog-overlay.yaml)");
  fit->add_flag("--no-twin-mapping", args->no_twin_mapping,
                "Skip the twin mapping (one Bullet squeeze per category): the overlay's twin values are then null "
                "and the twin refuses to load it");
  fit->add_option("--trials", args->extra_trials, "Extra labelled trials (twin-trial-v1 or rig-export-v1 files)");
  fit->add_option("--node-step", args->node_step_N, "Spacing of the until-force nodes, N")
      ->check(twin::cli::numberIn(0.05, 50, "N"))
      ->capture_default_str();
  fit->callback([args] { guarded([&] { runFit(*args); }); });

  CLI::App* predict = cal_cmd->add_subcommand(
      "predict", "Predict rupture force from the samples before the force first exceeds F; prints CSV "
                 "file,predicted_rupture_force_N,low_N,high_N (95% prediction interval)");
  predict->add_option("--model", args->model, "Model file written by `twin calibrate fit`")->required();
  predict->add_option("--category", args->category, "Object category in the model, e.g. kiwi")->required();
  predict->add_option("--until-force", args->until_force_N, "Use only samples before the force first exceeds this, N")
      ->required()
      ->check(twin::cli::numberIn(0.01, 1e4, "N"));
  predict->add_option("files", args->files, "Trial files (fruit-squeeze, twin-trial-v1 or rig-export-v1)")->required();
  predict->callback([args] { guarded([&] { runPredict(*args); }); });

  CLI::App* loo = cal_cmd->add_subcommand(
      "loo", "Leave-one-out rupture prediction error per category: ours vs the source's method vs the mean");
  loo->add_option("--data", args->data_dir, data_help);
  loo->add_option("--until-force", args->until_force_list,
                  "F per category, e.g. kiwi=1,banana=4,mango=6 (default: largest multiple of 0.5 N below the "
                  "category's lowest labelled rupture)");
  loo->callback([args] { guarded([&] { runLooCommand(*args); }); });

  CLI::App* report = cal_cmd->add_subcommand("report", "Fit, run leave-one-out, write a Markdown report with PNG plots");
  report->add_option("--data", args->data_dir, data_help);
  report->add_option("--out", args->out, "Markdown file to write; plots go to <stem>_plots/ beside it")->required();
  report->add_option("--until-force", args->until_force_list, "F per category for the leave-one-out table");
  report->callback([args] { guarded([&] { runReport(*args, joinArgs("report", *args)); }); });

  CLI::App* bench = cal_cmd->add_subcommand("bench", "Time loading and fitting all trials (target: fit < 5 s)");
  bench->add_option("--data", args->data_dir, data_help);
  bench->add_option("--repeat", args->repeat, "Number of timed fits")
      ->check(twin::cli::integerIn(1, 1000, "an integer in [1, 1000]"))
      ->capture_default_str();
  bench->callback([args] { guarded([&] { runBench(*args); }); });

  CLI::App* replay = cal_cmd->add_subcommand(
      "replay", "Squeeze each real trial's fitted object in the Bullet twin and compare force-compression curves "
                "(per-trial CSV to --out, per-fruit RMS summary on stdout)");
  replay->add_option("--data", args->data_dir, data_help);
  replay->add_option("--model", args->model, "Model file from `twin calibrate fit`: take each fruit's geometry from it");
  replay->add_option("--fruit", args->fruits, "Categories to replay, e.g. kiwi,mango (default: all)");
  replay->add_option("--trials", args->max_trials, "Replay the first N trials of each fruit in trials.csv order (default: all)")
      ->check(twin::cli::integerIn(1, 1000000, "an integer in [1, 1000000]"));
  replay->add_option("--modulus", args->modulus,
                     "twin: E fitted against the twin's own contact law (default); hertz: the Hertz-mapped E of the catalog")
      ->check(CLI::IsMember({"twin", "hertz"}));
  replay->add_option("--out", args->out, "Per-trial CSV to write")->required();
  replay->callback([args] { guarded([&] { runReplay(*args); }); });

  CLI::App* check = cal_cmd->add_subcommand(
      "squeeze-check", "One Bullet squeeze of a sphere between two flat pads against Hertz (defaults: the mesh, "
                       "material and pads the replay and the twin recovery test use, closed by 3 mm at 10 mm/s, "
                       "where the replay closes at 20 mm/s)");
  // Ranges: the scenario's for the material (README, "Scenario files"), a few millimetres to a melon for
  // the radius, and mesh and speed limits inside which one squeeze ends within minutes.
  check->add_option("--radius-mm", args->radius_mm, "Sphere radius, mm")
      ->check(twin::cli::numberIn(1, 250, "mm"))->capture_default_str();
  check->add_option("--modulus-Pa", args->youngs_Pa, "Young's modulus, Pa")
      ->check(twin::cli::numberIn(1e2, 1e10, "Pa"))->capture_default_str();
  check->add_option("--poisson", args->poisson, "Poisson ratio")
      ->check(twin::cli::numberIn(0, 0.49, ""))->capture_default_str();
  check->add_option("--closure-mm", args->closure_mm,
                    "Closure at the end of the ramp (both contacts), mm; at most 20 % of the diameter")
      ->check(twin::cli::numberIn(0.01, 100, "mm"))->capture_default_str();
  check->add_option("--cells", args->cells, "Cells across the underlying cube-sphere (even)")
      ->check(twin::cli::integerIn(4, 24, "an even integer in [4, 24]"))->capture_default_str();
  check->add_option("--polar-grading", args->polar_grading, "Surface spacing at the poles relative to uniform")
      ->check(twin::cli::numberIn(0.05, 1, ""))->capture_default_str();
  check->add_option("--depth-grading", args->depth_grading, "Thinning of the surface layer at the poles")
      ->check(twin::cli::numberIn(0, 0.95, ""))->capture_default_str();
  check->add_flag("--full", args->full_sphere, "Simulate the full sphere instead of the hemisphere on its mirror plane");
  check->add_option("--pad-friction", args->pad_friction, "Pad friction coefficient")
      ->check(twin::cli::numberIn(0, 5, ""))->capture_default_str();
  check->add_option("--density", args->density, "Density, kg/m^3 (default: the replay's 4000, mass scaling)")
      ->check(twin::cli::numberIn(1, 2e4, "kg/m^3"));  // no default shown: 0 stands for the set-up's 4000
  check->add_option("--rate-mm-s", args->rate_mm_s, "Closing speed, mm/s (default 10; the replay's squeezes close at 20)")
      ->check(twin::cli::numberIn(0.1, 1000, "mm/s"))
      ->capture_default_str();
  check->callback([args] { guarded([&] { runSqueezeCheck(*args); }); });
}

#endif  // TWIN_HAVE_CALIBRATION
