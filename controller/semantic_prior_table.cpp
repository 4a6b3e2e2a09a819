#include "controller/semantic_prior_table.h"

#include <cmath>

#include "core/config.h"
#include "core/error.h"
#include "core/text_file.h"

namespace twin {
namespace {

std::string lineText(const YAML::Node& n) {
  return n.Mark().line >= 0 ? " (line " + std::to_string(n.Mark().line + 1) + ")" : "";
}

// A catalog material value is either a number or a map with `nominal`.
double nominalValue(const YAML::Node& n, const std::string& file, const std::string& field) {
  try {
    if (n.IsScalar()) return n.as<double>();
    if (n.IsMap() && n["nominal"]) return n["nominal"].as<double>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(file, field, "expected a number or {nominal: number}" + lineText(n));
}

double positive(double v, const std::string& file, const std::string& field, const YAML::Node& n) {
  if (!(v > 0) || !std::isfinite(v)) throw InputError(file, field, "expected a positive number, found " + std::to_string(v) + lineText(n));
  return v;
}

std::string labelText(const YAML::Node& cat, const char* key, const std::string& file, const std::string& path) {
  const YAML::Node n = cat[key];
  if (!n || !n.IsScalar()) throw InputError(file, path + "." + key, "is required (a label)" + lineText(cat));
  return n.as<std::string>();
}

template <typename E>
E parseOrThrow(const std::string& text, bool (*parse)(const std::string&, E*), const std::string& choices,
               const std::string& file, const std::string& field) {
  E e{};
  if (!parse(text, &e)) throw InputError(file, field, "expected one of " + choices + ", found " + textForMessage(text));
  return e;
}

}  // namespace

SemanticPriorTable SemanticPriorTable::loadCatalog(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "cannot open the object catalog");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("YAML syntax error: ") + e.what());
  }
  const YAML::Node cats = root["categories"];
  if (!cats || !cats.IsSequence()) throw InputError(path, "categories", "expected a list of categories");
  SemanticPriorTable table;
  for (std::size_t i = 0; i < cats.size(); ++i) {
    const YAML::Node c = cats[i];
    const std::string at = "categories[" + std::to_string(i) + "]";
    SemanticPrior p;
    p.known = true;
    p.category = labelText(c, "name", path, at);
    p.material = parseOrThrow(labelText(c, "class", path, at), parseMaterial, materialChoices(), path, at + ".class");
    p.tolerance = parseOrThrow(labelText(c, "tolerance", path, at), parseTolerance, toleranceChoices(), path, at + ".tolerance");
    p.region = parseOrThrow(labelText(c, "region", path, at), parseRegion, regionChoices(), path, at + ".region");
    const YAML::Node mat = c["material"];
    if (!mat || !mat.IsMap()) throw InputError(path, at + ".material", "is required (a map)" + lineText(c));
    const auto read = [&](const char* key, double* out) {
      const YAML::Node n = mat[key];
      const std::string field = at + ".material." + key;
      if (!n) throw InputError(path, field, "is required" + lineText(mat));
      *out = positive(nominalValue(n, path, field), path, field, n);
    };
    read("youngs_modulus_Pa", &p.youngs_modulus_Pa);
    read("friction", &p.friction);
    read("density_kg_m3", &p.density_kg_m3);
    const YAML::Node dmg = c["damage"];
    if (dmg && dmg.IsMap() && dmg["contact_pressure_kPa"]) {
      p.contact_pressure_limit_kPa = positive(nominalValue(dmg["contact_pressure_kPa"], path, at + ".damage.contact_pressure_kPa"),
                                              path, at + ".damage.contact_pressure_kPa", dmg);
    }
    if (table.find(p.category)) throw InputError(path, at + ".name", "duplicate category '" + p.category + "'");
    table.add(p);
  }
  return table;
}

void SemanticPriorTable::applyAnnotationsFile(const std::string& path) {
  applyAnnotationsText(readTextFile(path, "the semantic annotation file, a YAML file"), path);
}

void SemanticPriorTable::applyAnnotationsText(const std::string& yaml_text, const std::string& origin) {
  const ConfigNode root = ConfigNode::loadString(yaml_text, origin);
  root.allowOnly({"format", "source", "categories"});
  const std::string format = root.text("format");
  if (format != "twin-semantic-annotations-v1")
    root.fail("format", "expected 'twin-semantic-annotations-v1', found " + textForMessage(format));
  for (const ConfigNode& c : root.sequence("categories")) {
    c.allowOnly({"name", "class", "tolerance", "region", "youngs_modulus_Pa", "friction", "density_kg_m3",
                 "contact_pressure_kPa", "embedding", "note"});
    const std::string name = c.text("name");
    const SemanticPrior* existing = find(name);
    SemanticPrior p = existing ? *existing : categoryAgnostic();
    if (!existing) {
      for (const char* key : {"class", "tolerance", "region"}) {
        if (!c.has(key)) c.fail(key, "is required for a category that is not in the catalog ('" + name + "')");
      }
    }
    p.category = name;
    p.known = true;
    if (c.has("class")) p.material = parseOrThrow(c.text("class"), parseMaterial, materialChoices(), c.file(), c.fieldPath("class"));
    if (c.has("tolerance")) p.tolerance = parseOrThrow(c.text("tolerance"), parseTolerance, toleranceChoices(), c.file(), c.fieldPath("tolerance"));
    if (c.has("region")) p.region = parseOrThrow(c.text("region"), parseRegion, regionChoices(), c.file(), c.fieldPath("region"));
    if (c.has("youngs_modulus_Pa")) p.youngs_modulus_Pa = c.numberIn("youngs_modulus_Pa", 1.0, 1.0e12);
    if (c.has("friction")) p.friction = c.numberIn("friction", 0.01, 5.0);
    if (c.has("density_kg_m3")) p.density_kg_m3 = c.numberIn("density_kg_m3", 0.1, 1.0e5);
    if (c.has("contact_pressure_kPa")) p.contact_pressure_limit_kPa = c.numberIn("contact_pressure_kPa", 0.0, 1.0e6);
    if (c.has("embedding")) p.embedding = c.vector("embedding", kSemanticEmbeddingDim);
    add(p);
  }
}

void SemanticPriorTable::add(const SemanticPrior& prior) {
  for (SemanticPrior& e : entries_) {
    if (e.category == prior.category) {
      e = prior;
      return;
    }
  }
  entries_.push_back(prior);
}

const SemanticPrior* SemanticPriorTable::find(const std::string& category) const {
  for (const SemanticPrior& e : entries_) {
    if (e.category == category) return &e;
  }
  return nullptr;
}

SemanticPrior SemanticPriorTable::lookup(const std::string& category) const {
  const SemanticPrior* p = find(category);
  return p ? *p : categoryAgnostic();
}

SemanticPrior SemanticPriorTable::categoryAgnostic() { return SemanticPrior{}; }

}  // namespace twin
