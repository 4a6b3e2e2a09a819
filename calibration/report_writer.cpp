#include "calibration/report_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "calibration/calibration_pipeline.h"
#include "calibration/png_plot.h"
#include "calibration/stiffness_fit.h"
#include "core/error.h"

namespace twin::calibration {
namespace {

std::string fmt(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string fixed(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "n/a";  // not measured (e.g. a leave-one-out that predicted nothing)
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// At most `n` trials, evenly spread, so a plot of 62 curves stays readable.
std::vector<const SqueezeTrial*> spread(const std::vector<const SqueezeTrial*>& all, std::size_t n) {
  if (all.size() <= n) return all;
  std::vector<const SqueezeTrial*> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(all[i * (all.size() - 1) / (n - 1)]);
  return out;
}

std::string plotCurves(StagedFiles& staged, const std::string& dir, const std::string& name, const CategoryModel& cat,
                       const std::vector<const SqueezeTrial*>& trials) {
  PlotFigure fig(720, 480, name + ": force vs compression (pads removed), data + Hertz fit", "compression mm",
                 "force N");
  const auto shown = spread(trials, 8);
  int color = 0;
  for (const SqueezeTrial* t : shown) {
    const LoadingCurve c = thinCurve(objectLoadingCurve(loadingUntilRupture(*t)), 400);
    const Rgb col = seriesColor(color++);
    fig.addPoints(c.compression_mm, c.force_N, col, 0);
    for (const TrialCurveFits& f : cat.curve_fits) {
      if (f.file != t->file || !f.hertz_free.ok) continue;
      std::vector<double> x, y;
      for (double d : c.compression_mm) {
        x.push_back(d);
        y.push_back(f.hertz_free.predict_N(d));
      }
      fig.addLine(x, y, col, 2);
    }
  }
  const std::string file = name + "_force_compression.png";
  staged.stage((std::filesystem::path(dir) / file).string(), fig.encodePng());
  return file;
}

std::string plotRupture(StagedFiles& staged, const std::string& dir, const std::string& name, const RuptureNode& node,
                        const std::vector<const SqueezeTrial*>& trials, const LooCategoryResult* loo) {
  const RuptureRegression& r = node.regression;
  const std::string xname = r.feature == "linear_stiffness" ? "k_lin N/mm (before F)" : "k_H N/mm^1.5 (before F)";
  PlotFigure fig(720, 480, name + ": rupture vs early stiffness, F = " + fixed(node.until_force_N, 1) + " N",
                 xname, "rupture force N");
  std::vector<double> xs, ys;
  std::vector<RuptureFeatures> feats;
  for (const SqueezeTrial* t : trials) {
    if (!t->rupture_force_N || *t->rupture_force_N <= node.until_force_N) continue;
    const RuptureFeatures f = featuresBefore(*t, node.until_force_N);
    if (!f.ok) continue;
    xs.push_back(r.feature == "linear_stiffness" ? f.k_lin_N_per_mm : f.k_hertz);
    ys.push_back(*t->rupture_force_N);
    feats.push_back(f);
  }
  if (xs.empty()) return "";
  double lo = xs[0], hi = xs[0];
  for (double v : xs) lo = std::min(lo, v), hi = std::max(hi, v);
  std::vector<double> gx, gy, glo, ghi;
  for (int i = 0; i <= 60; ++i) {
    RuptureFeatures f;
    f.ok = true;
    const double v = lo + (hi - lo) * i / 60.0;
    f.k_lin_N_per_mm = v;
    f.k_hertz = r.feature == "linear_stiffness" ? 1.0 : std::max(v, 1e-9);
    const RupturePrediction p = r.predict(f);
    gx.push_back(v);
    gy.push_back(p.value_N);
    glo.push_back(p.low_N);
    ghi.push_back(p.high_N);
  }
  fig.addPoints(xs, ys, seriesColor(0), 2, "trials");
  fig.addLine(gx, gy, seriesColor(1), 2, "fit: " + r.feature);
  fig.addLine(gx, glo, seriesColor(2), 1, "95% prediction interval");
  fig.addLine(gx, ghi, seriesColor(2), 1);
  if (loo != nullptr && std::abs(loo->until_force_N - node.until_force_N) < 1e-9) {
    // Leave-one-out predictions with their intervals, at the same x as the trial.
    std::vector<double> px, py, plo, phi;
    std::size_t k = 0;
    for (const SqueezeTrial* t : trials) {
      if (!t->rupture_force_N || *t->rupture_force_N <= node.until_force_N) continue;
      const RuptureFeatures f = featuresBefore(*t, node.until_force_N);
      if (!f.ok) continue;
      for (const LooTrialResult& lr : loo->results) {
        if (lr.file != t->file || !lr.predicted) continue;
        px.push_back(xs[k]);
        py.push_back(lr.ours.value_N);
        plo.push_back(lr.ours.low_N);
        phi.push_back(lr.ours.high_N);
      }
      ++k;
    }
    fig.addIntervals(px, plo, phi, Rgb{190, 190, 190});
    fig.addPoints(px, py, seriesColor(3), 1, "leave-one-out prediction");
  }
  const std::string file = name + "_rupture_vs_stiffness.png";
  staged.stage((std::filesystem::path(dir) / file).string(), fig.encodePng());
  return file;
}

std::string plotSilicone(StagedFiles& staged, const std::string& dir, const SiliconeMaterialFit& m,
                         const TensileCurve* curve) {
  PlotFigure fig(480, 340, m.material + ": tensile fits", "engineering strain", "eng. stress MPa");
  if (curve != nullptr) {
    std::vector<double> x, y;
    const double limit = std::max(m.yeoh.max_strain, 1e-3) * 1.5;
    for (std::size_t i = 0; i < curve->engineering_strain.size(); ++i) {
      if (curve->engineering_strain[i] > limit) break;
      x.push_back(curve->engineering_strain[i]);
      y.push_back(curve->engineering_stress_MPa[i]);
    }
    fig.addPoints(x, y, Rgb{120, 120, 120}, 0, "data");
    int c = 0;
    for (const HyperelasticFit* f : {&m.neo_hookean, &m.mooney_rivlin, &m.yeoh}) {
      std::vector<double> fy;
      for (double e : x) fy.push_back(f->stress_MPa(e));
      fig.addLine(x, fy, seriesColor(c++), 2, modelName(f->model));
    }
  }
  std::string stem = m.material;
  for (char& ch : stem)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  const std::string file = "silicone_" + stem + ".png";
  staged.stage((std::filesystem::path(dir) / file).string(), fig.encodePng());
  return file;
}

std::string plotsFolderName(const std::string& markdown_path) {
  return std::filesystem::path(markdown_path).stem().string() + "_plots";
}

}  // namespace

std::string reportPlotsFolder(const std::string& markdown_path) {
  return (std::filesystem::path(markdown_path).parent_path() / plotsFolderName(markdown_path)).string();
}

void checkReportOutputs(const std::string& markdown_path, const std::string& option) {
  checkOutputFile(markdown_path, option);
  checkOutputFolder(reportPlotsFolder(markdown_path), option.empty() ? option : option + " (its <stem>_plots/ folder)");
}

std::vector<std::string> writeCalibrationReport(const std::string& markdown_path, const ReportInputs& in) {
  namespace fs = std::filesystem;
  TWIN_DEMAND(in.model != nullptr, "report needs a model");
  checkReportOutputs(markdown_path, "");
  const std::string plots_name = plotsFolderName(markdown_path);
  const fs::path plots_dir = reportPlotsFolder(markdown_path);
  std::error_code ec;
  fs::create_directories(plots_dir, ec);
  if (ec) throw InputError(plots_dir.string(), "", "cannot create the plot folder: " + ec.message());
  // Every plot and the Markdown are staged first and renamed together at the end: an error on the
  // way leaves the earlier report and plots as they were.
  StagedFiles staged;
  std::vector<std::string> written;
  std::ostringstream o;
  o << "# Calibration report\n\nGenerated by `" << in.command_line << "`. Data: `" << in.model->data_source
    << "`. Fitting every category and the silicone curves took " << fixed(in.fit_seconds, 2) << " s.\n\n";

  o << "## Leave-one-out rupture prediction (no peeking)\n\n"
       "Each trial is predicted from its samples before the force first exceeds F, by a model trained on the other "
       "trials only. `source` is the data source's method (OLS slope of force on compliance-corrected position, then "
       "an OLS line of rupture on it) under the same F and folds; `mean` predicts the training mean.\n\n"
       "| fruit | F (N) | trials | MAE ours (N) | MAE source (N) | MAE mean (N) | 95% interval coverage | features chosen |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const LooCategoryResult& r : in.loo) {
    std::map<std::string, int> chosen;
    for (const LooTrialResult& t : r.results)
      if (t.predicted) ++chosen[t.ours_feature];
    std::string cs;
    for (const auto& [f, n] : chosen) cs += (cs.empty() ? "" : ", ") + f + " x" + std::to_string(n);
    o << "| " << r.category << " | " << fixed(r.until_force_N, 1) << " | " << r.predicted << "/" << r.trials << " | "
      << fixed(r.mae_ours_N, 3) << " | " << fixed(r.mae_source_N, 3) << " | " << fixed(r.mae_mean_N, 3) << " | "
      << (std::isfinite(r.interval_coverage) ? fixed(100 * r.interval_coverage, 0) + "%" : "n/a") << " | " << cs << " |\n";
  }

  o << "\n## Object categories (full loading curves up to the labelled rupture)\n\n"
       "| category | trials | k_lin N/mm (median) | fitted Hertz n (median) | E Pa (median, n=1.5) | E p10-p90 | "
       "rupture N (median) | logistic F50 N (sd) | scale N | peak pressure at rupture Pa (median) | damping |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, c] : in.model->categories) {
    o << "| " << name << " | " << c.trials << " | " << fmt(c.k_linear_N_per_mm.median) << " | "
      << fmt(c.hertz_exponent.median) << " | " << fmt(c.youngs_modulus_Pa.median) << " | "
      << fmt(c.youngs_modulus_Pa.p10) << "-" << fmt(c.youngs_modulus_Pa.p90) << " | " << fmt(c.rupture_force_N.median)
      << " | " << fmt(c.damage_vs_force.x50) << " (" << fmt(c.damage_vs_force.x50_sd, 2) << ") | "
      << fmt(c.damage_vs_force.scale) << " | " << fmt(c.peak_pressure_at_rupture_Pa.median) << " | c identifiable in "
      << c.damping_identifiable_trials << "/" << c.damping_c_s_per_mm.n << " (median c " << fmt(c.damping_c_s_per_mm.median, 2)
      << " s/mm) |\n";
  }
  o << "\nGeometry behind E (assumed, see docs/calibration.md): ";
  for (const auto& [name, c] : in.model->categories) o << name << ": " << c.geometry.source << ". ";
  o << "\n";

  for (const auto& [name, c] : in.model->categories) {
    std::vector<const SqueezeTrial*> trials;
    if (in.trials != nullptr)
      for (const SqueezeTrial& t : *in.trials)
        if (t.category == name) trials.push_back(&t);
    o << "\n### " << name << "\n\n";
    if (!trials.empty()) {
      const std::string f = plotCurves(staged, plots_dir.string(), name, c, trials);
      written.push_back((plots_dir / f).string());
      o << "![" << name << " force vs compression](" << plots_name << "/" << f << ")\n\n";
    }
    const LooCategoryResult* loo = nullptr;
    for (const LooCategoryResult& r : in.loo)
      if (r.category == name) loo = &r;
    const RuptureNode* node = nullptr;
    for (const RuptureNode& n : c.rupture_nodes)
      if (loo == nullptr ? node == nullptr : n.until_force_N <= loo->until_force_N + 1e-9) node = &n;
    if (node != nullptr && !trials.empty()) {
      const std::string f = plotRupture(staged, plots_dir.string(), name, *node, trials, loo);
      if (!f.empty()) {
        written.push_back((plots_dir / f).string());
        o << "![" << name << " rupture vs stiffness](" << plots_name << "/" << f << ")\n\n";
        o << "Fitted at F = " << fixed(node->until_force_N, 1) << " N on all " << node->regression.n_train
          << " trials: `" << node->regression.feature << "`, c0 = " << fmt(node->regression.c0, 4)
          << ", c1 = " << fmt(node->regression.c1, 4) << ", residual sd " << fmt(node->regression.residual_sd, 3)
          << ".\n";
      }
    }
  }

  if (in.model->silicone) {
    const SiliconeClassModel& s = *in.model->silicone;
    o << "\n## Silicone (hyperelastic fits up to " << fixed(100 * s.fit_max_strain, 0)
      << "% engineering strain)\n\nClass E (median of Yeoh E over materials): " << fmt(s.youngs_modulus_Pa.median)
      << " Pa, range " << fmt(s.youngs_modulus_Pa.min) << "-" << fmt(s.youngs_modulus_Pa.max) << " Pa.\n\n"
      << "| material | E NH (MPa) | E MR (MPa) | E Yeoh (MPa) +- sd | rms NH / MR / Yeoh (MPa) |\n|---|---|---|---|---|\n";
    for (const SiliconeMaterialFit& m : s.materials) {
      o << "| " << m.material << " | " << fmt(m.neo_hookean.youngs_modulus_MPa) << " | "
        << fmt(m.mooney_rivlin.youngs_modulus_MPa) << " | " << fmt(m.yeoh.youngs_modulus_MPa) << " +- "
        << fmt(m.yeoh.youngs_modulus_sd_MPa, 2) << " | " << fmt(m.neo_hookean.rms_MPa, 2) << " / "
        << fmt(m.mooney_rivlin.rms_MPa, 2) << " / " << fmt(m.yeoh.rms_MPa, 2) << " |\n";
    }
    o << "\n";
    for (const SiliconeMaterialFit& m : s.materials) {
      TensileCurve curve;
      const TensileCurve* cp = nullptr;
      try {
        curve = readTensileCurve(m.file);
        cp = &curve;
      } catch (const InputError&) {
        cp = nullptr;  // the model came from elsewhere: plot the fits only
      }
      const std::string f = plotSilicone(staged, plots_dir.string(), m, cp);
      written.push_back((plots_dir / f).string());
      o << "![" << m.material << "](" << plots_name << "/" << f << ")\n";
    }
  }
  staged.stage(markdown_path, o.str());  // last, so that it never links a plot not yet in place
  staged.commit();
  return written;
}

}  // namespace twin::calibration
