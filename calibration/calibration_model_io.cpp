#include "calibration/calibration_model_io.h"

#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"
#include "calibration/csv_table.h"
#include "core/config.h"
#include "core/error.h"

namespace twin::calibration {
namespace {

void emitDistribution(YAML::Emitter& out, const char* key, const Distribution& d) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "n" << YAML::Value << d.n;
  out << YAML::Key << "mean" << YAML::Value << d.mean << YAML::Key << "sd" << YAML::Value << d.sd;
  out << YAML::Key << "median" << YAML::Value << d.median;
  out << YAML::Key << "p10" << YAML::Value << d.p10 << YAML::Key << "p90" << YAML::Value << d.p90;
  out << YAML::Key << "min" << YAML::Value << d.min << YAML::Key << "max" << YAML::Value << d.max;
  out << YAML::EndMap;
}

void emitLogistic(YAML::Emitter& out, const char* key, const LogisticDamageModel& m, const char* unit) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "ok" << YAML::Value << m.ok << YAML::Key << "n" << YAML::Value << m.n;
  out << YAML::Key << std::string("x50_") + unit << YAML::Value << m.x50;
  out << YAML::Key << std::string("x50_sd_") + unit << YAML::Value << m.x50_sd;
  out << YAML::Key << std::string("scale_") + unit << YAML::Value << m.scale;
  out << YAML::Key << std::string("scale_sd_") + unit << YAML::Value << m.scale_sd;
  out << YAML::EndMap;
}

void emitHyperelastic(YAML::Emitter& out, const HyperelasticFit& f) {
  out << YAML::Key << modelName(f.model) << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "ok" << YAML::Value << f.ok;
  out << YAML::Key << "C10_MPa" << YAML::Value << f.C10_MPa;
  if (f.model == HyperelasticModel::MooneyRivlin) out << YAML::Key << "C01_MPa" << YAML::Value << f.C01_MPa;
  if (f.model == HyperelasticModel::Yeoh) {
    out << YAML::Key << "C20_MPa" << YAML::Value << f.C20_MPa << YAML::Key << "C30_MPa" << YAML::Value << f.C30_MPa;
  }
  out << YAML::Key << "E_MPa" << YAML::Value << f.youngs_modulus_MPa;
  out << YAML::Key << "E_sd_MPa" << YAML::Value << f.youngs_modulus_sd_MPa;
  out << YAML::Key << "rms_MPa" << YAML::Value << f.rms_MPa;
  out << YAML::Key << "max_strain" << YAML::Value << f.max_strain;
  out << YAML::EndMap;
}

}  // namespace

std::string formatCalibrationModel(const CalibrationModel& model) {
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::Comment("Written by `twin calibrate fit`; see docs/calibration.md for every field.");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "twin-calibration-model-v1";
  out << YAML::Key << "data_source" << YAML::Value << model.data_source;
  out << YAML::Key << "categories" << YAML::Value << YAML::BeginSeq;
  for (const auto& [name, c] : model.categories) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << name;
    out << YAML::Key << "trials" << YAML::Value << c.trials;
    out << YAML::Key << "fingertip" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << c.fingertip.name;
    out << YAML::Key << "a_N_per_mm2" << YAML::Value << c.fingertip.a_N_per_mm2;
    out << YAML::Key << "b_N_per_mm" << YAML::Value << c.fingertip.b_N_per_mm << YAML::EndMap;
    out << YAML::Key << "geometry" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "object_radius_mm" << YAML::Value << c.geometry.object_radius_mm;
    out << YAML::Key << "poisson_ratio" << YAML::Value << c.geometry.poisson_ratio;
    out << YAML::Key << "source" << YAML::Value << c.geometry.source << YAML::EndMap;
    out << YAML::Key << "rupture_nodes" << YAML::Value << YAML::BeginSeq;
    for (const RuptureNode& n : c.rupture_nodes) {
      const RuptureRegression& r = n.regression;
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "until_force_N" << YAML::Value << n.until_force_N;
      out << YAML::Key << "feature" << YAML::Value << r.feature;
      out << YAML::Key << "c0" << YAML::Value << r.c0 << YAML::Key << "c1" << YAML::Value << r.c1;
      out << YAML::Key << "cov00" << YAML::Value << r.covariance(0, 0);
      out << YAML::Key << "cov01" << YAML::Value << r.covariance(0, 1);
      out << YAML::Key << "cov11" << YAML::Value << r.covariance(1, 1);
      out << YAML::Key << "residual_sd" << YAML::Value << r.residual_sd;
      out << YAML::Key << "n_train" << YAML::Value << r.n_train;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
    out << YAML::Key << "full_curve" << YAML::Value << YAML::BeginMap;
    emitDistribution(out, "k_linear_N_per_mm", c.k_linear_N_per_mm);
    emitDistribution(out, "k_hertz_N_per_mm1p5", c.k_hertz_N_per_mm1p5);
    emitDistribution(out, "hertz_exponent_fitted", c.hertz_exponent);
    emitDistribution(out, "youngs_modulus_Pa", c.youngs_modulus_Pa);
    emitDistribution(out, "hunt_crossley_c_s_per_mm", c.damping_c_s_per_mm);
    out << YAML::Key << "damping_identifiable_trials" << YAML::Value << c.damping_identifiable_trials;
    out << YAML::EndMap;
    out << YAML::Key << "damage" << YAML::Value << YAML::BeginMap;
    emitDistribution(out, "rupture_force_N", c.rupture_force_N);
    emitDistribution(out, "peak_pressure_at_rupture_Pa", c.peak_pressure_at_rupture_Pa);
    emitLogistic(out, "logistic_vs_force", c.damage_vs_force, "N");
    emitLogistic(out, "logistic_vs_peak_pressure", c.damage_vs_pressure, "Pa");
    out << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (model.silicone) {
    out << YAML::Key << "silicone" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "fit_max_strain" << YAML::Value << model.silicone->fit_max_strain;
    emitDistribution(out, "class_youngs_modulus_Pa", model.silicone->youngs_modulus_Pa);
    out << YAML::Key << "materials" << YAML::Value << YAML::BeginSeq;
    for (const SiliconeMaterialFit& m : model.silicone->materials) {
      out << YAML::BeginMap;
      out << YAML::Key << "material" << YAML::Value << m.material;
      out << YAML::Key << "file" << YAML::Value << m.file;
      emitHyperelastic(out, m.neo_hookean);
      emitHyperelastic(out, m.mooney_rivlin);
      emitHyperelastic(out, m.yeoh);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeCalibrationModel(const std::string& path, const CalibrationModel& model) {
  writeFileAtomically(path, formatCalibrationModel(model));
}

CalibrationModel parseCalibrationModel(const std::string& text, const std::string& origin) {
  const ConfigNode root = ConfigNode::loadString(text, origin);
  if (root.text("format") != "twin-calibration-model-v1") {
    root.fail("format", "expected 'twin-calibration-model-v1', found " + textForMessage(root.text("format")));
  }
  CalibrationModel model;
  model.data_source = root.text("data_source", "");
  for (const ConfigNode& c : root.sequence("categories")) {
    CategoryModel m;
    m.name = c.text("name");
    m.trials = static_cast<int>(c.integer("trials", 0, 0, 1000000));
    const ConfigNode pad = c.map("fingertip");
    m.fingertip.name = pad.text("name", "");
    m.fingertip.a_N_per_mm2 = pad.numberIn("a_N_per_mm2", 0.0, 1e6);
    m.fingertip.b_N_per_mm = pad.numberIn("b_N_per_mm", 0.0, 1e6);
    const ConfigNode g = c.map("geometry");
    m.geometry.object_radius_mm = g.numberIn("object_radius_mm", 1e-3, 1e4);
    m.geometry.poisson_ratio = g.numberIn("poisson_ratio", 0.0, 0.5);
    m.geometry.source = g.text("source", "");
    for (const ConfigNode& n : c.sequence("rupture_nodes")) {
      RuptureNode node;
      node.until_force_N = n.numberIn("until_force_N", 0.0, 1e6);
      RuptureRegression& r = node.regression;
      r.feature = n.choice("feature", "constant",
                           {"constant", "linear_stiffness", "hertz_stiffness", "log_hertz_stiffness"});
      r.c0 = n.number("c0");
      r.c1 = n.number("c1");
      r.covariance << n.number("cov00"), n.number("cov01"), n.number("cov01"), n.number("cov11");
      r.residual_sd = n.numberIn("residual_sd", 0.0, 1e9);
      r.n_train = static_cast<int>(n.integer("n_train", 0, 2, 1000000));
      if (r.n_train < 2) n.fail("n_train", "expected at least 2 training trials");
      if (!m.rupture_nodes.empty() && node.until_force_N <= m.rupture_nodes.back().until_force_N) {
        n.fail("until_force_N", "expected nodes in increasing until_force_N");
      }
      m.rupture_nodes.push_back(node);
    }
    model.categories[m.name] = m;
  }
  return model;
}

CalibrationModel readCalibrationModel(const std::string& path) {
  return parseCalibrationModel(readWholeFile(path), path);
}

}  // namespace twin::calibration
