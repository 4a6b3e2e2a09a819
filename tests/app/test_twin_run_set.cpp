// `twin run --set KEY=VALUE` is the trial of the scenario file with that field changed, trace for
// trace; the summary lists the overrides (the file alone no longer gives the trial); a bad override
// is an error that names it, before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

namespace {

fs::path writeScenario(const fs::path& dir, const std::string& file, const std::string& object_extra) {
  return writeCatalogScenario(dir, file, 3, object_extra);
}

std::string shortTrial(const fs::path& scenario, const fs::path& out, const std::string& extra = "") {
  return shortClosedLoopRun(scenario, out, 0.05, extra);
}

}  // namespace

TEST(TwinRunSet, AnOverrideIsTheTrialOfTheFileWithThatValue) {
  const fs::path dir = freshDir("twin_run_set");
  const fs::path base = writeScenario(dir, "base.yaml", "");
  const fs::path moved = writeScenario(dir, "moved.yaml", "  position_xy_m: [-0.44, -0.12]\n");
  std::string out;
  // The second override adds a section the file does not have (at its default value).
  ASSERT_EQ(runTwin(shortTrial(base, dir / "set", "--set 'object.position_xy_m=[-0.44, -0.12]' --set table.friction=0.6"), &out), 0)
      << out;
  ASSERT_EQ(runTwin(shortTrial(moved, dir / "file"), &out), 0) << out;
  ASSERT_EQ(runTwin(shortTrial(base, dir / "own"), &out), 0) << out;
  const std::string trace = slurp(dir / "set" / "trace.csv");
  EXPECT_EQ(trace, slurp(dir / "file" / "trace.csv"));
  EXPECT_NE(trace, slurp(dir / "own" / "trace.csv")) << "the override must reach the trial, or this test proves nothing";
  EXPECT_NE(slurp(dir / "set" / "summary.json")
                .find("\"overrides\": [\"object.position_xy_m=[-0.44, -0.12]\", \"table.friction=0.6\"]"),
            std::string::npos)
      << slurp(dir / "set" / "summary.json");
  EXPECT_EQ(slurp(dir / "file" / "summary.json").find("overrides"), std::string::npos);
  fs::remove_all(dir);
}

TEST(TwinRunSet, ABadOverrideNamesItselfAndWritesNothing) {
  const fs::path dir = freshDir("twin_run_bad_set");
  const fs::path base = writeScenario(dir, "base.yaml", "");
  seedEarlierOutputs(dir / "o");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"grasp.grasp_forc_N=2", "'--set grasp.grasp_forc_N=2': unknown key; allowed keys here are {"},
      {"grasp.grasp_force_N=-3", "'--set grasp.grasp_force_N=-3': expected a number in [0.05, 235], found -3"},
      {"object.size_m=[0.06,0.06]", "'--set object.size_m=[0.06,0.06]': expected a list of 3 numbers"},
      {"sensors.camera.rgb.light_scale=9", "'--set sensors.camera.rgb.light_scale=9': expected a number in [0.2, 2]"},
      {"seed.x=1", "'--set seed.x=1': 'seed' is a value in the scenario, not a section of fields"},
      {"name.x=1", "'--set name.x=1': field 'name': expected a string, found a map"},  // a section it made
      {"controller.slip_gain=[1", "'--set controller.slip_gain=[1': the value is not YAML"},
      {"grasp..x=1", "'--set': expected KEY=VALUE"},
      {"grasp.hold_s=", "no value after '='"},
      // A list given whole: its entries' errors name the --set; one entry alone cannot be set.
      {"sensors.lights=[{direction: [0, 0, 0]}]",
       "'--set sensors.lights=[{direction: [0, 0, 0]}]': field 'sensors.lights[0].direction': must be a non-zero vector"},
      {"sensors.lights[0].direction=[0, 0, -1]", "a list's entries cannot be changed one by one; give the whole list"},
      {"hold_s", "no '='"},
      // Every method perceives the object with the camera: without it a trial would only time out.
      {"sensors.camera_enabled=false",
       "'--set sensors.camera_enabled=false': the closed-loop methods perceive the object with the camera"},
  };
  for (const auto& [arg, expected] : cases) {
    std::string out;
    EXPECT_EQ(runTwin(shortTrial(base, dir / "o", "--set '" + arg + "'"), &out), 2) << arg << ": " << out;
    EXPECT_NE(out.find(expected), std::string::npos) << arg << ": " << out;
    EXPECT_EQ(out.find("(line "), std::string::npos) << "an override is not on a line of the file: " << out;
  }
  EXPECT_EQ(slurp(dir / "o" / "summary.json"), kEarlierSummary);
  EXPECT_FALSE(fs::exists(dir / "o" / "trace.csv"));
  fs::remove_all(dir);
}

// A field of the file that is wrong only against an overridden one: the error is the file's, at the
// field's own line (not "line 1", as when the overridden tree lost the parser's marks), and says
// which overrides were in effect.
TEST(TwinRunSet, AFileFieldWrongOnlyAgainstAnOverrideNamesItsLineAndTheOverride) {
  const fs::path dir = freshDir("twin_run_set_cross");
  const fs::path base = writeScenario(dir, "base.yaml", "");
  std::string text = slurp(base);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 3;
  text += "sensors:\n  camera:\n    depth:\n      dark_return_hi: 0.12\n";
  { std::ofstream(base) << text; }
  std::string out;
  EXPECT_EQ(runTwin(shortTrial(base, dir / "o", "--set sensors.camera.depth.dark_return_lo=0.5"), &out), 2) << out;
  EXPECT_NE(out.find("base.yaml: field 'sensors.camera.depth.dark_return_hi': dark_return_hi (0.12) must exceed "
                     "dark_return_lo (0.5) (line " + std::to_string(line) + "); the scenario as changed by --set "
                     "sensors.camera.depth.dark_return_lo=0.5"),
            std::string::npos)
      << out;
  fs::remove_all(dir);
}
