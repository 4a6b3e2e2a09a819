#include "apps/run_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <cmath>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <memory>
#include <vector>

#include "apps/cli_checks.h"
#include "apps/run_folders.h"
#include "core/atomic_file.h"
#include "core/config_overrides.h"
#include "core/error.h"
#include "core/folder_lock.h"
#include "core/interrupt.h"
#include "sim/episode.h"

#ifdef TWIN_HAVE_SENSORS
#include "sensors/png_writer.h"
#include "sensors/rig/episode_dump.h"
#include "sensors/rig/non_finite_watch.h"
#include "sensors/rig/sensor_rig.h"
#include "sensors/rig/sensor_rig_config.h"
#endif
#ifdef TWIN_HAVE_CONTROLLER
#include "apps/trial/closed_loop_trial.h"
#include "controller/grasp_methods.h"
#endif

namespace twin {
namespace {

constexpr double kMinDuration_s = 0.002;  // --max-duration: one control cycle
constexpr double kMaxDuration_s = 3600;

struct RunOptions {
  std::string scenario;
  std::string out_dir = "out/run";
  std::string dump_dir;  // empty: no sensors emulated, no images written
  std::string method;    // empty: the scripted grasp (known object pose); else the paper's stack or a baseline
  double max_duration_s = 25.0;
  long seed = -1;  // --seed: replaces the scenario's seed when >= 0
  std::vector<std::string> set;  // --set KEY=VALUE, in order
};

#ifdef TWIN_HAVE_SENSORS
/// The dump's name stamps for an episode of at most max_s, from its fastest image stream.
DumpStampWidths stampWidths(const SensorRigSettings& sensors, double max_s) {
  const TimeUs tactile = sensors.timing.tactile_period_us;
  return dumpStampWidthsFor(max_s, sensors.camera_enabled ? std::min(tactile, sensors.timing.camera_period_us) : tactile);
}

/// Finishes a dump and says what it holds.
void finishDump(EpisodeDump& dump, bool camera_enabled, bool interrupted) {
  const std::string sheet = dump.finish(interrupted ? EpisodeDump::Ending::kInterrupted : EpisodeDump::Ending::kComplete);
  const std::string as = interrupted ? ".interrupted" : "";
  const auto frames = [](int n, const char* stream) {
    return std::to_string(n) + " " + stream + (n == 1 ? " frame" : " frames");
  };
  std::cerr << "twin run: dumped " << frames(dump.cameraFrames(), "camera") << ", "
            << frames(dump.tactileFrames(), "tactile") << ", ft" << as << ".csv, tactile" << as << ".csv, camera" << as
            << ".csv"
            << (sheet.empty() ? std::string(" and no contact sheet (no image was delivered)")
                              : (dump.cameraFrames() > 0 ? ", depth_preview" + as + ".png and " : " and ") + sheet)
            << std::endl;
  // A period or latency as long as the episode is valid timing, but leaves its stream empty.
  std::vector<std::string> empty;
  if (dump.wrenchSamples() == 0) empty.push_back("F/T");
  if (dump.tactileFrames() == 0) empty.push_back("tactile");
  if (camera_enabled && dump.cameraFrames() == 0) empty.push_back("camera");
  std::string list;  // "F/T", "F/T or camera", "F/T, tactile or camera"
  for (std::size_t i = 0; i < empty.size(); ++i)
    list += (i == 0 ? "" : (i + 1 == empty.size() ? " or " : ", ")) + empty[i];
  if (!empty.empty())
    std::cerr << "twin run: warning: no " << list << " measurement was delivered in this episode (a period, phase or "
              << "latency in sensors.timing as long as the episode, or an episode ended early?)" << std::endl;
}
#endif

int run(RunOptions o) {
  for (std::string* folder : {&o.out_dir, &o.dump_dir})
    if (!folder->empty()) *folder = folderAsPath(*folder);
  const InterruptScope interrupt_scope;  // Ctrl-C ends the trial early and keeps what it produced
  std::vector<ConfigOverride> overrides;  // --set, parsed before anything else
  std::filesystem::path trace_tmp;  // set once opened; removed again if the run fails
  FolderToMake made_out, made_dump;  // what this run creates; what of it is left empty goes again if it fails
  // One twin run per folder at a time (core/folder_lock.h), held until its files are in place, and
  // on failure until what it made is cleaned up: a run let in earlier could lose its files to it.
  std::vector<FolderLock> locks;
#ifdef TWIN_HAVE_SENSORS
  // Outside the try, so that a failed run can tell whether its dump received anything.
  std::unique_ptr<EpisodeDump> dump;
#endif
  auto fail = [&](std::string message, int rc) {
    std::error_code ignored;
    if (!trace_tmp.empty()) std::filesystem::remove(trace_tmp, ignored);
#ifdef TWIN_HAVE_SENSORS
    // What the sensors delivered before the failure stays, the CSVs under their .partial names; a
    // dump that received nothing removes its files as it goes (episode_dump.h).
    if (dump && !dump->finished() && !dump->receivedNothing())
      message += "; the sensors' data delivered until then are in " + o.dump_dir + " (its CSVs as *.csv.partial)";
    dump.reset();
#endif
    for (int pass = 0; pass < 2; ++pass)  // either may hold the other
      for (const FolderToMake* made : {&made_dump, &made_out}) removeIfLeftEmpty(*made);
    locks.clear();
    std::cerr << "twin run: error: " << message << std::endl;
    return rc;
  };
  try {
    // The options first: a bad one is an error before anything is loaded, simulated or written.
    if (!o.method.empty()) {
#ifdef TWIN_HAVE_CONTROLLER
      try {
        methodFlags(o.method);
      } catch (const InputError&) {
        // Named as the help names them (CLI spelling); scenario and campaign files use '_'.
        std::string names = methodNames(), given = o.method;
        std::replace(names.begin(), names.end(), '_', '-');
        std::replace(given.begin(), given.end(), '_', '-');
        throw InputError("command line", "--method",
                         "unknown grasp method '" + given + "'; expected one of " + names + " (or with '_' for '-')");
      }
#endif
      // At least one 2 ms control cycle, at most an hour of simulated time: beyond it the limit's
      // microseconds overflow (inf and 1e308 ended the trial before its first step).
      if (!(o.max_duration_s >= kMinDuration_s && o.max_duration_s <= kMaxDuration_s))
        throw InputError("command line", "--max-duration",
                         "expected seconds in [" + numberForMessage(kMinDuration_s) + ", " + numberForMessage(kMaxDuration_s) +
                             "], got " + numberForMessage(o.max_duration_s));
    }
    for (const std::string& text : o.set) overrides.push_back(parseConfigOverride(text, "--set"));
    Scenario scenario = loadScenario(o.scenario, overrides, "--set");
    // Read at scene build (object.vary's draw) and by every noise stream, never at load: replacing
    // it here is the same trial as a scenario file with this seed.
    if (o.seed >= 0) scenario.seed = static_cast<std::uint64_t>(o.seed);
#ifdef TWIN_HAVE_SENSORS
    // The sensors section is checked here, before anything is simulated or written, in every mode:
    // a mistake in it is an error even in a run that does not emulate the sensors. Without one, the
    // defaults are checked against the physics step only where sensors are emulated.
    const bool emulates_sensors = !o.dump_dir.empty() || !o.method.empty();
    const SensorRigSettings sensors =
        scenario.sensors || emulates_sensors ? sensorRigSettingsFor(scenario) : defaultSensorRigSettings();
#ifdef TWIN_HAVE_CONTROLLER
    // So is the controller section, which only a closed-loop run uses; in one, also against the
    // gripper the method reads.
    if (!o.method.empty())
      checkForcesReadable(closedLoopControllerConfig(sensors.timing, scenario.controller), o.method,
                          sensors.gripper.force_resolution_N, o.scenario, scenario.controller);
    else if (scenario.controller)
      (void)closedLoopControllerConfig(sensors.timing, scenario.controller);
    // Every method finds the object in the camera's images: without them it would time out
    // perceiving, a failed trial that says nothing about the method.
    if (!o.method.empty() && !sensors.camera_enabled)
      throw InputError(o.scenario, "sensors.camera_enabled",
                       "the closed-loop methods perceive the object with the camera; expected true with --method "
                       "(the scripted grasp, without --method, runs with the camera off)");
#endif
#endif
    checkNotDangling(o.out_dir, "--out");
    if (!o.dump_dir.empty()) checkNotDangling(o.dump_dir, "--dump");
    made_out = folderToMake(o.out_dir);
    if (!o.dump_dir.empty()) made_dump = folderToMake(o.dump_dir);
    // A folder another run made first, between the look and the making, is not this run's to take
    // away (create_directories says whether it made the folder itself).
    if (!std::filesystem::create_directories(o.out_dir)) made_out = {};
    locks.reserve(2);
    locks.emplace_back(o.out_dir, "--out");
    if (!o.dump_dir.empty()) {
      if (!std::filesystem::create_directories(o.dump_dir) && !made_dump.empty() &&
          !std::filesystem::equivalent(o.dump_dir, o.out_dir))
        made_dump = {};
      if (!std::filesystem::equivalent(o.dump_dir, o.out_dir)) locks.emplace_back(o.dump_dir, "--dump");
    }
    for (const FolderLock& lock : locks)
      if (!lock.whyUnlocked().empty())
        std::cerr << "twin run: warning: " << lock.whyUnlocked() << "; going on without the lock that keeps a second "
                  << "twin run out of the folder" << std::endl;
    if (!o.dump_dir.empty() && made_dump.empty()) warnAboutEarlierDump(o.dump_dir);
    const std::filesystem::path dir(o.out_dir);
    trace_tmp = dir / "trace.csv.tmp";
    std::ofstream trace(trace_tmp);
    if (!trace)
      throw InputError(trace_tmp.string(), "",
                       std::string("cannot write the trace (") + std::strerror(errno) + "; choose another --out)");
    std::cerr << "twin run: " << scenario.name << " (seed " << scenario.seed << "), ";
    if (o.method.empty()) std::cerr << "scripted grasp, " << scenario.durationSeconds() << " s simulated" << std::endl;
    else std::cerr << o.method << " controller in closed loop, up to " << o.max_duration_s << " s simulated" << std::endl;
    EpisodeSummary s;
    if (!o.method.empty()) {
#ifdef TWIN_HAVE_CONTROLLER
      if (!o.dump_dir.empty()) dump = std::make_unique<EpisodeDump>(o.dump_dir, stampWidths(sensors, o.max_duration_s));
      ClosedLoopOptions options;
      options.method = o.method;
      options.max_duration_s = o.max_duration_s;
      options.dump = dump.get();
      s = runClosedLoopEpisode(scenario, options, trace, &std::cerr);
      if (dump) finishDump(*dump, sensors.camera_enabled, s.interrupted);
#else
      throw InputError("command line", "--method", "this build has no controller (configure with -DTWIN_WITH_CONTROLLER=ON)");
#endif
    } else if (o.dump_dir.empty()) {
      s = runScriptedEpisode(scenario, trace, &std::cerr);
    } else {
#ifdef TWIN_HAVE_SENSORS
      dump = std::make_unique<EpisodeDump>(o.dump_dir, stampWidths(sensors, scenario.durationSeconds()));
      NonFiniteWatch watch(dump.get());
      SensorRig rig(sensors, scenario.seed, watch);
      if (sensors.camera_enabled) std::cerr << "twin run: sensors on, camera rendered by " << rig.rendererName() << std::endl;
      else std::cerr << "twin run: sensors on, camera off (sensors.camera_enabled: false)" << std::endl;
      s = runScriptedEpisode(scenario, trace, &std::cerr, &rig);
      s.camera_renderer = rig.rendererName();
      // The scripted grasp does not read its sensors, so it ran on; but a sensor model's NaN is a
      // failure of the simulation all the same, never a successful run (README, exit code 3).
      if (!watch.nonFinite().empty() && !s.sim_failure) {
        s.sim_failure = true;
        s.success = false;
        s.failure_reason = "simulation failure: " + watch.nonFinite();
      }
      finishDump(*dump, sensors.camera_enabled, s.interrupted);
#else
      throw InputError("command line", "--dump", "this build has no sensor emulators (configure with -DTWIN_WITH_SENSORS=ON)");
#endif
    }
    trace.close();
    // A full disk fails the writes silently until here: a trace cut short must not be renamed into
    // place as a whole trial's (nor its summary written), and the earlier outputs stay.
    if (!trace)
      throw InputError(trace_tmp.string(), "", std::string("cannot write the trace (") + std::strerror(errno) +
                                               "; is the disk full?); earlier outputs are kept");
    if (s.interrupted) {
      // Not a trial result: no summary is written (an earlier one stays), and the trace so far is
      // kept under a name of its own, so that it is never taken for a whole trial's.
      const std::filesystem::path partial = dir / "trace.interrupted.csv";
      std::filesystem::rename(trace_tmp, partial);
      trace_tmp.clear();
      const int sig = interruptSignal();
      std::cerr << "twin run: interrupted (" << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << ") at t = "
                << numberForMessage(s.sim_time_s) << " s: no summary written"
                << (made_out.empty() ? " (earlier outputs in " + dir.string() + " are unchanged)" : std::string())
                << "; the trace so far is " << partial.string()
                << (o.dump_dir.empty() ? ""
                                       : ", and " + o.dump_dir +
                                             " holds the sensors' frames so far (their CSVs as *.interrupted.csv, the "
                                             "contact sheet as contact_sheet.interrupted.png)")
                << std::endl;
      return 128 + sig;  // the shell's convention for a process ended by that signal
    }
    // The summary is written in full (or the run fails, leaving the earlier files) before either
    // file replaces its earlier copy.
    StagedFiles summary;
    summary.stage((dir / "summary.json").string(), s.toJson());
    std::filesystem::rename(trace_tmp, dir / "trace.csv");
    summary.commit();
    std::cerr << "twin run: success=" << (s.success ? "true" : "false") << (s.sim_failure ? " SIMULATION FAILURE" : "")
              << (s.failure_reason.empty() ? "" : " (" + s.failure_reason + ")") << ", lift "
              << (std::isnan(s.lift_height_m) ? std::string("not measured") : numberForMessage(s.lift_height_m) + " m")
              << ", slip " << (std::isnan(s.slip_m) ? std::string("not measured") : numberForMessage(s.slip_m * 1e3) + " mm")
              << ", real-time factor " << s.real_time_factor << "; wrote "
              << (dir / "summary.json").string() << " and trace.csv" << std::endl;
    return s.sim_failure ? 3 : 0;
  } catch (const InputError& e) {
    // Named by the file, or by the --set that gave the field its value.
    return fail(namingFile(namingOverride(e, overrides, "--set", o.scenario), o.scenario).what(), 2);
  } catch (const std::filesystem::filesystem_error& e) {
    // An output folder that cannot be made or written (--out or --dump under a file, no permission).
    return fail(e.path1().string() + ": " + e.code().message() + " (cannot create or write the output folder; choose " +
                    optionOfFolder(e.path1(), o.out_dir, o.dump_dir) + ")",
                2);
#ifdef TWIN_HAVE_SENSORS
  } catch (const sensors::ImageWriteError& e) {
    // A dump file that cannot be written (a full disk, a folder in its place) is an output error,
    // exit 2 like the trace's; the frames written before it stay.
    return fail(std::string(e.what()) + " (the dump's earlier files are kept)", 2);
#endif
  } catch (const std::exception& e) {
    return fail(e.what(), 4);  // the environment (e.g. no EGL for the camera) or an internal error
  }
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one grasp trial headless and write its trace and summary");
  cmd->add_option("scenario", opts->scenario, "Scenario YAML (e.g. assets/scenarios/default_grasp.yaml)")->required();
  cmd->add_option("--out", opts->out_dir, "Output folder for trace.csv and summary.json")
      ->capture_default_str()
      ->check(cli::nonEmptyPath());
  CLI::Option* method = cmd->add_option("--method", opts->method,
                  "Run a grasp controller in closed loop through the emulated sensors instead of the scripted "
                  "grasp: full | no-tactile | no-semantic | impedance | vision-only")
      ->check(CLI::Validator(  // an empty name would silently mean the scripted grasp
          [](std::string& m) { return m.empty() ? std::string("expected a method name, got an empty one") : std::string(); },
          "METHOD"))
      ->transform([](std::string m) {
        std::replace(m.begin(), m.end(), '-', '_');
        return m;
      });
  cmd->add_option("--max-duration", opts->max_duration_s,
                  "End a closed-loop trial here (s, in [0.002, 3600]) if the controller has not finished (with "
                  "--method; the scripted grasp's length is its phases')")
      ->capture_default_str()
      ->needs(method);
  constexpr long kMaxSeed = 1L << 62;
  cmd->add_option("--seed", opts->seed,
                  "Seed of this trial, replacing the scenario's 'seed' (a whole number in [0, 2^62], the range the scenario "
                  "file takes): it drives the sensors' noise and the object drawn with object.vary; the same seed gives "
                  "the same trace")
      ->check(cli::integerIn(0, kMaxSeed, "a whole number in [0, " + std::to_string(kMaxSeed) + "]"));
  cmd->add_option("--set", opts->set,
                  "Change one field of the scenario, KEY=VALUE with KEY its dotted path (e.g. --set grasp.grasp_force_N=5, "
                  "--set 'object.size_m=[0.06, 0.06, 0.06]', quoted for the shell); repeat for more. Checked as the same value in the file would be; "
                  "summary.json lists them under 'overrides'")
      ->allow_extra_args(false);  // one KEY=VALUE per --set, so the scenario after it stays the scenario
  cmd->add_option("--dump", opts->dump_dir,
                  "Emulate the sensors and write their images and streams here: camera RGB/depth PNGs, both "
                  "GelSight images, ft.csv, tactile.csv, camera.csv (intrinsics and pose per frame), contact_sheet.png and "
                  "depth_preview.png")
      ->check(cli::nonEmptyPath());
  cmd->callback([opts]() {
    const int rc = run(*opts);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace twin
