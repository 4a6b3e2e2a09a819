#include "sim/scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/config.h"
#include "core/error.h"
#include "sim/catalog_overlay_loader.h"
#include "sim/object_catalog.h"
#include "sim/tet_mesh_generators.h"
#include "sim/urdf_loader.h"

namespace twin {
namespace {

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

SoftMaterial parseMaterial(const ConfigNode& n, SoftMaterial m) {
  n.allowOnly({"youngs_modulus_Pa", "poisson_ratio", "density_kg_m3", "damping_s", "friction"});
  m.youngs_modulus_Pa = n.numberIn("youngs_modulus_Pa", m.youngs_modulus_Pa, 1e2, 1e10);
  m.poisson_ratio = n.numberIn("poisson_ratio", m.poisson_ratio, 0.0, 0.49);
  m.density_kg_m3 = n.numberIn("density_kg_m3", m.density_kg_m3, 1.0, 2e4);
  m.damping_s = n.numberIn("damping_s", m.damping_s, 0.0, 1.0);
  m.friction = n.numberIn("friction", m.friction, 0.0, 5.0);
  return m;
}

// The largest mesh a described object may have. A step's cost grows faster than the node count
// (README, Speed: 16 ms a physics step at 1,728 nodes; measured 2026-12-14, a 0.3 m ball of 5,832
// nodes simulated its first second within 90 s of wall time, one of 19,683 had not in 90 s), and
// that ball at the 2 mm cell the range allows would be 3.4 million nodes, which filled 4 GB
// and printed no progress in two minutes.
constexpr long long kMaxObjectNodes = 20000;

// The generators' own grid (sim/tet_mesh_generators.h): cellsAlong cells per axis, at least 2
// for the round shapes, 1 for a box; nodes = product of (cells + 1).
long long objectNodeCount(const std::string& shape, const Eigen::Vector3d& size_m, double cell_size_m) {
  const int min_cells = shape == "box" ? 1 : 2;
  long long nodes = 1;
  for (int a = 0; a < 3; ++a) nodes *= cellsAlong(size_m[a], cell_size_m, min_cells) + 1;
  return nodes;
}

void checkNodeBudget(const ConfigNode& n, const ObjectSpec& o) {
  const long long nodes = objectNodeCount(o.shape, o.size_m, o.cell_size_m);
  if (nodes <= kMaxObjectNodes) return;
  double cell = o.cell_size_m;  // the smallest cell within budget, to 2 significant digits
  while (objectNodeCount(o.shape, o.size_m, cell) > kMaxObjectNodes) cell *= 1.01;
  const double scale = std::pow(10.0, std::floor(std::log10(cell)) - 1);
  cell = std::ceil(cell / scale) * scale;
  char text[256];
  std::snprintf(text, sizeof text,
                "%g m cuts this %s into %lld nodes, more than the %lld the twin accepts (a physics step "
                "costs 16 ms at 1,728 nodes and grows faster than the count); use a cell of at least %g m",
                o.cell_size_m, o.shape.c_str(), nodes, kMaxObjectNodes, cell);
  n.fail("cell_size_m", text);
}

ObjectSpec parseObject(const ConfigNode& n) {
  ObjectSpec o;
  n.allowOnly({"category", "catalog_overlay", "damage_like", "vary", "name", "shape", "size_m", "cell_size_m",
               "position_xy_m", "yaw_deg", "material"});
  o.category = n.text("category", "");
  o.vary = n.boolean("vary", false);
  if (n.has("catalog_overlay")) {
    if (o.category.empty()) n.fail("catalog_overlay", "applies to a catalog object: set object.category as well");
    std::filesystem::path p = n.text("catalog_overlay");
    if (p.is_relative()) p = std::filesystem::path(n.file()).parent_path() / p;
    if (!std::filesystem::exists(p)) n.fail("catalog_overlay", "file not found: " + p.string());
    o.catalog_overlay = p.string();
  }
  if (!o.category.empty()) {
    // The overlay is read (and so validated) here too: its errors, which name the overlay file and
    // its field, come before anything is simulated.
    const ObjectCatalog catalog = loadObjectCatalogFor(o);
    try {
      (void)catalog.find(o.category);
    } catch (const InputError& e) {
      n.fail("category", std::string("not in the object catalog (") + e.what() + ")");
    }
  }
  o.damage_like = n.text("damage_like", "");
  if (!o.damage_like.empty()) {
    if (!o.category.empty()) n.fail("damage_like", "is for objects described here; a catalog object has its own damage rule");
    try {
      (void)loadObjectCatalogFor(o).find(o.damage_like);
    } catch (const InputError& e) {
      n.fail("damage_like", std::string("not in the object catalog (") + e.what() + ")");
    }
  }
  o.name = n.text("name", o.category.empty() ? o.name : o.category);
  o.shape = n.choice("shape", o.shape, {"sphere", "ellipsoid", "box"});
  o.size_m = vec3(n.vector("size_m", 3, {o.size_m.x(), o.size_m.y(), o.size_m.z()}));
  for (int i = 0; i < 3; ++i)
    if (o.size_m[i] < 0.005 || o.size_m[i] > 0.3) n.fail("size_m", "each extent must be in [0.005, 0.3] m");
  if (o.shape == "sphere" && (o.size_m.x() != o.size_m.y() || o.size_m.y() != o.size_m.z()))
    n.fail("size_m", "a sphere needs three equal extents (its diameter); use shape: ellipsoid");
  o.cell_size_m = n.numberIn("cell_size_m", o.cell_size_m, 0.002, 0.1);
  const auto xy = n.vector("position_xy_m", 2, {o.position_xy_m.x(), o.position_xy_m.y()});
  o.position_xy_m = {xy[0], xy[1]};
  o.yaw_rad = n.numberIn("yaw_deg", 0.0, -180.0, 180.0) * M_PI / 180.0;
  if (auto m = n.optionalMap("material")) o.material = parseMaterial(*m, o.material);
  if (o.category.empty()) checkNodeBudget(n, o);  // a catalog object brings its own mesh
  return o;
}

GraspPlan parseGrasp(const ConfigNode& n) {
  GraspPlan g;
  n.allowOnly({"pregrasp_height_m", "move_s", "approach_s", "grasp_force_N", "close_speed_m_s", "close_s",
               "lift_height_m", "lift_s", "hold_s", "place_s", "release_s", "max_slip_m"});
  g.auto_grip_force = n.has("grasp_force_N") && n.text("grasp_force_N") == "auto";
  g.pregrasp_height_m = n.numberIn("pregrasp_height_m", g.pregrasp_height_m, 0.01, 0.5);
  g.move_s = n.numberIn("move_s", g.move_s, 0.0, 30.0);
  g.approach_s = n.numberIn("approach_s", g.approach_s, 0.05, 30.0);
  if (!g.auto_grip_force) g.grasp_force_N = n.numberIn("grasp_force_N", g.grasp_force_N, 0.05, 235.0);
  g.close_speed_m_s = n.numberIn("close_speed_m_s", g.close_speed_m_s, 0.001, 0.15);
  g.close_s = n.numberIn("close_s", g.close_s, 0.05, 30.0);
  g.lift_height_m = n.numberIn("lift_height_m", g.lift_height_m, 0.0, 0.5);
  g.lift_s = n.numberIn("lift_s", g.lift_s, 0.05, 30.0);
  // Success is judged over the hold (held by both pads, lift, slip): a hold of 0 s was in the range
  // and made every scripted trial fail with "never reached the hold". 10 ms is 5 control cycles.
  g.hold_s = n.numberIn("hold_s", g.hold_s, 0.01, 60.0);
  g.place_s = n.numberIn("place_s", g.place_s, 0.05, 30.0);
  g.release_s = n.numberIn("release_s", g.release_s, 0.05, 30.0);
  g.max_slip_m = n.numberIn("max_slip_m", g.max_slip_m, 0.0, 0.1);
  return g;
}

void parsePhysics(const ConfigNode& n, Scenario& s) {
  n.allowOnly({"rate_hz", "substeps", "cg_tolerance", "cg_max_iterations", "contact_iterations"});
  // 500 Hz is the slowest rate with whole steps in the 2 ms control period (the range said 250,
  // which no check below lets through).
  const double rate = n.numberIn("rate_hz", 2000.0, 500.0, 20000.0);
  const double period_us = 1e6 / rate;
  if (std::abs(period_us - std::round(period_us)) > 1e-9 || static_cast<long long>(std::round(period_us)) % 2 != 0 ||
      2000 % static_cast<long long>(std::round(period_us)) != 0)
    n.fail("rate_hz", "must divide the 2 ms control period into whole steps (e.g. 500, 1000, 2000, 4000)");
  s.physics.step_us = static_cast<TimeUs>(std::round(period_us));
  if (n.has("substeps") && n.text("substeps") != "auto") {
    s.physics.substeps = static_cast<int>(n.integer("substeps", 1, 1, 64));
    s.auto_substeps = false;
  }
  s.physics.cg_tolerance = n.numberIn("cg_tolerance", s.physics.cg_tolerance, 1e-12, 1e-1);
  s.physics.cg_max_iterations = static_cast<int>(n.integer("cg_max_iterations", s.physics.cg_max_iterations, 1, 100000));
  s.physics.contact_iterations = static_cast<int>(n.integer("contact_iterations", s.physics.contact_iterations, 1, 1000));
}

}  // namespace

ObjectCatalog loadObjectCatalogFor(const ObjectSpec& object) {
  return loadObjectCatalogWithOverlay(defaultCatalogPath(), object.catalog_overlay);
}

double Scenario::durationSeconds() const {
  const auto& g = grasp;
  return g.move_s + g.approach_s + g.close_s + g.lift_s + g.hold_s + g.place_s + g.release_s;
}

Scenario parseScenario(const ConfigNode& root) {
  Scenario s;
  s.source_file = root.file();
  root.allowOnly({"name", "seed", "physics", "robot", "table", "object", "grasp", "sensors", "controller", "output"});
  // Unnamed, a scenario is called after its file, not after the default scenario.
  const std::string stem = std::filesystem::path(root.file()).stem().string();
  s.name = root.text("name", stem.empty() ? s.name : stem);
  s.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, (1LL << 62)));
  if (auto p = root.optionalMap("physics")) parsePhysics(*p, s);
  s.robot_urdf = defaultRobotUrdfPath();
  if (auto r = root.optionalMap("robot")) {
    r->allowOnly({"urdf"});
    if (r->has("urdf")) {
      std::filesystem::path p = r->text("urdf");
      if (p.is_relative()) p = std::filesystem::path(root.file()).parent_path() / p;
      if (!std::filesystem::exists(p)) r->fail("urdf", "file not found: " + p.string());
      s.robot_urdf = p.string();
    }
  }
  if (auto t = root.optionalMap("table")) {
    t->allowOnly({"friction"});
    s.table_friction = t->numberIn("friction", s.table_friction, 0.0, 5.0);
  }
  if (auto o = root.optionalMap("object")) s.object = parseObject(*o);
  if (auto g = root.optionalMap("grasp")) s.grasp = parseGrasp(*g);
  s.sensors = root.optionalMap("sensors");
  s.controller = root.optionalMap("controller");
  if (auto out = root.optionalMap("output")) {
    out->allowOnly({"trace_rate_hz"});
    s.trace_rate_hz = out->numberIn("trace_rate_hz", s.trace_rate_hz, 1.0, 2000.0);
    // A row is written at the physics step that lands on the trace period: a period that is not a
    // whole number of steps would only meet a step every least common multiple of the two.
    const double period_steps = 1e6 / s.trace_rate_hz / static_cast<double>(s.physics.step_us);
    if (std::abs(period_steps - std::round(period_steps)) > 1e-9 || std::round(period_steps) < 1) {
      std::string examples;
      for (int hz : {2000, 1000, 500, 250, 200, 100, 50, 10})
        if (1000000 % hz == 0 && (1000000 / hz) % s.physics.step_us == 0) examples += (examples.empty() ? "" : ", ") + std::to_string(hz);
      out->fail("trace_rate_hz", "its period must be a whole number of physics steps of " + std::to_string(s.physics.step_us) +
                                     " us (physics.rate_hz), e.g. " + examples);
    }
  }
  return s;
}

Scenario loadScenario(const std::string& path) { return parseScenario(ConfigNode::loadFile(path)); }

Scenario loadScenario(const std::string& path, const std::vector<ConfigOverride>& overrides, const std::string& option) {
  Scenario s = parseScenario(loadConfigWithOverrides(path, overrides, option));
  for (const ConfigOverride& o : overrides) s.overrides.push_back(o.text());
  return s;
}

}  // namespace twin
