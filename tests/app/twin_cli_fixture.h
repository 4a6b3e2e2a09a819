#pragma once
// What the command-line tests share: running `twin` as a user would (a shell, its output captured),
// throwaway folders, an earlier run's outputs to protect, and a short variant of the default scenario.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace twin_cli_test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs a shell command line with stdout and stderr captured into *output; returns its exit status
/// (-1 if the shell itself did not exit: never mistaken for a success).
inline int runShell(const std::string& command, std::string* output) {
  const fs::path log = fs::temp_directory_path() / ("twin_cli_" + std::to_string(::getpid()) + ".log");
  const int rc = std::system((command + " > " + log.string() + " 2>&1").c_str());
  if (output) *output = slurp(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// `twin ARGS`, as typed at a shell.
inline int runTwin(const std::string& args, std::string* output) {
  return runShell(std::string(TWIN_TWIN_EXE) + " " + args, output);
}

/// An empty folder of this test's own under the temp folder (any earlier one removed).
inline fs::path freshDir(const std::string& stem) {
  const fs::path dir = fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// An output folder holding an earlier run's summary, which a failed run must leave alone.
inline const char* const kEarlierSummary = "{\"earlier\": true}\n";
inline void seedEarlierOutputs(const fs::path& out_dir) {
  fs::create_directories(out_dir);
  std::ofstream(out_dir / "summary.json") << kEarlierSummary;
}

inline std::string defaultScenario() { return std::string(TWIN_SOURCE_DIR) + "/assets/scenarios/default_grasp.yaml"; }

/// A short variant of the default scenario (same object, a 0.2 s hold).
inline fs::path writeShortScenario(const fs::path& dir) {
  std::ofstream(dir / "short.yaml") << "name: short\nseed: 3\nrobot:\n  urdf: " << TWIN_SOURCE_DIR
                                     << "/assets/robots/ur5e_gripper.urdf\nobject:\n  cell_size_m: 0.013\n"
                                        "  size_m: [0.065, 0.065, 0.065]\n  material: {density_kg_m3: 348}\n"
                                        "grasp:\n  grasp_force_N: 2.0\n  hold_s: 0.2\n";
  return dir / "short.yaml";
}

/// A scenario of the catalog's foam ball, named after its file; `object_extra` adds lines to its
/// object section (indented two spaces, e.g. "  vary: true\n").
inline fs::path writeCatalogScenario(const fs::path& dir, const std::string& file, int seed,
                                     const std::string& object_extra = "") {
  std::ofstream(dir / file) << "seed: " << seed << "\nrobot:\n  urdf: " << TWIN_SOURCE_DIR
                            << "/assets/robots/ur5e_gripper.urdf\nobject:\n  category: foam_ball\n" << object_extra;
  return dir / file;
}

/// `twin run` arguments of a closed-loop trial of the full method ended after `seconds`: short
/// enough for a test, and the object's pose is in its trace from the first row.
inline std::string shortClosedLoopRun(const fs::path& scenario, const fs::path& out, double seconds,
                                      const std::string& extra = "") {
  return "run " + scenario.string() + " --out " + out.string() + " --method full --max-duration " +
         std::to_string(seconds) + " " + extra;
}

}  // namespace twin_cli_test
