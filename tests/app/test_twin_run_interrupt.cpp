// Ctrl-C (SIGINT) or SIGTERM during `twin run`, as a user sends it: the trial stops after its
// current step, the trace so far and the dump's frames and streams are written out, no summary is
// (an interrupted trial is not a result), an earlier summary stays, and the exit status is
// 128 + the signal, as a shell reports for a process the signal ended.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

namespace {

// Starts `twin ARGS` in the background with its stderr in dir/stderr.log, waits until that shows
// `marker` (the trial's loop is running; at most 120 s), sends `signal` and returns the exit status.
int interruptTwin(const fs::path& dir, const std::string& args, const std::string& marker, const std::string& signal,
                  std::string* log) {
  const fs::path err = dir / "stderr.log", script = dir / "interrupt.sh";
  // Job control on (set -m): without it the shell starts the background job with SIGINT ignored,
  // as for any script's background job, and twin keeps it ignored.
  std::ofstream(script) << "set -m\n"
                        << TWIN_TWIN_EXE << " " << args << " 2> '" << err.string() << "' &\n"
                        << "pid=$!\n"
                        << "for i in $(seq 1200); do\n"
                        << "  grep -q '" << marker << "' '" << err.string() << "' && break\n"
                        << "  kill -0 $pid 2> /dev/null || break\n"
                        << "  sleep 0.1\n"
                        << "done\n"
                        << "kill -" << signal << " $pid\n"
                        << "wait $pid\n";
  const int rc = runShell("bash '" + script.string() + "'", nullptr);
  *log = slurp(err);
  return rc;
}

// The first column of a CSV's last row, as a number (-1 without rows).
double lastTime(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, last;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.empty() ? -1 : std::stod(last);
}

}  // namespace

TEST(TwinRunInterrupt, CtrlCKeepsTheTraceAndDumpSoFarAndTheEarlierSummary) {
  const fs::path dir = freshDir("twin_interrupt");
  const fs::path scenario = writeShortScenario(dir), out = dir / "o", dump = dir / "d";
  seedEarlierOutputs(out);
  fs::create_directories(dump);
  std::ofstream(dump / "ft.csv") << "capture_s\n9.5\n";  // an earlier whole dump's
  std::string log;
  const int rc = interruptTwin(dir, "run " + scenario.string() + " --out " + out.string() + " --dump " + dump.string(),
                               "t = 1 s", "INT", &log);
  EXPECT_EQ(rc, 130) << log;
  EXPECT_NE(log.find("interrupted (SIGINT) at t = "), std::string::npos) << log;
  EXPECT_NE(log.find("no summary written (earlier outputs in " + out.string() + " are unchanged)"), std::string::npos)
      << log;
  // No summary of the interrupted trial, the earlier one as it was, and no trace under the whole
  // trial's name or left half-renamed.
  EXPECT_EQ(slurp(out / "summary.json"), kEarlierSummary);
  EXPECT_FALSE(fs::exists(out / "trace.csv"));
  EXPECT_FALSE(fs::exists(out / "trace.csv.tmp"));
  const fs::path partial = out / "trace.interrupted.csv";
  ASSERT_TRUE(fs::exists(partial)) << log;
  EXPECT_EQ(slurp(partial).rfind("t_s,phase,", 0), 0u);
  // Stopped after the progress line of t = 1 s and well before the scripted grasp's end (5.5 s).
  const double t_end = lastTime(partial);
  EXPECT_GE(t_end, 1.0) << log;
  EXPECT_LT(t_end, 5.0) << log;
  // The dump was finished: its streams hold the frames up to the stop, and the contact sheet exists,
  // under names of their own beside the earlier dump's (until 2026-12-25 they replaced its CSVs).
  EXPECT_TRUE(fs::exists(dump / "contact_sheet.interrupted.png")) << log;
  EXPECT_NEAR(lastTime(dump / "ft.interrupted.csv"), t_end, 0.05);
  EXPECT_GT(lastTime(dump / "tactile.interrupted.csv"), 0.5);
  EXPECT_EQ(lastTime(dump / "ft.csv"), 9.5) << "the earlier dump's CSV was replaced";
  EXPECT_FALSE(fs::exists(dump / "tactile.csv"));
  fs::remove_all(dir);
}

TEST(TwinRunInterrupt, SigtermStopsAClosedLoopTrialTheSameWay) {
  const fs::path dir = freshDir("twin_interrupt_term");
  const fs::path out = dir / "o";
  std::string log;
  const int rc = interruptTwin(dir, "run " + defaultScenario() + " --out " + out.string() + " --method full", "t = 1 s,",
                               "TERM", &log);
  EXPECT_EQ(rc, 143) << log;
  EXPECT_NE(log.find("interrupted (SIGTERM) at t = "), std::string::npos) << log;
  EXPECT_EQ(log.find("earlier outputs"), std::string::npos) << "the folder is this run's own: " << log;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const fs::path partial = out / "trace.interrupted.csv";
  ASSERT_TRUE(fs::exists(partial)) << log;
  EXPECT_EQ(slurp(partial).rfind("t_s,state,", 0), 0u);
  EXPECT_GE(lastTime(partial), 1.0) << log;
  EXPECT_LT(lastTime(partial), 8.0) << "the trial ran on after the signal: " << log;
  fs::remove_all(dir);
}
