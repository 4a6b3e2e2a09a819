// twin: the command line of the flexible-grasping digital twin.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include "apps/bench_command.h"
#include "apps/catalog_command.h"
#include "apps/run_command.h"
#include "core/error.h"
#include "sim/bullet_version.h"

#ifdef TWIN_HAVE_CALIBRATION
#include "apps/calibrate_command.h"
#endif

namespace {

/// What a command printed to stdout (a catalog, a prediction's CSV) is its result: when it could not
/// all be written (`twin catalog > file` on a full disk), say so and fail, rather than exit 0 with a
/// cut-short file.
int withStdoutWritten(int rc) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return rc;
  std::cerr << "twin: error: cannot write the standard output (" << std::strerror(errno)
            << "; is the disk full?): what was printed is incomplete" << std::endl;
  return rc == 0 ? 2 : rc;
}

int runCommandLine(int argc, char** argv) {
  CLI::App app{"Flexible-grasping digital twin (UR5e + gripper + soft objects in Bullet)"};
  app.require_subcommand(1);
  // The engine beside the twin's own version: summaries record it, and a bug report needs both.
  app.set_version_flag("--version", std::string("twin ") + TWIN_VERSION + " (Bullet " + twin::bulletVersionString() + ")");
  app.footer(
      "Exit codes (README.md, \"Exit codes\"):\n"
      "  0    ran (for a trial, read summary.json's success)\n"
      "  2    bad input: the message names the file, the field and what was expected; earlier outputs are kept\n"
      "  3    simulation failure (NaN, runaway energy): reported, never counted as a success\n"
      "  4    environment or internal error (e.g. no EGL display for the camera)\n"
      "  130  interrupted by Ctrl-C (143: SIGTERM); twin run keeps the trace so far, writes no summary");
  twin::addRunCommand(app);
  twin::addBenchCommand(app);
  addCatalogCommand(app);
#ifdef TWIN_HAVE_CALIBRATION
  addCalibrateCommand(app);
#endif
  // CLI11 says only "A subcommand is required" for a word it does not know: name it and the commands.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "twin: error: unknown command '" << argv[1] << "'; expected one of " << names
                << " (twin --help lists them)" << std::endl;
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return app.exit(e);  // the exit code a command chose
  } catch (const CLI::ParseError& e) {
    // --help (0), or a usage error: an option's value or a missing argument is bad input, exit 2
    // as the README's exit codes say, not CLI11's own codes (105, 106, ...).
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const twin::InputError& e) {
    std::cerr << "twin: error: " << e.what() << std::endl;  // bad input a command did not catch itself
    return 2;
  } catch (const std::exception& e) {
    // The last resort: an error no command turned into a message of its own (e.g. no EGL for the
    // camera) still gets one and an exit code, not an abort.
    std::cerr << "twin: error: " << e.what() << std::endl;
    return 4;  // 3 means a simulation failure (README, "Exit codes")
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return withStdoutWritten(runCommandLine(argc, argv)); }
