#include "calibration/catalog_overlay.h"

#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"

namespace twin::calibration {
namespace {

const char* kFruitSource =
    "fruit-squeeze: real gripper squeeze-to-rupture trials, SheepLiu712/FruitRuptureEstimate";
const char* kSiliconeSource =
    "silicone-tensile: ASTM D412 curves, Soft Robotics Materials Database (Marechal et al. 2020, "
    "doi 10.1089/soro.2019.0115), ODbL 1.0 / DbCL 1.0";

/// value / p10 / p90 / trials of a distribution, into the open map.
void emitDistribution(YAML::Emitter& out, const Distribution& d) {
  out << YAML::Key << "value" << YAML::Value << d.median;
  out << YAML::Key << "p10" << YAML::Value << d.p10;
  out << YAML::Key << "p90" << YAML::Value << d.p90;
  out << YAML::Key << "trials" << YAML::Value << d.n;
}

void emitTwinReference(YAML::Emitter& out, const TwinCatalogValues& t) {
  out << YAML::Key << "twin_reference" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "setup" << YAML::Value << t.setup;
  out << YAML::Key << "radius_mm" << YAML::Value << t.radius_mm;
  out << YAML::Key << "poisson_ratio" << YAML::Value << t.poisson_ratio;
  out << YAML::Key << "reference_E_Pa" << YAML::Value << t.reference_E_Pa;
  out << YAML::Key << "closure_mm" << YAML::Value << t.reference_closure_mm;
  out << YAML::Key << "nodes" << YAML::Value << t.reference_nodes;
  out << YAML::Key << "substeps" << YAML::Value << t.reference_substeps;
  out << YAML::EndMap;
}

}  // namespace

std::string notMappedReason(const TwinCatalogValues& v, int trials) {
  return "none of its " + std::to_string(trials) + " trials could be mapped to the twin (fits failed: " +
         std::to_string(v.trials_failed) + ", beyond the set-up's closure cap: " + std::to_string(v.trials_beyond_cap) +
         ", values outside what the twin accepts: " + std::to_string(v.trials_implausible) +
         "); the twin keeps the catalog's values";
}

std::string formatCatalogOverlay(const CalibrationModel& model, const std::map<std::string, TwinCatalogValues>& twin) {
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::Comment("Catalog overlay written by `twin calibrate fit`; docs/calibration.md explains each value. "
                       "Load it with `twin catalog --overlay FILE` or the scenario key object.catalog_overlay.");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "twin-catalog-overlay-v1";
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginMap;
  std::map<std::string, std::string> not_mapped;
  for (const auto& [name, c] : model.categories) {
    const auto mapped = twin.find(name);
    const TwinCatalogValues* t = mapped == twin.end() ? nullptr : &mapped->second;
    const bool twin_ok = t != nullptr && t->youngs_modulus_Pa.n > 0;
    if (t != nullptr && !twin_ok) {
      not_mapped[name] = notMappedReason(*t, c.trials);
      continue;
    }
    // Past the skip above a category is either mapped (twin_ok) or not computed at all (t == nullptr).
    const char* no_twin = "twin mapping not computed (`twin calibrate fit --no-twin-mapping`); the Hertz values "
                          "below are not what the twin needs";
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    // What the twin loads: E through the twin's own law, for the set-up named in twin_reference.
    out << YAML::Key << "youngs_modulus_Pa" << YAML::Value << YAML::BeginMap;
    if (twin_ok) {
      emitDistribution(out, t->youngs_modulus_Pa);
      out << YAML::Key << "basis" << YAML::Value << "twin_contact_law";
      out << YAML::Key << "method" << YAML::Value
          << "median over trials of E fitted to the loading curve up to rupture (pad compliance removed, Huber "
             "loss) against the twin's own force-closure law F = (E / E_ref) F_ref(d + d_pre) of the noise-free "
             "reference squeeze in twin_reference: the E with which that Bullet squeeze reproduces the curve";
      out << YAML::Key << "twin_over_hertz_median" << YAML::Value << t->twin_over_hertz_E.median;
      out << YAML::Key << "trials_not_mapped" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "beyond_closure_cap" << YAML::Value << t->trials_beyond_cap;
      out << YAML::Key << "fit_failed" << YAML::Value << t->trials_failed;
      out << YAML::Key << "outside_twin_range" << YAML::Value << t->trials_implausible << YAML::EndMap;
      emitTwinReference(out, *t);
    } else {
      out << YAML::Key << "value" << YAML::Value << YAML::Null;
      out << YAML::Key << "reason" << YAML::Value << no_twin;
    }
    out << YAML::Key << "source" << YAML::Value << kFruitSource;
    out << YAML::EndMap;
    // Reference only: the equivalent-Hertz modulus (analytic sphere, contact_geometry.h).
    out << YAML::Key << "youngs_modulus_hertz_Pa" << YAML::Value << YAML::BeginMap;
    emitDistribution(out, c.youngs_modulus_Pa);
    out << YAML::Key << "method" << YAML::Value
        << "median over trials of E from a Hertz fit (n = 1.5, Huber loss, pad compliance removed) of the "
           "loading curve up to rupture, two flat pads on a sphere; E ~ R^-1/2";
    out << YAML::Key << "geometry" << YAML::Value << c.geometry.source;
    out << YAML::Key << "source" << YAML::Value << kFruitSource;
    out << YAML::EndMap;
    out << YAML::Key << "poisson_ratio" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "value" << YAML::Value << c.geometry.poisson_ratio;
    out << YAML::Key << "source" << YAML::Value << "assumed (not measurable from a squeeze force-closure curve)";
    out << YAML::EndMap;
    out << YAML::Key << "damping" << YAML::Value << YAML::BeginMap;
    const bool damping_ok = c.damping_c_s_per_mm.n > 0 && c.damping_identifiable_trials * 2 > c.damping_c_s_per_mm.n;
    out << YAML::Key << "hunt_crossley_c_s_per_m";
    if (damping_ok) {
      out << YAML::Value << c.damping_c_s_per_mm.median * 1e3;
    } else {
      out << YAML::Value << YAML::Null;
    }
    out << YAML::Key << "identifiable_trials" << YAML::Value << c.damping_identifiable_trials;
    out << YAML::Key << "trials" << YAML::Value << c.damping_c_s_per_mm.n;
    out << YAML::Key << "reason" << YAML::Value
        << (damping_ok ? "Hunt-Crossley c identified in most trials"
                       : "not identifiable: quasi-static force ramps (compression rate nearly constant), c confounded "
                         "with stiffness; keep the catalog default");
    out << YAML::Key << "source" << YAML::Value << kFruitSource;
    out << YAML::EndMap;
    out << YAML::Key << "damage" << YAML::Value << YAML::BeginMap;
    // The fruit-squeeze data label rupture, which the catalog's fruit rule (bruise_pressure) reads
    // as a threshold on the twin's peak node pressure: that threshold is what the twin loads.
    out << YAML::Key << "rule" << YAML::Value << "bruise_pressure";
    out << YAML::Key << "contact_pressure_kPa" << YAML::Value << YAML::BeginMap;
    if (twin_ok && t->bruise_pressure_kPa.n > 0) {
      emitDistribution(out, t->bruise_pressure_kPa);
      out << YAML::Key << "method" << YAML::Value
          << "median over trials of the twin's peak node pressure (node normal force / tributary area, as the "
             "ground-truth observer measures) when the reference squeeze, scaled to the trial's E_twin, reaches the "
             "labelled rupture force (set-up: youngs_modulus_Pa.twin_reference)";
    } else {
      out << YAML::Key << "value" << YAML::Value << YAML::Null;
      out << YAML::Key << "reason" << YAML::Value << no_twin;
    }
    out << YAML::EndMap;
    out << YAML::Key << "hertz_peak_pressure_at_rupture_Pa" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "median" << YAML::Value << c.peak_pressure_at_rupture_Pa.median;
    out << YAML::Key << "p10" << YAML::Value << c.peak_pressure_at_rupture_Pa.p10;
    out << YAML::Key << "p90" << YAML::Value << c.peak_pressure_at_rupture_Pa.p90 << YAML::EndMap;
    out << YAML::Key << "rupture_force_N" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "median" << YAML::Value << c.rupture_force_N.median;
    out << YAML::Key << "p10" << YAML::Value << c.rupture_force_N.p10;
    out << YAML::Key << "p90" << YAML::Value << c.rupture_force_N.p90 << YAML::EndMap;
    out << YAML::Key << "logistic_force_N" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "f50" << YAML::Value << c.damage_vs_force.x50;
    out << YAML::Key << "scale" << YAML::Value << c.damage_vs_force.scale;
    out << YAML::Key << "f05" << YAML::Value << c.damage_vs_force.quantile(0.05) << YAML::EndMap;
    out << YAML::Key << "logistic_hertz_peak_pressure_Pa" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "p50" << YAML::Value << c.damage_vs_pressure.x50;
    out << YAML::Key << "scale" << YAML::Value << c.damage_vs_pressure.scale;
    out << YAML::Key << "p05" << YAML::Value << c.damage_vs_pressure.quantile(0.05) << YAML::EndMap;
    out << YAML::Key << "note" << YAML::Value
        << "reference only: damage when the peak squeeze force (or Hertz peak pressure) exceeds a threshold drawn "
           "from these logistics";
    out << YAML::Key << "source" << YAML::Value << kFruitSource;
    out << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  if (!not_mapped.empty()) {
    out << YAML::Key << "not_mapped" << YAML::Value << YAML::BeginMap;
    for (const auto& [name, why] : not_mapped) out << YAML::Key << name << YAML::Value << why;
    out << YAML::EndMap;
  }
  if (model.silicone) {
    out << YAML::Key << "materials" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "silicone" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "youngs_modulus_Pa" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "value" << YAML::Value << model.silicone->youngs_modulus_Pa.median;
    out << YAML::Key << "min" << YAML::Value << model.silicone->youngs_modulus_Pa.min;
    out << YAML::Key << "max" << YAML::Value << model.silicone->youngs_modulus_Pa.max;
    out << YAML::Key << "method" << YAML::Value
        << "median over materials of E = 6 C10 from Yeoh fits (Ceres, Huber) to engineering stress up to the "
           "fit strain limit";
    out << YAML::Key << "fit_max_strain" << YAML::Value << model.silicone->fit_max_strain;
    out << YAML::Key << "source" << YAML::Value << kSiliconeSource;
    out << YAML::EndMap;
    out << YAML::Key << "per_material_E_Pa" << YAML::Value << YAML::BeginMap;
    for (const SiliconeMaterialFit& m : model.silicone->materials) {
      out << YAML::Key << m.material << YAML::Value << m.yeoh.youngs_modulus_MPa * 1e6;
    }
    out << YAML::EndMap;
    out << YAML::Key << "density_kg_per_m3" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "value" << YAML::Value << 1070;
    out << YAML::Key << "source" << YAML::Value << "shared/reference/materials-and-damage.md (not fitted)" << YAML::EndMap;
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeCatalogOverlay(const std::string& path, const CalibrationModel& model,
                         const std::map<std::string, TwinCatalogValues>& twin) {
  writeFileAtomically(path, formatCatalogOverlay(model, twin));
}

}  // namespace twin::calibration
