#include "sim/object_catalog.h"

#include <cmath>
#include <set>
#include <sstream>

#include "core/config.h"
#include "core/error.h"
#include "core/text_file.h"
#include "sim/tet_mesh_generators.h"

namespace twin {
namespace {

constexpr const char* kFormat = "twin-object-catalog-v1";
// A declared (measured) mass must be reproduced by density x mesh volume to this fraction.
constexpr double kDeclaredMassTolerance = 0.03;
constexpr double kPi = 3.14159265358979323846;

constexpr const char* kClassNames[kMaterialClassCount] = {
    "silicone", "fruit", "vegetable", "foam_polyurethane", "sponge", "thin_plastic_shell", "foam_container",
    "soft_packaging", "baked_goods"};
constexpr const char* kToleranceNames[kToleranceCount] = {"very_low", "low", "medium", "high", "very_high"};
constexpr const char* kRegionNames[kRegionCount] = {"body_center", "top_cap", "side_wall"};
constexpr const char* kGeneratorNames[] = {"sphere", "ellipsoid", "box", "cylinder", "curved_fruit", "hollow_box",
                                           "hollow_cylinder"};

template <typename Enum, std::size_t N>
Enum parseEnum(const ConfigNode& node, const std::string& key, const char* const (&names)[N]) {
  const std::string v = node.text(key);
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (v == names[i]) return static_cast<Enum>(i);
    list += (i ? ", " : "") + std::string(names[i]);
  }
  node.fail(key, "expected one of {" + list + "}, found " + textForMessage(v));
}

Range parseRange(const ConfigNode& node, const std::string& key, Range fallback, double lo, double hi) {
  if (!node.has(key)) return fallback;
  const auto v = node.vector(key, 2);
  if (v[0] > v[1]) node.fail(key, "expected [min, max] with min <= max");
  if (v[0] < lo || v[1] > hi) {
    std::ostringstream s;
    s << "expected a range within [" << lo << ", " << hi << "], found [" << v[0] << ", " << v[1] << "]";
    node.fail(key, s.str());
  }
  return {v[0], v[1]};
}

// A material parameter: a plain number (no variation), {nominal, pct} (+-pct %), or
// {nominal, min, max}; nominal and range must both lie within the physical bounds [lo, hi].
VariedValue parseVaried(const ConfigNode& material, const YAML::Node& raw, const std::string& key, double lo, double hi) {
  if (!material.has(key)) material.fail(key, "is required but missing");
  VariedValue out;
  if (raw[key].IsMap()) {
    const std::optional<ConfigNode> m = material.map(key);
    m->allowOnly({"nominal", "pct", "min", "max"});
    out.nominal = m->numberIn("nominal", lo, hi);
    if (m->has("pct")) {
      if (m->has("min") || m->has("max")) m->fail("pct", "give either pct or min/max, not both");
      const double pct = m->numberIn("pct", 0, 100);
      out.range = {out.nominal * (1 - pct / 100), out.nominal * (1 + pct / 100)};
    } else {
      out.range = {m->numberIn("min", lo, hi), m->numberIn("max", lo, hi)};
    }
    if (!out.range.contains(out.nominal)) m->fail("nominal", "must lie within [min, max]");
    if (out.range.min < lo || out.range.max > hi) {
      std::ostringstream s;
      s << "the +-pct range leaves the allowed [" << lo << ", " << hi << "]";
      m->fail("pct", s.str());
    }
  } else {
    out.nominal = material.numberIn(key, lo, hi);
    out.range = {out.nominal, out.nominal};
  }
  return out;
}

GeometrySpec parseGeometry(const ConfigNode& g) {
  GeometrySpec s;
  s.generator = parseEnum<Generator>(g, "generator", kGeneratorNames);
  // Cells below 1 mm would put thousands of nodes on a fruit; above 0.1 m there is no object.
  s.cell_size_m = g.numberIn("cell_size_m", 1e-3, 0.1);
  auto length = [&](const char* key) { return g.numberIn(key, 1e-3, 0.5); };
  auto vec3 = [&](const char* key) {
    const auto v = g.vector(key, 3);
    for (double x : v)
      if (x < 1e-3 || x > 0.5) g.fail(key, "every extent must lie in [0.001, 0.5] m");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  switch (s.generator) {
    case Generator::sphere:
      g.allowOnly({"generator", "cell_size_m", "radius_m"});
      s.radius_m = length("radius_m");
      break;
    case Generator::ellipsoid:
      g.allowOnly({"generator", "cell_size_m", "radii_m"});
      s.extents_m = vec3("radii_m");
      break;
    case Generator::box:
      g.allowOnly({"generator", "cell_size_m", "size_m"});
      s.extents_m = vec3("size_m");
      break;
    case Generator::cylinder:
      g.allowOnly({"generator", "cell_size_m", "radius_m", "height_m"});
      s.radius_m = length("radius_m");
      s.height_m = length("height_m");
      break;
    case Generator::curved_fruit:
      g.allowOnly({"generator", "cell_size_m", "length_m", "radius_m", "curvature_radius_m", "tip_ratio"});
      s.length_m = length("length_m");
      s.radius_m = length("radius_m");
      s.curvature_radius_m = g.has("curvature_radius_m") ? g.numberIn("curvature_radius_m", 1e-3, 100.0) : INFINITY;
      s.tip_ratio = g.numberIn("tip_ratio", 0.35, 0.05, 1.0);
      break;
    case Generator::hollow_box:
    case Generator::hollow_cylinder:
      if (s.generator == Generator::hollow_box) {
        g.allowOnly({"generator", "cell_size_m", "size_m", "wall_m", "open_top", "min_wall_cells"});
        s.extents_m = vec3("size_m");
      } else {
        g.allowOnly({"generator", "cell_size_m", "radius_m", "height_m", "wall_m", "open_top", "min_wall_cells"});
        s.radius_m = length("radius_m");
        s.height_m = length("height_m");
      }
      s.wall_m = g.numberIn("wall_m", 2e-4, 0.05);
      s.open_top = g.boolean("open_top", false);
      s.min_wall_cells = static_cast<int>(g.integer("min_wall_cells", 1, 1, 4));
      break;
  }
  return s;
}

DamageThresholds parseDamage(const ConfigNode& d, DamageRule expected, DamageRule& rule, Range& scale) {
  rule = expected;
  const auto parsed = parseDamageRule(d.text("rule"));
  if (!parsed || *parsed != expected)
    d.fail("rule", "this material class uses rule '" + std::string(toString(expected)) + "', found " +
                       textForMessage(d.text("rule")));
  DamageThresholds t;
  for (DamageCriterion c : allDamageCriteria()) {
    const std::string key(toString(c));
    if (!d.has(key)) continue;
    if (!ruleAllows(expected, c)) d.fail(key, "is not a criterion of rule '" + std::string(toString(expected)) + "'");
    // Pressures up to 10 MPa, strains and fractions up to 50 (silicone tears at several 100 %).
    t[c] = d.numberIn(key, 1e-6, c == DamageCriterion::contact_pressure_kPa ? 1e4 : 50.0);
  }
  for (DamageCriterion c : requiredCriteria(expected))
    if (!t[c]) d.fail(std::string(toString(c)), "is required by rule '" + std::string(toString(expected)) + "' but missing");
  scale = parseRange(d, "threshold_scale", {1, 1}, 0.1, 10);
  return t;
}

// ConfigNode::allowOnly takes a fixed list; the damage keys depend on the rule, so check them here.
void rejectUnknownDamageKeys(const YAML::Node& node, const ConfigNode& d, DamageRule rule) {
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "rule" || key == "threshold_scale") continue;
    const auto c = parseDamageCriterion(key);
    if (!c) {
      std::string list = "rule, threshold_scale";
      for (DamageCriterion x : allDamageCriteria())
        if (ruleAllows(rule, x)) list += ", " + std::string(toString(x));
      d.fail(key, "unknown key; allowed keys here are {" + list + "}");
    }
  }
}

PlacementWindow parsePlacement(const ConfigNode& p, const PlacementWindow& fallback) {
  p.allowOnly({"x_m", "y_m", "yaw_deg"});
  PlacementWindow w = fallback;
  w.x_m = parseRange(p, "x_m", fallback.x_m, -0.2, 0.2);
  w.y_m = parseRange(p, "y_m", fallback.y_m, -0.2, 0.2);
  const Range yaw_deg = parseRange(p, "yaw_deg", {fallback.yaw_rad.min * 180 / kPi, fallback.yaw_rad.max * 180 / kPi}, -180, 180);
  w.yaw_rad = {yaw_deg.min * kPi / 180, yaw_deg.max * kPi / 180};
  return w;
}

CategorySpec parseCategory(const ConfigNode& c, const YAML::Node& raw, const PlacementWindow& placement) {
  c.allowOnly({"name", "class", "tolerance", "region", "ycb", "geometry", "mass_g", "material", "size_scale",
               "placement", "damage", "sources"});
  CategorySpec s;
  s.name = c.text("name");
  s.material_class = parseEnum<MaterialClass>(c, "class", kClassNames);
  s.tolerance = parseEnum<Tolerance>(c, "tolerance", kToleranceNames);
  s.region = parseEnum<Region>(c, "region", kRegionNames);
  s.ycb_id = c.text("ycb", "");
  s.geometry = parseGeometry(c.map("geometry"));
  if (c.has("mass_g")) s.declared_mass_kg = c.numberIn("mass_g", 0.1, 5000) * 1e-3;

  const ConfigNode m = c.map("material");
  m.allowOnly({"youngs_modulus_Pa", "poisson_ratio", "density_kg_m3", "damping_s", "friction"});
  // Bounds: E from ultra-soft gel to stiff plastic; nu below 0.49 (the FEM locks near 0.5).
  s.variation.youngs_modulus_Pa = parseVaried(m, raw["material"], "youngs_modulus_Pa", 100, 1e10);
  s.variation.poisson_ratio = parseVaried(m, raw["material"], "poisson_ratio", 0, 0.49);
  s.variation.density_kg_m3 = parseVaried(m, raw["material"], "density_kg_m3", 1, 3000);
  s.variation.damping_s = parseVaried(m, raw["material"], "damping_s", 0, 1);
  s.variation.friction = parseVaried(m, raw["material"], "friction", 0, 2);
  s.nominal.youngs_modulus_Pa = s.variation.youngs_modulus_Pa.nominal;
  s.nominal.poisson_ratio = s.variation.poisson_ratio.nominal;
  s.nominal.density_kg_m3 = s.variation.density_kg_m3.nominal;
  s.nominal.damping_s = s.variation.damping_s.nominal;
  s.nominal.friction = s.variation.friction.nominal;

  s.size_scale = parseRange(c, "size_scale", {1, 1}, 0.5, 2.0);
  s.placement = c.has("placement") ? parsePlacement(c.map("placement"), placement) : placement;

  const ConfigNode d = c.map("damage");
  rejectUnknownDamageKeys(raw["damage"], d, damageRuleFor(s.material_class));
  s.damage_thresholds = parseDamage(d, damageRuleFor(s.material_class), s.damage_rule, s.threshold_scale);
  s.sources = c.text("sources");

  // Build, validate, then run: a geometry that cannot be meshed, or a mesh that does not carry the
  // measured mass, is an input error now rather than a surprise in trial 4,000.
  TetMesh mesh;
  try {
    mesh = buildMesh(s, 1.0);
    validate(mesh);
  } catch (const InputError& e) {
    c.fail("geometry", std::string("cannot be meshed: ") + e.what());
  } catch (const InvariantError& e) {
    c.fail("geometry", std::string("gives an invalid mesh: ") + e.what());
  }
  if (s.declared_mass_kg) {
    const double mass = s.nominal.density_kg_m3 * totalVolume(mesh);
    if (std::abs(mass - *s.declared_mass_kg) > kDeclaredMassTolerance * *s.declared_mass_kg) {
      std::ostringstream msg;
      msg << "density x mesh volume = " << mass * 1e3 << " g differs from mass_g = " << *s.declared_mass_kg * 1e3
          << " g by more than " << kDeclaredMassTolerance * 100 << " % (mesh volume " << totalVolume(mesh) * 1e6
          << " cm^3: set density_kg_m3 to " << *s.declared_mass_kg / totalVolume(mesh) << ")";
      m.fail("density_kg_m3", msg.str());
    }
  }
  return s;
}

ObjectCatalog parseRoot(const YAML::Node& root_node, const std::string& origin) {
  const ConfigNode root(root_node, origin, "");
  root.allowOnly({"format", "placement", "categories"});
  if (root.text("format") != kFormat)
    root.fail("format", std::string("expected '") + kFormat + "', found " + textForMessage(root.text("format")));
  PlacementWindow placement;
  if (root.has("placement")) placement = parsePlacement(root.map("placement"), placement);
  const YAML::Node list = root_node["categories"];
  if (!list.IsDefined() || !list.IsSequence() || list.size() == 0)
    root.fail("categories", "expected a non-empty list of categories");
  ObjectCatalog catalog;
  catalog.source_file = origin;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    std::string label = "categories[" + std::to_string(i) + "]";
    if (!item.IsMap()) root.fail("categories", "element " + std::to_string(i) + ": expected a map");
    // Fields are reported under the category's name, so that an error says which object is wrong.
    if (item["name"].IsDefined() && item["name"].IsScalar()) label = "categories." + item["name"].Scalar();
    const ConfigNode node(item, origin, label);
    CategorySpec spec = parseCategory(node, item, placement);
    if (!seen.insert(spec.name).second) node.fail("name", "duplicate category name '" + spec.name + "'");
    catalog.categories.push_back(std::move(spec));
  }
  return catalog;
}

}  // namespace

std::string_view toString(MaterialClass c) { return kClassNames[static_cast<int>(c)]; }
std::string_view toString(Tolerance t) { return kToleranceNames[static_cast<int>(t)]; }
std::string_view toString(Region r) { return kRegionNames[static_cast<int>(r)]; }
std::string_view toString(Generator g) { return kGeneratorNames[static_cast<int>(g)]; }

DamageRule damageRuleFor(MaterialClass c) {
  switch (c) {
    case MaterialClass::fruit:
    case MaterialClass::vegetable: return DamageRule::bruise_pressure;
    case MaterialClass::foam_polyurethane:
    case MaterialClass::sponge:
    case MaterialClass::baked_goods: return DamageRule::permanent_set;
    case MaterialClass::thin_plastic_shell:
    case MaterialClass::foam_container: return DamageRule::shell_buckling;
    case MaterialClass::soft_packaging: return DamageRule::tearing_strain;
    case MaterialClass::silicone: return DamageRule::elongation_at_break;
  }
  throw InvariantError("object_catalog: unknown MaterialClass value");
}

Range allowedCompressiveStrain(Tolerance t) {
  // Nominal compressive strain a grasp may impose; the bands are the catalog's declared semantics.
  switch (t) {
    case Tolerance::very_low: return {0.0, 0.03};
    case Tolerance::low: return {0.03, 0.08};
    case Tolerance::medium: return {0.08, 0.15};
    case Tolerance::high: return {0.15, 0.30};
    case Tolerance::very_high: return {0.30, 0.60};
  }
  throw InvariantError("object_catalog: unknown Tolerance value");
}

const CategorySpec& ObjectCatalog::find(const std::string& name) const {
  for (const auto& c : categories)
    if (c.name == name) return c;
  throw InputError(source_file, "categories", "no category named '" + name + "'");
}

std::string defaultCatalogPath() { return std::string(TWIN_ASSETS_DIR) + "/objects/catalog.yaml"; }

ObjectCatalog loadObjectCatalog(const std::string& path) {
  return parseObjectCatalog(readTextFile(path, "the object catalog, a YAML file"), path);
}

ObjectCatalog parseObjectCatalog(const std::string& yaml_text, const std::string& origin) {
  const YAML::Node root = parseYamlText(yaml_text, origin);
  if (!root.IsMap()) throw InputError(origin, "", "expected a map with format, placement and categories");
  return parseRoot(root, origin);
}

TetMesh buildMesh(const CategorySpec& spec, double scale) {
  TWIN_DEMAND(scale > 0 && std::isfinite(scale), "buildMesh: scale must be positive");
  const GeometrySpec& g = spec.geometry;
  const double h = g.cell_size_m * scale;
  switch (g.generator) {
    case Generator::sphere: return makeSphere(g.radius_m * scale, h);
    case Generator::ellipsoid: return makeEllipsoid(g.extents_m * scale, h);
    case Generator::box: return makeBox(g.extents_m * scale, h);
    case Generator::cylinder: return makeCylinder(g.radius_m * scale, g.height_m * scale, h);
    case Generator::curved_fruit:
      return makeCurvedFruit(g.length_m * scale, g.radius_m * scale, g.curvature_radius_m * scale, h, g.tip_ratio);
    case Generator::hollow_box:
      return makeHollowBox(g.extents_m * scale, g.wall_m * scale, h, g.open_top, g.min_wall_cells);
    case Generator::hollow_cylinder:
      return makeHollowCylinder(g.radius_m * scale, g.height_m * scale, g.wall_m * scale, h, g.open_top,
                                g.min_wall_cells);
  }
  throw InvariantError("object_catalog: unknown Generator value");
}

double nominalMassKg(const CategorySpec& spec) { return spec.nominal.density_kg_m3 * totalVolume(buildMesh(spec, 1.0)); }

}  // namespace twin
