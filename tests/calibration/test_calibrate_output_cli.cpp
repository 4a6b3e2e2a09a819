// Outputs of `twin calibrate` (skipped without the shared data): every output location is checked
// before any work, and a failed run leaves the earlier model, overlay, report and plots untouched.
// "Before any work" is checked by what the work prints: the twin mapping and the replay each print
// a line per Bullet squeeze, which a run that fails up front never reaches.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_fixture.h"

namespace fs = std::filesystem;
using cli_fixture::RealData;
using cli_fixture::RunResult;
using cli_fixture::run;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_F(RealData, AFailedFitLeavesTheEarlierModelAndOverlayUntouched) {
  const fs::path keep = tmp_ / "keep", plain = tmp_ / "plainfile";
  fs::create_directories(keep);
  std::ofstream(keep / "model.yaml") << "earlier model\n";
  std::ofstream(keep / "model.catalog-overlay.yaml") << "earlier overlay\n";
  std::ofstream(plain) << "a plain file, not a folder\n";

  // The overlay cannot be written (its folder is a plain file): the model must not be replaced.
  RunResult r = run("calibrate fit --no-twin-mapping --node-step 2 --data " + data_root() + " --out " +
                    (keep / "model.yaml").string() + " --overlay " + (plain / "o.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--overlay"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plainfile"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not a folder"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(keep / "model.yaml"), "earlier model\n");

  // The model cannot be written: the default overlay beside it is not replaced either.
  r = run("calibrate fit --no-twin-mapping --node-step 2 --data " + data_root() + " --out " + (plain / "model.yaml").string() +
          " --overlay " + (keep / "model.catalog-overlay.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(keep / "model.catalog-overlay.yaml"), "earlier overlay\n");

  // The model and the overlay may not be the same file.
  r = run("calibrate fit --no-twin-mapping --node-step 2 --data " + data_root() + " --out " + (keep / "model.yaml").string() +
          " --overlay " + (keep / "model.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("same file"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(keep / "model.yaml"), "earlier model\n");
  // No temporary file is left behind by any of them.
  EXPECT_EQ(namesIn(keep), (std::vector<std::string>{"model.catalog-overlay.yaml", "model.yaml"}));

  // A good run replaces both.
  r = run("calibrate fit --no-twin-mapping --node-step 2 --data " + data_root() + " --out " + (keep / "model.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(slurp(keep / "model.yaml").find("twin-calibration-model-v1"), std::string::npos);
  EXPECT_NE(slurp(keep / "model.catalog-overlay.yaml").find("twin-catalog-overlay-v1"), std::string::npos);
  EXPECT_EQ(namesIn(keep), (std::vector<std::string>{"model.catalog-overlay.yaml", "model.yaml"}));
}

TEST_F(RealData, AFailedReportLeavesTheEarlierPlotsUntouched) {
  const fs::path rkeep = tmp_ / "rkeep";
  fs::create_directories(rkeep / "r.md");  // a folder where the report should go
  fs::create_directories(rkeep / "r_plots");
  std::ofstream(rkeep / "r_plots" / "kiwi_force_compression.png") << "earlier plot\n";
  const RunResult r = run("calibrate report --data " + data_root() + " --out " + (rkeep / "r.md").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("r.md"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("is a folder"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("fruit,until_force_N"), std::string::npos) << "the leave-one-out ran before the check:\n" << r.out;
  EXPECT_EQ(slurp(rkeep / "r_plots" / "kiwi_force_compression.png"), "earlier plot\n");
  EXPECT_EQ(namesIn(rkeep / "r_plots"), std::vector<std::string>{"kiwi_force_compression.png"});
}

TEST_F(RealData, OutputPathsAreCheckedBeforeTheTwinMappingAndTheReplay) {
  std::ofstream(tmp_ / "plainfile") << "a plain file, not a folder\n";
  RunResult r = run("calibrate fit --data " + data_root() + " --out " + (tmp_ / "plainfile" / "model.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("reference squeeze"), std::string::npos) << "the twin mapping ran before the check:\n" << r.out;

  r = run("calibrate replay --data " + data_root() + " --fruit kiwi --trials 1 --out " +
          (tmp_ / "plainfile" / "r.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("reference squeeze"), std::string::npos) << "the replay ran before the check:\n" << r.out;

  // A folder that does not exist is named as such.
  r = run("calibrate replay --data " + data_root() + " --fruit kiwi --trials 1 --out " + (tmp_ / "nowhere" / "r.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("does not exist"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("reference squeeze"), std::string::npos) << r.out;
}
