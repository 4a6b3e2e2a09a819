#include "apps/bench_command.h"
#include "apps/bench_camera_scene.h"
#include "apps/bench_tactile_scene.h"
#include "apps/bench_sensor_cost.h"

#include <cfloat>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/cli_checks.h"
#include "core/error.h"
#include "sim/bullet_version.h"
#include "sim/compression_rig.h"
#include "sim/episode.h"
#include "sim/scenario.h"
#include "sim/tet_mesh_generators.h"

#ifdef TWIN_HAVE_SENSORS
#include "sensors/rig/sensor_rig_config.h"
#endif

namespace twin {
namespace {

struct BenchOptions {
  int max_nodes = 1000;
  bool skip_grasp = false;
  int sensor_repeats = 0;  // > 0: also measure the sensors' cost on the scenario, this many times
  bool camera = false;     // also time camera frames on the scenario's own scene
  bool tactile = false;    // also time tactile frames on the scenario's own contacts
  std::string scenario = std::string(TWIN_ASSETS_DIR) + "/scenarios/default_grasp.yaml";
};

/// Bullet's own deformable defaults as PyBullet configures them: its float build's CG tolerance
/// (SIMD_EPSILON = FLT_EPSILON), 300 iterations and the stock Neo-Hookean force (no damping
/// diagonal in the preconditioner); contact settings as ours.
PhysicsSettings bulletDefaults() {
  PhysicsSettings s;
  s.cg_tolerance = FLT_EPSILON;
  s.damping_preconditioner = false;
  s.cg_max_iterations = 300;
  return s;
}

void benchStepCost(const BenchOptions& o) {
  std::printf("## Soft-contact step cost (50 mm cube, E = 50 kPa, nu = 0.3, rho = 200, 3 %% compression by a plate)\n");
  std::printf("Physics step 500 us (2 kHz), substeps from the stable-step rule; ms per physics step while the\n");
  std::printf("plate holds; accuracy = plate force / (E A strain).\n\n");
  std::printf("| nodes | substeps | CG 1e-4 ms/step | accuracy | CG 1e-5 ms/step | accuracy | Bullet-default ms/step | accuracy | speed-up (1e-4 / 1e-5) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  SoftMaterial mat;
  mat.youngs_modulus_Pa = 5e4;
  mat.density_kg_m3 = 200;
  mat.friction = 0;
  CompressionSetup setup;
  setup.settle_steps = 200;
  setup.ramp_steps = 400;
  setup.hold_steps = 200;
  setup.average_steps = 100;
  for (int n = 4; (n + 1) * (n + 1) * (n + 1) <= o.max_nodes; ++n) {
    const TetMesh cube = makeBox({0.05, 0.05, 0.05}, Eigen::Vector3i(n, n, n));
    setup.press_m = 0.0015;
    PhysicsSettings loose;
    loose.cg_tolerance = 1e-4;  // the default grasp scenario's setting
    const CompressionResult fast = runCompression(cube, mat, setup, loose);
    const CompressionResult tuned = runCompression(cube, mat, setup);
    const CompressionResult anchor = runCompression(cube, mat, setup, bulletDefaults());
    const auto accuracy = [&](const CompressionResult& r) {
      const double strain = r.approach_m / r.free_height_m;
      return r.force_plate_N / (mat.youngs_modulus_Pa * 0.05 * 0.05 * strain);
    };
    std::printf("| %d | %d | %.2f | %.3f | %.2f | %.3f | %.2f | %.3f | %.1fx / %.1fx |\n", tuned.nodes, tuned.substeps,
                fast.ms_per_step_hold, accuracy(fast), tuned.ms_per_step_hold, accuracy(tuned), anchor.ms_per_step_hold,
                accuracy(anchor), anchor.ms_per_step_hold / fast.ms_per_step_hold,
                anchor.ms_per_step_hold / tuned.ms_per_step_hold);
    std::fflush(stdout);
  }
}

void benchGrasp(const BenchOptions& o) {
  const Scenario s = loadScenario(o.scenario);
  std::ostringstream trace;
  const EpisodeSummary r = runScriptedEpisode(s, trace);
  std::printf("\n## Default grasp scenario (%s)\n\n", s.name.c_str());
  std::printf("| object nodes | substeps | sim time s | wall time s | real-time factor | success |\n|---|---|---|---|---|---|\n");
  std::printf("| %d | %d | %.2f | %.2f | %.3f | %s |\n", r.object_nodes, r.substeps, r.sim_time_s, r.wall_time_s,
              r.real_time_factor, r.success ? "yes" : "no");
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure physics step cost and the default grasp's real-time factor (one core)");
  cmd->add_option("--max-nodes", o->max_nodes,
                  "Largest soft body in the step-cost sweep, in nodes (its smallest cube has 125: below that the "
                  "sweep's table is left empty)")
      ->check(cli::integerIn(1, 1000000, "a positive integer number of nodes (at most 1000000)"))
      ->capture_default_str();
  cmd->add_flag("--skip-grasp", o->skip_grasp,
                "Skip the real-time-factor run of the scenario's scripted grasp (the step-cost sweep and any "
                "--sensors/--camera/--tactile still run)");
  cmd->add_option("--sensors", o->sensor_repeats,
                  "Also measure what the emulated sensors (and --dump) add to the scenario's wall time; N runs each")
      ->check(cli::integerIn(1, 20, "an integer in [1, 20]"));
  cmd->add_flag("--camera", o->camera,
                "Also time the camera frame (render + readback + D435i model) on the scenario's own scene, at every "
                "camera period of its scripted grasp (set LP_NUM_THREADS for llvmpipe's rasteriser threads)");
  cmd->add_flag("--tactile", o->tactile,
                "Also time the tactile frame (both pads: contact input, image and features) on the scenario's own "
                "contacts, at every tactile period of its scripted grasp");
  cmd->add_option("--scenario", o->scenario, "Scenario whose grasp is run (real-time factor, --sensors, --camera, --tactile)")
      ->capture_default_str();
  cmd->callback([o]() {
    // The scenario first, and its sensors section in every mode (as `twin run` checks it): a bad
    // file is an error naming it before the sweep's minutes, even where nothing would load it.
    try {
      const Scenario s = loadScenario(o->scenario);
#ifdef TWIN_HAVE_SENSORS
      if (s.sensors) loadSensorRigSettings(*s.sensors, s.physics.step_us);
#endif
      std::printf("# twin bench (Bullet %s, one thread)\n\n", bulletVersionString().c_str());
      benchStepCost(*o);
      if (!o->skip_grasp) benchGrasp(*o);
      if (o->sensor_repeats > 0) benchSensorCost(o->scenario, o->sensor_repeats);
      if (o->camera) benchCameraScene(o->scenario);
      if (o->tactile) benchTactileScene(o->scenario);
    } catch (const InputError& e) {
      // Also one found once the grasp is set up (an object out of the arm's reach): the scenario's.
      std::cerr << "twin bench: error: " << namingFile(e, o->scenario).what() << std::endl;
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace twin
