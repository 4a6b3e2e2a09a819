// `twin calibrate replay` end to end on one real kiwi trial (skipped without the shared data): the
// per-trial CSV and the per-fruit summary are written, and a bad --fruit is a user error (exit 2).
// The replay's measured errors over all trials are in docs/calibration.md; this only guards that
// the command runs the whole path (fits, reference squeeze, twin-law fit, replay squeeze).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.h"

namespace fs = std::filesystem;
using cli_fixture::RealData;
using cli_fixture::RunResult;
using cli_fixture::run;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  return cells;
}

}  // namespace

TEST_F(RealData, ReplayOfOneKiwiWritesTheCsvAndTheSummary) {
  const std::string out = (tmp_ / "replay.csv").string();
  const RunResult r = run("calibrate replay --data " + data_root() + " --fruit kiwi --trials 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("kiwi: reference squeeze"), std::string::npos) << r.out;  // progress (stderr)
  EXPECT_NE(r.out.find("\nkiwi,25.0,1,1,"), std::string::npos) << r.out;        // summary row (stdout)
  std::ifstream f(out);
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(f, header));
  ASSERT_TRUE(std::getline(f, row));
  EXPECT_FALSE(std::getline(f, extra)) << "one trial, one row";
  const auto h = split(header), v = split(row);
  ASSERT_EQ(h.size(), v.size()) << row;
  auto cell = [&](const std::string& name) {
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return v[i];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(cell("fruit"), "kiwi");
  EXPECT_EQ(cell("ok"), "1");
  EXPECT_EQ(cell("modulus"), "twin");
  EXPECT_EQ(cell("sim_nodes"), "405");
  // A loose sanity bound, not a target: a replay that misses the curve by a tenth of its peak
  // force has lost the mapping (measured for this trial: 3.7 %).
  EXPECT_LT(std::stod(cell("rms_over_peak")), 0.10);
}

TEST_F(RealData, ReplayOfAnUnknownFruitIsAUserError) {
  const std::string out = (tmp_ / "replay.csv").string();
  const RunResult r = run("calibrate replay --data " + data_root() + " --fruit durian --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--fruit"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("durian"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}
