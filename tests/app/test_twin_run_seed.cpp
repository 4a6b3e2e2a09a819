// `twin run --seed N` is the trial of the same scenario file with `seed: N` in it, trace for trace,
// and a seed out of the scenario file's range is an error that names the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

namespace {

// A catalog object drawn from its category's ranges by the seed (object.vary), so that the trace
// depends on the seed from its first row.
fs::path writeVaryingScenario(const fs::path& dir, const std::string& file, int seed) {
  return writeCatalogScenario(dir, file, seed, "  vary: true\n");
}

std::string shortTrial(const fs::path& scenario, const fs::path& out, const std::string& extra = "") {
  return shortClosedLoopRun(scenario, out, 0.1, extra);
}

}  // namespace

TEST(TwinRunSeed, ReplacesTheScenariosSeedAsIfTheFileSaidIt) {
  const fs::path dir = freshDir("twin_run_seed");
  const fs::path seed3 = writeVaryingScenario(dir, "vary.yaml", 3);
  const fs::path seed7 = writeVaryingScenario(dir, "vary7.yaml", 7);
  std::string out;
  ASSERT_EQ(runTwin(shortTrial(seed3, dir / "override", "--seed 7"), &out), 0) << out;
  EXPECT_NE(out.find("(seed 7)"), std::string::npos) << out;
  ASSERT_EQ(runTwin(shortTrial(seed7, dir / "file"), &out), 0) << out;
  ASSERT_EQ(runTwin(shortTrial(seed3, dir / "own"), &out), 0) << out;

  const std::string trace = slurp(dir / "override" / "trace.csv");
  EXPECT_EQ(trace, slurp(dir / "file" / "trace.csv"));
  EXPECT_NE(trace, slurp(dir / "own" / "trace.csv")) << "the seed must reach the trial, or this test proves nothing";
  EXPECT_NE(slurp(dir / "override" / "summary.json").find("\"seed\": 7,"), std::string::npos);
  fs::remove_all(dir);
}

TEST(TwinRunSeed, ASeedOutOfRangeIsAnErrorBeforeAnythingIsWritten) {
  const fs::path dir = freshDir("twin_run_bad_seed");
  const fs::path scenario = writeVaryingScenario(dir, "vary.yaml", 3);
  seedEarlierOutputs(dir / "o");
  for (const char* bad : {"-1", "2.5", "4611686018427387905", "7x", "''"}) {
    std::string out;
    EXPECT_EQ(runTwin(shortTrial(scenario, dir / "o", std::string("--seed ") + bad), &out), 2) << bad << ": " << out;
    EXPECT_NE(out.find("--seed: expected a whole number in [0, 4611686018427387904]"), std::string::npos) << out;
  }
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.csv"));
  fs::remove_all(dir);
}
