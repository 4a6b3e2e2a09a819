#include "sim/catalog_overlay_loader.h"

#include "core/config.h"
#include "core/error.h"
#include "core/text_file.h"

namespace twin {
namespace {

constexpr const char* kFormat = "twin-catalog-overlay-v1";
constexpr const char* kBasis = "twin_contact_law";

/// A number in (lo, hi] (lo = 0: "positive"). A null that the writer explained (a `reason` beside it)
/// is reported with that reason: the value was not computed, not mistyped.
double positiveNumber(const ConfigNode& n, const YAML::Node& raw, const std::string& key, double lo, double hi) {
  if (raw[key].IsDefined() && raw[key].IsNull()) {
    std::string why = "expected a positive number, found null";
    if (raw["reason"].IsDefined() && raw["reason"].IsScalar()) why += " (" + raw["reason"].Scalar() + ")";
    n.fail(key, why);
  }
  const double v = n.number(key);  // a string or a list: "expected a finite number, found ..."
  if (!(v > 0)) n.fail(key, "expected a positive number, found " + numberForMessage(v));
  if (v < lo || v > hi) n.fail(key, "expected a number in [" + numberForMessage(lo) + ", " + numberForMessage(hi) + "], found " + numberForMessage(v));
  return v;
}

void applyModulus(const ConfigNode& obj, const YAML::Node& raw, CategorySpec& spec) {
  const ConfigNode e = obj.map("youngs_modulus_Pa");
  const YAML::Node re = raw["youngs_modulus_Pa"];
  e.allowOnly({"value", "p10", "p90", "trials", "basis", "method", "twin_over_hertz_median", "trials_not_mapped",
               "twin_reference", "source", "reason"});
  const double value = positiveNumber(e, re, "value", kOverlayMinModulus_Pa, kOverlayMaxModulus_Pa);
  // Checked after the value, so that a null value reports the writer's reason first.
  if (e.text("basis", "") != kBasis)
    e.fail("basis", std::string("expected '") + kBasis + "' (E mapped through the twin's own contact law), found " +
                        textForMessage(e.text("basis", "")) +
                        "; an overlay without it predates the twin mapping: re-run `twin calibrate fit`");
  VariedValue& v = spec.variation.youngs_modulus_Pa;
  if (e.has("p10") || e.has("p90")) {
    const double p10 = positiveNumber(e, re, "p10", kOverlayMinModulus_Pa, kOverlayMaxModulus_Pa);
    const double p90 = positiveNumber(e, re, "p90", kOverlayMinModulus_Pa, kOverlayMaxModulus_Pa);
    if (!(p10 <= value && value <= p90)) e.fail("value", "expected p10 <= value <= p90, found " + numberForMessage(p10) + ", " + numberForMessage(value) + ", " + numberForMessage(p90));
    v.range = {p10, p90};
  } else {
    // Keep the catalog's relative spread around the new nominal.
    const double s = value / v.nominal;
    v.range = {v.range.min * s, v.range.max * s};
  }
  v.nominal = value;
  spec.nominal.youngs_modulus_Pa = value;
}

void applyDamage(const ConfigNode& d, const YAML::Node& raw, CategorySpec& spec, const std::string& catalog_file) {
  const std::string rule(toString(spec.damage_rule));
  for (const auto& kv : raw) {
    const std::string key = kv.first.as<std::string>();
    if (key == "rule") {
      if (d.text("rule") != rule)
        d.fail("rule", "the category uses rule '" + rule + "' in " + catalog_file + ", found " +
                           textForMessage(d.text("rule")));
      continue;
    }
    // Reference data the twin does not apply (the Hertz and force views of the same labels).
    if (key == "hertz_peak_pressure_at_rupture_Pa" || key == "rupture_force_N" || key == "logistic_force_N" ||
        key == "logistic_hertz_peak_pressure_Pa" || key == "note" || key == "source")
      continue;
    const auto c = parseDamageCriterion(key);
    if (!c) {
      std::string list = "rule, hertz_peak_pressure_at_rupture_Pa, rupture_force_N, logistic_force_N, "
                         "logistic_hertz_peak_pressure_Pa, note, source";
      for (DamageCriterion x : allDamageCriteria())
        if (ruleAllows(spec.damage_rule, x)) list += ", " + std::string(toString(x));
      d.fail(key, "unknown key; allowed keys here are {" + list + "}");
    }
    if (!ruleAllows(spec.damage_rule, *c)) d.fail(key, "is not a criterion of the category's rule '" + rule + "'");
    const double hi = *c == DamageCriterion::contact_pressure_kPa ? kOverlayMaxPressure_kPa : kOverlayMaxOtherThreshold;
    if (kv.second.IsMap()) {
      const ConfigNode t = d.map(key);
      t.allowOnly({"value", "p10", "p90", "trials", "method", "reason"});
      spec.damage_thresholds[*c] = positiveNumber(t, kv.second, "value", 0, hi);
    } else {
      spec.damage_thresholds[*c] = positiveNumber(d, raw, key, 0, hi);
    }
  }
}

}  // namespace

std::vector<std::string> applyCatalogOverlayText(ObjectCatalog& catalog, const std::string& yaml_text,
                                                 const std::string& origin) {
  const YAML::Node raw = parseYamlText(yaml_text, origin);
  if (!raw.IsMap()) throw InputError(origin, "", "expected a map with format and objects (a twin-catalog-overlay-v1 file)");
  const ConfigNode root(raw, origin, "");
  // not_mapped: categories whose trials could not be mapped, with the reason (reference only).
  root.allowOnly({"format", "objects", "materials", "not_mapped"});
  if (root.text("format") != kFormat)
    root.fail("format", std::string("expected '") + kFormat + "', found " + textForMessage(root.text("format")));
  const ConfigNode objects = root.map("objects");
  const YAML::Node raw_objects = raw["objects"];
  if (raw_objects.size() == 0) {
    std::string why = "expected at least one category";
    if (const YAML::Node listed = raw["not_mapped"]; listed.IsDefined() && listed.IsMap())
      for (const auto& kv : listed)
        why += "; " + kv.first.as<std::string>() + " was not mapped: " + (kv.second.IsScalar() ? kv.second.Scalar() : "");
    root.fail("objects", why);
  }
  // Work on a copy: an error half-way must leave the caller's catalog as it was.
  ObjectCatalog out = catalog;
  std::vector<std::string> changed;
  for (const auto& kv : raw_objects) {
    const std::string name = kv.first.as<std::string>();
    CategorySpec* spec = nullptr;
    for (CategorySpec& c : out.categories)
      if (c.name == name) spec = &c;
    if (spec == nullptr) objects.fail(name, "no category named '" + name + "' in the object catalog " + catalog.source_file);
    const ConfigNode obj = objects.map(name);
    obj.allowOnly({"youngs_modulus_Pa", "youngs_modulus_hertz_Pa", "poisson_ratio", "damping", "damage"});
    applyModulus(obj, kv.second, *spec);
    if (const auto d = obj.optionalMap("damage")) applyDamage(*d, kv.second["damage"], *spec, catalog.source_file);
    spec->sources += " | overlay " + origin + ": E (" + kBasis + ") and damage threshold";
    changed.push_back(name);
  }
  catalog = std::move(out);
  return changed;
}

std::vector<std::string> applyCatalogOverlay(ObjectCatalog& catalog, const std::string& path) {
  return applyCatalogOverlayText(catalog, readTextFile(path, "the catalog overlay, a YAML file"), path);
}

ObjectCatalog loadObjectCatalogWithOverlay(const std::string& catalog_path, const std::string& overlay_path) {
  ObjectCatalog catalog = loadObjectCatalog(catalog_path);
  if (!overlay_path.empty()) applyCatalogOverlay(catalog, overlay_path);
  return catalog;
}

}  // namespace twin
