// The command line as a user meets it: `twin run` writes its outputs (and with --dump the sensors'),
// bad input gets a clear error and exit code 2 without touching earlier outputs, and an environment
// that cannot run the sensors exit code 4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

TEST(TwinRun, WritesTraceAndSummaryWithTheDocumentedKeys) {
  const fs::path dir = freshDir("twin_run");
  const fs::path scenario = writeShortScenario(dir);
  std::string out;
  ASSERT_EQ(runTwin("run " + scenario.string() + " --out " + (dir / "o").string(), &out), 0) << out;
  const std::string summary = slurp(dir / "o" / "summary.json");
  for (const char* key : {"\"success\"", "\"sim_failure\"", "\"sim_time_s\"", "\"wall_time_s\"", "\"real_time_factor\"",
                          "\"lift_height_m\"", "\"slip_m\"", "\"peak_contact_pressure_kPa\"", "\"max_indentation_mm\"",
                          "\"seed\": 3", "\"bullet_version\": \"3.24"})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in " << summary;
  EXPECT_EQ(summary.find("camera_renderer"), std::string::npos) << "no sensor ran: " << summary;
  const std::string trace = slurp(dir / "o" / "trace.csv");
  EXPECT_EQ(trace.rfind("t_s,phase,", 0), 0u);
  EXPECT_GT(std::count(trace.begin(), trace.end(), '\n'), 500);
  fs::remove_all(dir);
}

TEST(TwinRun, BadScenarioGivesExitCodeTwoAndKeepsEarlierOutputs) {
  const fs::path dir = freshDir("twin_bad");
  seedEarlierOutputs(dir / "o");
  std::ofstream(dir / "bad.yaml") << "object:\n  shape: cube\n";
  std::string out;
  EXPECT_EQ(runTwin("run " + (dir / "bad.yaml").string() + " --out " + (dir / "o").string(), &out), 2);
  EXPECT_NE(out.find("bad.yaml: field 'object.shape'"), std::string::npos) << out;
  EXPECT_NE(out.find("sphere, ellipsoid, box"), std::string::npos) << out;
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_NE(runTwin("run /nonexistent.yaml", &out), 0);
  EXPECT_NE(out.find("/nonexistent.yaml"), std::string::npos) << out;
  // Found only once the grasp is planned, below the file readers: still named by the file (it
  // read "<input>" until 2026-12-13).
  std::ofstream(dir / "far.yaml") << "object:\n  position_xy_m: [-0.86, 0.46]\n";
  EXPECT_EQ(runTwin("run " + (dir / "far.yaml").string() + " --out " + (dir / "o").string(), &out), 2) << out;
  EXPECT_NE(out.find("far.yaml: field 'object.position_xy_m'"), std::string::npos) << out;
  EXPECT_NE(out.find("out of the arm's reach"), std::string::npos) << out;
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  fs::remove_all(dir);
}

// The sensors section is checked before the trial starts, also in a run that does not emulate the
// sensors (no --dump, no --method): a typo or an out-of-range value there is an error that names
// the file and the field, and nothing is written.
TEST(TwinRun, BadSensorSettingsAreAnErrorInEveryRunMode) {
  const fs::path dir = freshDir("twin_bad_sensors");
  seedEarlierOutputs(dir / "o");
  std::ofstream(dir / "range.yaml") << "sensors:\n  camera:\n    rgb: {light_scale: 5}\n";
  std::ofstream(dir / "typo.yaml") << "sensors:\n  camera:\n    rgb: {light_scal: 1}\n";
  std::string out;
  EXPECT_EQ(runTwin("run " + (dir / "range.yaml").string() + " --out " + (dir / "o").string(), &out), 2);
  EXPECT_NE(out.find("range.yaml: field 'sensors.camera.rgb.light_scale'"), std::string::npos) << out;
  EXPECT_NE(out.find("[0.2, 2]"), std::string::npos) << out;
  EXPECT_EQ(runTwin("run " + (dir / "typo.yaml").string() + " --out " + (dir / "o").string(), &out), 2);
  EXPECT_NE(out.find("typo.yaml"), std::string::npos) << out;
  EXPECT_NE(out.find("light_scal"), std::string::npos) << out;
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.csv.tmp"));
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.csv"));
  fs::remove_all(dir);
}

// An output folder that cannot be made (here: under a plain file) is an error with exit code 2
// that names it, not an abort; the trial's earlier outputs stay and no temporary file is left.
TEST(TwinRun, UnwritableOutputFolderIsAClearError) {
  const fs::path dir = freshDir("twin_unwritable");
  seedEarlierOutputs(dir / "o");
  std::ofstream(dir / "a_file") << "not a folder\n";
  const std::string scenario = defaultScenario();
  std::string out;
  EXPECT_EQ(runTwin("run " + scenario + " --out " + (dir / "a_file" / "o").string(), &out), 2);
  EXPECT_NE(out.find((dir / "a_file" / "o").string()), std::string::npos) << out;
  EXPECT_NE(out.find("cannot create or write the output folder"), std::string::npos) << out;
  EXPECT_EQ(runTwin("run " + scenario + " --out " + (dir / "o").string() + " --dump " + (dir / "a_file" / "d").string(),
                    &out),
            2);
  EXPECT_NE(out.find((dir / "a_file" / "d").string()), std::string::npos) << out;
  EXPECT_NE(out.find("choose another --dump)"), std::string::npos) << out;
  // A --dump inside --out is the --dump's folder: the deeper option is named.
  std::ofstream(dir / "o" / "d") << "not a folder\n";
  EXPECT_EQ(runTwin("run " + scenario + " --out " + (dir / "o").string() + " --dump " + (dir / "o" / "d" / "x").string(),
                    &out),
            2);
  EXPECT_NE(out.find("choose another --dump)"), std::string::npos) << out;
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.csv.tmp"));
  fs::remove_all(dir);
}

// An environment that cannot run the sensors (here: an EGL platform that does not exist) gets its
// own exit code, 4, apart from a simulation failure (3), and a message that says what to change;
// the folders the run made for it are gone again (the dump's held header-only CSVs).
TEST(TwinRun, EnvironmentErrorHasItsOwnExitCode) {
  const fs::path dir = freshDir("twin_env");
  const std::string scenario = defaultScenario();
  std::string out;
  setenv("TWIN_EGL_PLATFORM", "no_such_platform", 1);
  const int rc = runTwin("run " + scenario + " --out " + (dir / "o").string() + " --dump " + (dir / "d").string(), &out);
  EXPECT_EQ(rc, 4) << out;
  EXPECT_NE(out.find("TWIN_EGL_PLATFORM"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "o")) << out;
  EXPECT_FALSE(fs::exists(dir / "d")) << out;
  EXPECT_EQ(out.find(".csv.partial"), std::string::npos) << "nothing was delivered: " << out;
  // Nested folders, the dump's inside the trace's and named through a '..': all of them go.
  EXPECT_EQ(runTwin("run " + scenario + " --out " + (dir / "o").string() + " --dump " + (dir / "o" / "x" / ".." / "y" / "d").string(),
                    &out),
            4)
      << out;
  unsetenv("TWIN_EGL_PLATFORM");
  EXPECT_TRUE(fs::is_empty(dir)) << out;
  fs::remove_all(dir);
}

// A dump image that cannot be written (here the first camera frame's name is taken by a folder, as
// a full disk or a read-only file would stop it) is an output error, exit 2 as the README says, not
// an environment error (it was 4); the message names the file, and the earlier summary stays.
TEST(TwinRun, DumpImageThatCannotBeWrittenIsExitTwoNamingTheFile) {
  const fs::path dir = freshDir("twin_dump_unwritable");
  const fs::path scenario = writeShortScenario(dir), out_dir = dir / "o", blocked = dir / "d" / "camera" / "rgb_0000_t000.0330s.png";
  seedEarlierOutputs(out_dir);
  fs::create_directories(blocked);
  std::string out;
  EXPECT_EQ(runTwin("run " + scenario.string() + " --out " + out_dir.string() + " --dump " + (dir / "d").string(), &out), 2)
      << out;
  EXPECT_NE(out.find(blocked.string()), std::string::npos) << out;
  EXPECT_NE(out.find("the dump's earlier files are kept"), std::string::npos) << out;
  // The F/T samples delivered before the first camera frame (4.5 ms against 51 ms) are kept and said.
  EXPECT_NE(out.find("its CSVs as *.csv.partial"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "d" / "ft.csv.partial"));
  EXPECT_EQ(slurp(out_dir / "summary.json"), kEarlierSummary);
  fs::remove_all(dir);
}

// A disk that fills up during the run: the trace's writes fail (here into /dev/full, which the
// trace's temporary is made to point at), and the run must say so instead of renaming a cut-short
// trace into place and reporting the trial (it did: exit 0, a truncated trace.csv and an empty
// summary.json over the earlier ones, seen on a full tmpfs). The earlier outputs stay.
TEST(TwinRun, FullDiskIsAnErrorThatKeepsTheEarlierOutputs) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path dir = freshDir("twin_full_disk");
  const fs::path scenario = writeShortScenario(dir), out_dir = dir / "o";
  seedEarlierOutputs(out_dir);
  std::ofstream(out_dir / "trace.csv") << "earlier trace\n";
  fs::create_symlink("/dev/full", out_dir / "trace.csv.tmp");
  std::string out;
  EXPECT_EQ(runTwin("run " + scenario.string() + " --out " + out_dir.string(), &out), 2) << out;
  EXPECT_NE(out.find("cannot write the trace (No space left on device; is the disk full?); earlier outputs are kept"),
            std::string::npos)
      << out;
  EXPECT_EQ(slurp(out_dir / "summary.json"), kEarlierSummary);
  EXPECT_EQ(slurp(out_dir / "trace.csv"), "earlier trace\n");
  EXPECT_FALSE(fs::exists(fs::symlink_status(out_dir / "trace.csv.tmp")));  // the temporary is gone
  fs::remove_all(dir);
}

// Bad options are errors that name the option, before the scenario is simulated or any output is
// written (no output folder appears).
TEST(TwinRun, BadOptionsAreErrorsBeforeAnythingIsWritten) {
  const fs::path dir = freshDir("twin_bad_options");
  const std::string scenario = defaultScenario();
  const std::string out_dir = (dir / "o").string();
  std::string out;
  EXPECT_EQ(runTwin("run " + scenario + " --out " + out_dir + " --method bogus", &out), 2);
  EXPECT_NE(out.find("'--method'"), std::string::npos) << out;
  EXPECT_NE(out.find("no-tactile"), std::string::npos) << out;  // the valid names are listed
  EXPECT_EQ(runTwin("run " + scenario + " --out " + out_dir + " --method full --max-duration -5", &out), 2);
  EXPECT_NE(out.find("'--max-duration'"), std::string::npos) << out;
  // Positive but no duration: the limit's microseconds overflowed and the trial ended before its
  // first step, reported as a controller that "did not finish within inf s".
  for (const char* limit : {"inf", "1e308", "1e-308"}) {
    EXPECT_EQ(runTwin("run " + scenario + " --out " + out_dir + " --method full --max-duration " + limit, &out), 2) << limit;
    EXPECT_NE(out.find("expected seconds in [0.002, 3600]"), std::string::npos) << out;
  }
  EXPECT_EQ(runTwin("run " + scenario + " --out " + out_dir + " --method ''", &out), 2);  // not the scripted grasp
  EXPECT_NE(out.find("expected a method name"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

// An error found only when the scene is built (here the robot's meshes are missing beside a copied
// URDF) leaves no output folder behind when the run made it, and keeps one that was there.
TEST(TwinRun, SceneErrorRemovesTheOutputFolderItMadeOnly) {
  const fs::path dir = freshDir("twin_scene_error");
  fs::copy_file(fs::path(TWIN_SOURCE_DIR) / "assets/robots/ur5e_gripper.urdf", dir / "robot.urdf");
  std::ofstream(dir / "s.yaml") << "name: s\nrobot:\n  urdf: robot.urdf\n";
  std::string out;
  EXPECT_EQ(runTwin("run " + (dir / "s.yaml").string() + " --out " + (dir / "new").string(), &out), 2) << out;
  EXPECT_NE(out.find("meshes/"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "new"));
  seedEarlierOutputs(dir / "old");
  EXPECT_EQ(runTwin("run " + (dir / "s.yaml").string() + " --out " + (dir / "old").string(), &out), 2) << out;
  EXPECT_EQ(slurp(dir / "old" / "summary.json"), kEarlierSummary);
  fs::remove_all(dir);
}

// A closed-loop trial stopped before the arm reaches the object measured no tracking, force or slip
// error: the summary says null, not 0 (which would read as perfect), and the banner states the
// closed loop's time limit rather than the scripted grasp's duration.
TEST(TwinRun, ClosedLoopTrialStoppedEarlyReportsNoErrorsAsNull) {
  const fs::path dir = freshDir("twin_early_stop");
  std::string out;
  ASSERT_EQ(runTwin("run " + defaultScenario() + " --out " + (dir / "o").string() + " --method full --max-duration 0.3", &out), 0)
      << out;
  EXPECT_NE(out.find("up to 0.3 s simulated"), std::string::npos) << out;
  EXPECT_NE(out.find("did not finish within 0.3 s"), std::string::npos) << out;
  const std::string summary = slurp(dir / "o" / "summary.json");
  for (const char* key : {"pose_error_mm", "pose_error_deg", "velocity_error_mm_s", "force_error_N", "slip_m"})
    EXPECT_NE(summary.find("\"" + std::string(key) + "\": null"), std::string::npos) << key << " in " << summary;
  EXPECT_NE(summary.find("\"success\": false"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("grasp_force_N"), std::string::npos) << "the scripted plan's force is not a controller's";
  // The closed loop sees the camera's depth: which renderer drew it is part of the trial's record.
  const std::size_t renderer = summary.find("\"camera_renderer\": \"");
  ASSERT_NE(renderer, std::string::npos) << summary;
  EXPECT_NE(summary.find(" on the EGL ", renderer), std::string::npos) << summary;
  fs::remove_all(dir);
}

// Timing that is valid but as long as the episode leaves a stream empty: said, not an error.
TEST(TwinRun, DumpSaysWhichStreamStayedEmpty) {
  const fs::path dir = freshDir("twin_empty_stream");
  const fs::path scenario = writeShortScenario(dir);
  std::string out;
  ASSERT_EQ(runTwin("run " + scenario.string() + " --set sensors.camera_enabled=false --set "
                    "sensors.timing.ft.period_us=3600000000 --out " + (dir / "o").string() + " --dump " + (dir / "d").string(),
                    &out),
            0)
      << out;
  EXPECT_NE(out.find("warning: no F/T measurement was delivered"), std::string::npos) << out;  // and not the camera, off
  fs::remove_all(dir);
}

// A dump folder that already holds images gets a warning (the run would mix two episodes there)
// and keeps them, through a whole run that writes its own frames beside them. (It used to stop the
// run with an EGL platform that does not exist, before any frame was written: nothing could have
// been deleted.)
TEST(TwinRun, DumpIntoAnEarlierDumpWarnsAndDeletesNothing) {
  const fs::path dir = freshDir("twin_old_dump");
  fs::create_directories(dir / "d" / "camera");
  std::ofstream(dir / "d" / "camera" / "rgb_9999_t099.0000s.png") << "earlier";
  const fs::path scenario = writeShortScenario(dir);
  std::string out;
  // A whole (short) run, so that the new dump is really written beside the earlier image.
  ASSERT_EQ(runTwin("run " + scenario.string() + " --out " + (dir / "o").string() + " --dump " + (dir / "d").string(), &out),
            0)
      << out;
  EXPECT_NE(out.find("already holds 1 image of an earlier dump"), std::string::npos) << out;
  EXPECT_EQ(out.find("measurement was delivered"), std::string::npos) << out;  // every stream has some
  EXPECT_EQ(slurp(dir / "d" / "camera" / "rgb_9999_t099.0000s.png"), "earlier");
  EXPECT_TRUE(fs::exists(dir / "d" / "camera" / "rgb_0000_t000.0330s.png")) << "the new dump was not written";
  fs::remove_all(dir);
}

namespace {
// The PNG header's bit depth and colour type (IHDR bytes 24 and 25); -1 if not a PNG.
std::pair<int, int> pngFormat(const fs::path& p) {
  const std::string s = slurp(p);
  if (s.size() < 26 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || s.compare(12, 4, "IHDR") != 0) return {-1, -1};
  return {static_cast<unsigned char>(s[24]), static_cast<unsigned char>(s[25])};
}
std::size_t countFiles(const fs::path& dir, const std::string& prefix) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0 && e.path().extension() == ".png") ++n;
  return n;
}
}  // namespace

// `twin run --dump` writes what the issue asks for: camera RGB (8-bit) and depth (16-bit grey) per
// frame at 30 Hz, both pads' GelSight images, the 2 kHz F/T stream delivered 4 ms after capture, the
// pads' signals, the depth preview and the contact sheet.
TEST(TwinRun, DumpWritesEverySensorsImagesAndStreams) {
  const fs::path dir = freshDir("twin_dump");
  const fs::path scenario = writeShortScenario(dir);
  std::string out;
  ASSERT_EQ(runTwin("run " + scenario.string() + " --out " + (dir / "o").string() + " --dump " + (dir / "d").string(), &out),
            0)
      << out;
  const std::string summary = slurp(dir / "o" / "summary.json");
  // The renderer the run named on stderr is the one its summary records.
  const std::string banner = "camera rendered by ";
  const std::size_t named = out.find(banner);
  ASSERT_NE(named, std::string::npos) << out;
  const std::string renderer = out.substr(named + banner.size(), out.find('\n', named) - named - banner.size());
  EXPECT_NE(summary.find("\"camera_renderer\": \"" + renderer + "\""), std::string::npos) << summary;
  const std::size_t at = summary.find("\"sim_time_s\": ");
  ASSERT_NE(at, std::string::npos) << summary;
  const double T = std::stod(summary.substr(at + 14));
  // Exactly the captures whose delivery (capture + latency) falls within the episode's T: camera
  // every 33 ms from 33 ms (latency 18 ms), pads every 33 ms from 17 ms (12 ms), F/T every 0.5 ms
  // from 0.5 ms (4 ms); the initial state at t = 0 is not sampled (docs/sensors.md).
  const long T_us = std::lround(T * 1e6);
  const std::size_t frames = countFiles(dir / "d" / "camera", "rgb_");
  EXPECT_EQ(static_cast<long>(frames), (T_us - 18'000) / 33'000) << T;
  EXPECT_EQ(countFiles(dir / "d" / "camera", "depth_"), frames);
  EXPECT_EQ(static_cast<long>(countFiles(dir / "d" / "tactile", "left_")), (T_us - 29'000) / 33'000 + 1) << T;
  EXPECT_EQ(countFiles(dir / "d" / "tactile", "right_"), countFiles(dir / "d" / "tactile", "left_"));
  for (const auto& e : fs::directory_iterator(dir / "d" / "camera")) {
    const bool depth = e.path().filename().string().rfind("depth_", 0) == 0;
    EXPECT_EQ(pngFormat(e.path()), depth ? std::make_pair(16, 0) : std::make_pair(8, 2)) << e.path();
  }
  EXPECT_EQ(pngFormat(dir / "d" / "contact_sheet.png"), std::make_pair(8, 2));
  EXPECT_EQ(pngFormat(dir / "d" / "depth_preview.png"), std::make_pair(8, 2));
  // ft.csv: a header and one row per 0.5 ms sample, each delivered 4 ms after its capture.
  std::ifstream ft(dir / "d" / "ft.csv");
  std::string line;
  std::getline(ft, line);
  EXPECT_EQ(line.rfind("capture_s,delivered_s,fx_N", 0), 0u) << line;
  std::size_t rows = 0;
  while (std::getline(ft, line)) {
    double capture = 0, delivered = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &capture, &delivered), 2) << line;
    EXPECT_NEAR(delivered - capture, 0.004, 1e-6) << line;
    ++rows;
  }
  EXPECT_EQ(static_cast<long>(rows), (T_us - 4'000) / 500) << T;
  EXPECT_EQ(slurp(dir / "d" / "tactile.csv").rfind("capture_s,delivered_s,finger,in_contact", 0), 0u);
  const std::string cameras = slurp(dir / "d" / "camera.csv");  // a header and a row per camera frame
  EXPECT_EQ(cameras.rfind("frame,capture_s,delivered_s,rgb_file,depth_file,", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(cameras.begin(), cameras.end(), '\n')), frames + 1);
  fs::remove_all(dir);
}

// The controller section is checked in every run, like the sensors section: a typo there is an
// error before anything is written, also in a scripted run that would not use it.
TEST(TwinRun, ControllerSectionIsCheckedInEveryRun) {
  const fs::path dir = freshDir("twin_controller_section");
  std::ofstream(dir / "c.yaml") << "name: c\ncontroller:\n  slip_gian: 0.5\n";
  std::string out;
  EXPECT_EQ(runTwin("run " + (dir / "c.yaml").string() + " --out " + (dir / "o").string(), &out), 2) << out;
  EXPECT_NE(out.find("field 'controller.slip_gian'"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

// Usage errors are bad input, exit 2 as the README says (CLI11 alone would give 105, 106, ...), and
// the message says what was expected; --help is not an error.
TEST(TwinCommandLine, UsageErrorsExitWithTwoAndSayWhatWasExpected) {
  std::string out;
  EXPECT_EQ(runTwin("", &out), 2) << out;
  EXPECT_NE(out.find("subcommand is required"), std::string::npos) << out;
  EXPECT_EQ(runTwin("run", &out), 2) << out;
  EXPECT_NE(out.find("scenario"), std::string::npos) << out;
  EXPECT_EQ(runTwin("run " + defaultScenario() + " --no-such-option", &out), 2) << out;
  EXPECT_EQ(runTwin("--help", &out), 0) << out;
  // Options that would silently do nothing: an empty dump folder, a time limit without a controller.
  EXPECT_EQ(runTwin("run " + defaultScenario() + " --dump ''", &out), 2) << out;
  EXPECT_NE(out.find("--dump: expected a path"), std::string::npos) << out;
  EXPECT_EQ(runTwin("run " + defaultScenario() + " --max-duration 3", &out), 2) << out;
  EXPECT_NE(out.find("--max-duration requires --method"), std::string::npos) << out;
}

// What a command prints is its result (`twin catalog > categories.txt`): an stdout that cannot
// take it all (a full disk, here /dev/full) is an error, not exit 0 with a cut-short file.
TEST(TwinCommandLine, StdoutThatCannotBeWrittenIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  std::string out;
  EXPECT_EQ(runShell("bash -c '" + std::string(TWIN_TWIN_EXE) + " catalog > /dev/full'", &out), 2) << out;
  EXPECT_NE(out.find("cannot write the standard output (No space left on device"), std::string::npos) << out;
  EXPECT_EQ(runShell("bash -c '" + std::string(TWIN_TWIN_EXE) + " catalog > /dev/null'", &out), 0) << out;
  EXPECT_EQ(out.find("cannot write"), std::string::npos) << out;
}

// A folder or an empty file given as the scenario is bad input (2), named, not an internal error.
TEST(TwinRun, FolderOrEmptyFileAsScenarioIsBadInput) {
  const fs::path dir = freshDir("twin_run_notafile");
  std::string out;
  EXPECT_EQ(runTwin("run " + dir.string() + " --out " + (dir / "o").string(), &out), 2) << out;
  EXPECT_NE(out.find("is a folder"), std::string::npos) << out;
  std::ofstream(dir / "empty.yaml") << "# nothing set\n";
  EXPECT_EQ(runTwin("run " + (dir / "empty.yaml").string() + " --out " + (dir / "o").string(), &out), 2) << out;
  EXPECT_NE(out.find("holds no settings"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "o"));
}

// A mistyped method is named back as typed, with the methods spelled as the help spells them.
TEST(TwinRun, AnUnknownMethodIsNamedWithTheMethodsThereAre) {
  const fs::path dir = freshDir("twin_unknown_method");
  std::string out;
  EXPECT_EQ(runTwin("run " + defaultScenario() + " --method no-tactil --out " + (dir / "o").string(), &out), 2) << out;
  EXPECT_NE(out.find("unknown grasp method 'no-tactil'; expected one of full, no-tactile, no-semantic, impedance, "
                     "vision-only"),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}
