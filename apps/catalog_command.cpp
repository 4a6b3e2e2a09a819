#include "apps/catalog_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/json_writer.h"
#include "sim/catalog_overlay_loader.h"
#include "sim/object_catalog.h"
#include "sim/tet_mesh.h"

namespace {

struct CatalogArgs {
  std::string path;
  std::string overlay;  // a twin-catalog-overlay-v1 file to apply (sim/catalog_overlay_loader.h)
  bool json = false;
};

std::string str(std::string_view v) { return std::string(v); }

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// JSON object from already rendered values (core/json_writer.h has no arrays).
std::string object(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string s = "{";
  for (std::size_t i = 0; i < fields.size(); ++i)
    s += (i ? ", " : "") + twin::JsonObject::quote(fields[i].first) + ": " + fields[i].second;
  return s + "}";
}

std::string vec3(const Eigen::Vector3d& v) { return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]"; }

// The generator's arguments as the catalog file names them (m), plus the mesh's node count.
std::string geometryJson(const twin::GeometrySpec& g, std::size_t nodes) {
  using twin::Generator;
  std::vector<std::pair<std::string, std::string>> f{{"generator", twin::JsonObject::quote(str(toString(g.generator)))}};
  switch (g.generator) {
    case Generator::sphere: f.push_back({"radius_m", number(g.radius_m)}); break;
    case Generator::ellipsoid: f.push_back({"radii_m", vec3(g.extents_m)}); break;
    case Generator::box:
    case Generator::hollow_box: f.push_back({"size_m", vec3(g.extents_m)}); break;
    case Generator::cylinder:
    case Generator::hollow_cylinder:
      f.push_back({"radius_m", number(g.radius_m)});
      f.push_back({"height_m", number(g.height_m)});
      break;
    case Generator::curved_fruit:
      f.push_back({"length_m", number(g.length_m)});
      f.push_back({"radius_m", number(g.radius_m)});
      f.push_back({"curvature_radius_m", number(g.curvature_radius_m)});  // null = straight
      f.push_back({"tip_ratio", number(g.tip_ratio)});
      break;
  }
  if (g.generator == Generator::hollow_box || g.generator == Generator::hollow_cylinder) {
    f.push_back({"wall_m", number(g.wall_m)});
    f.push_back({"open_top", g.open_top ? "true" : "false"});
  }
  f.push_back({"cell_size_m", number(g.cell_size_m)});
  f.push_back({"nodes", std::to_string(nodes)});
  return object(f);
}

std::string thresholdsJson(const twin::DamageThresholds& t) {
  std::vector<std::pair<std::string, std::string>> f;
  for (twin::DamageCriterion c : twin::allDamageCriteria())
    if (t[c]) f.push_back({str(toString(c)), number(*t[c])});
  return object(f);
}

void printJson(const twin::ObjectCatalog& catalog) {
  std::cout << "[\n";
  for (std::size_t i = 0; i < catalog.categories.size(); ++i) {
    const auto& s = catalog.categories[i];
    const twin::TetMesh mesh = twin::buildMesh(s, 1.0);
    const double mass_g = s.nominal.density_kg_m3 * twin::totalVolume(mesh) * 1e3;
    const auto q = [](std::string_view v) { return twin::JsonObject::quote(std::string(v)); };
    std::cout << "  "
              << object({{"name", q(s.name)},
                         {"material", q(toString(s.material_class))},
                         {"tolerance", q(toString(s.tolerance))},
                         {"tolerance_strain", "[" + number(twin::allowedCompressiveStrain(s.tolerance).min) + ", " +
                                                  number(twin::allowedCompressiveStrain(s.tolerance).max) + "]"},
                         {"region", q(toString(s.region))},
                         {"ycb", s.ycb_id.empty() ? "null" : q(s.ycb_id)},
                         {"geometry", geometryJson(s.geometry, mesh.nodes.size())},
                         {"E_Pa", number(s.nominal.youngs_modulus_Pa)},
                         {"poisson_ratio", number(s.nominal.poisson_ratio)},
                         {"density_kg_m3", number(s.nominal.density_kg_m3)},
                         {"damping_s", number(s.nominal.damping_s)},
                         {"friction", number(s.nominal.friction)},
                         {"mass_g", number(mass_g)},
                         {"damage_rule", q(toString(s.damage_rule))},
                         {"damage_thresholds", thresholdsJson(s.damage_thresholds)},
                         {"sources", q(s.sources)}})
              << (i + 1 < catalog.categories.size() ? ",\n" : "\n");
  }
  std::cout << "]\n";
}

void printTable(const twin::ObjectCatalog& catalog, const std::vector<std::string>& overlaid, const std::string& overlay) {
  std::printf("%-24s %-19s %-10s %-12s %-16s %5s %10s %8s  %s\n", "name", "material", "tolerance", "region",
              "geometry", "nodes", "E_Pa", "mass_g", "damage_rule");
  for (const auto& s : catalog.categories) {
    const twin::TetMesh mesh = twin::buildMesh(s, 1.0);
    std::printf("%-24s %-19s %-10s %-12s %-16s %5zu %10.3g %8.1f  %s\n", s.name.c_str(),
                str(toString(s.material_class)).c_str(), str(toString(s.tolerance)).c_str(),
                str(toString(s.region)).c_str(), str(toString(s.geometry.generator)).c_str(), mesh.nodes.size(),
                s.nominal.youngs_modulus_Pa, s.nominal.density_kg_m3 * twin::totalVolume(mesh) * 1e3,
                str(toString(s.damage_rule)).c_str());
  }
  std::printf("%zu categories from %s\n", catalog.categories.size(), catalog.source_file.c_str());
  if (overlay.empty()) return;
  // Which values the overlay replaced, so that the table says what it shows.
  std::printf("overlay %s applied to %zu categories:\n", overlay.c_str(), overlaid.size());
  for (const std::string& name : overlaid) {
    const twin::CategorySpec& s = catalog.find(name);
    std::printf("  %-22s E %.4g Pa [%.4g, %.4g]", name.c_str(), s.nominal.youngs_modulus_Pa,
                s.variation.youngs_modulus_Pa.range.min, s.variation.youngs_modulus_Pa.range.max);
    for (twin::DamageCriterion c : twin::allDamageCriteria())
      if (s.damage_thresholds[c]) std::printf(", %s %.4g", str(toString(c)).c_str(), *s.damage_thresholds[c]);
    std::printf("\n");
  }
}

}  // namespace

void addCatalogCommand(CLI::App& app) {
  auto args = std::make_shared<CatalogArgs>();
  args->path = twin::defaultCatalogPath();
  CLI::App* cmd = app.add_subcommand("catalog", "List the object categories (material, tolerance, region, geometry, E, mass)");
  cmd->add_option("--catalog", args->path, "Object catalog YAML (default: the repository's assets/objects/catalog.yaml)");
  cmd->add_option("--overlay", args->overlay,
                  "Apply a catalog overlay (twin-catalog-overlay-v1, from `twin calibrate fit`) before listing");
  cmd->add_flag("--json", args->json, "Print a JSON array instead of a table");
  cmd->callback([args] {
    try {
      twin::ObjectCatalog catalog = twin::loadObjectCatalog(args->path);
      std::vector<std::string> overlaid;
      if (!args->overlay.empty()) overlaid = twin::applyCatalogOverlay(catalog, args->overlay);
      if (args->json) {
        printJson(catalog);
      } else {
        printTable(catalog, overlaid, args->overlay);
      }
    } catch (const twin::InputError& e) {
      // Same convention as `twin calibrate`: input errors exit with code 2 and say where.
      std::cerr << "twin catalog: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
}
