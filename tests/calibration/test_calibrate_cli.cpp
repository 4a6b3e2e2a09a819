// The `twin calibrate` commands on the real shared data (skipped when it is absent), the
// no-peeking rule end to end on a real trial file, and user errors -> exit code 2.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "calibration/data_location.h"
#include "calibration/fruit_trial_reader.h"
#include "cli_fixture.h"

namespace cal = twin::calibration;
namespace fs = std::filesystem;
using cli_fixture::RealData;
using cli_fixture::RunResult;
using cli_fixture::run;

TEST_F(RealData, ReadsAll102TrialsWithLabels) {
  const auto trials = cal::loadFruitSqueezeDataset(fruit_dir_);
  EXPECT_EQ(trials.size(), 102u);
  int kiwi = 0, banana = 0, mango = 0;
  for (const auto& t : trials) {
    ASSERT_TRUE(t.rupture_force_N.has_value());
    kiwi += t.category == "kiwi";
    banana += t.category == "banana";
    mango += t.category == "mango";
  }
  EXPECT_EQ(kiwi, 32);
  EXPECT_EQ(banana, 8);
  EXPECT_EQ(mango, 62);
}

TEST_F(RealData, FitThenPredictPrintsTheCsvAndIgnoresSamplesAfterF) {
  const std::string model = (tmp_ / "model.yaml").string();
  RunResult r = run("calibrate fit --data " + data_root() + " --out " + model);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ASSERT_TRUE(fs::exists(model));
  ASSERT_TRUE(fs::exists(tmp_ / "model.catalog-overlay.yaml"));
  // The overlay loads into the catalog as the user would look at it (values: test_catalog_overlay_roundtrip).
  RunResult cat = run("catalog --overlay " + (tmp_ / "model.catalog-overlay.yaml").string());
  ASSERT_EQ(cat.exit_code, 0) << cat.out;
  EXPECT_NE(cat.out.find("applied to 3 categories"), std::string::npos) << cat.out;
  EXPECT_NE(cat.out.find("  kiwi "), std::string::npos) << cat.out;

  // A real kiwi trial, and a copy whose rows after the force first exceeds F are rewritten.
  const auto index = cal::readFruitTrialIndex(fruit_dir_ + "/trials.csv");
  const std::string original = fruit_dir_ + "/" + index.front().file;
  const double F = 1.0;
  std::ifstream in(original);
  std::ostringstream changed;
  std::string line;
  std::getline(in, line);
  changed << line << "\n";
  bool past = false;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string t, f, g, p;
    std::getline(ss, t, ',');
    std::getline(ss, f, ',');
    std::getline(ss, g, ',');
    std::getline(ss, p, ',');
    if (!past && std::stod(f) > F) past = true;
    if (past) {
      changed << t << "," << (std::stod(f) > F ? std::to_string(F + 5.0) : f) << ",0,1.0\n";
    } else {
      changed << line << "\n";
    }
  }
  const std::string copy = (tmp_ / "changed.csv").string();
  std::ofstream(copy) << changed.str();

  r = run("calibrate predict --model " + model + " --category kiwi --until-force 1.0 " + original + " " + copy);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::stringstream out(r.out);
  std::string header, row1, row2;
  std::getline(out, header);
  std::getline(out, row1);
  std::getline(out, row2);
  EXPECT_EQ(header, "file,predicted_rupture_force_N,low_N,high_N");
  ASSERT_FALSE(row1.empty());
  EXPECT_EQ(row1.substr(row1.find(',')), row2.substr(row2.find(','))) << r.out;
  double v = 0, lo = 0, hi = 0;
  ASSERT_EQ(std::sscanf(row1.substr(row1.find(',') + 1).c_str(), "%lf,%lf,%lf", &v, &lo, &hi), 3) << row1;
  EXPECT_LT(lo, v);
  EXPECT_LT(v, hi);
}

TEST_F(RealData, UserErrorsExitWithCode2AndNameTheFile) {
  const std::string model = (tmp_ / "model.yaml").string();
  // The model is all this test needs; skipping the twin mapping saves its three Bullet squeezes.
  ASSERT_EQ(run("calibrate fit --no-twin-mapping --data " + data_root() + " --out " + model).exit_code, 0);
  // Such an overlay is refused by the twin, naming the field and why it is null.
  RunResult cat = run("catalog --overlay " + (tmp_ / "model.catalog-overlay.yaml").string());
  EXPECT_EQ(cat.exit_code, 2) << cat.out;
  EXPECT_NE(cat.out.find("youngs_modulus_Pa.value"), std::string::npos) << cat.out;
  EXPECT_NE(cat.out.find("--no-twin-mapping"), std::string::npos) << cat.out;
  const std::string bad = (tmp_ / "bad.csv").string();
  std::ofstream(bad) << "t_s,force_N,goal_force_N\n0,1,1\n";
  RunResult r = run("calibrate predict --model " + model + " --category kiwi --until-force 1.0 " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("bad.csv"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("position_mm"), std::string::npos) << r.out;
  r = run("calibrate predict --model " + model + " --category durian --until-force 1.0 " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  // A failed fit leaves the previous model untouched.
  const auto before = fs::file_size(model);
  r = run("calibrate fit --data " + (tmp_ / "nowhere").string() + " --out " + model);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(fs::file_size(model), before);
}

TEST_F(RealData, LeaveOneOutCommandPrintsOneRowPerFruit) {
  const RunResult r = run("calibrate loo --data " + data_root() + " --until-force kiwi=1,banana=4,mango=6");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("kiwi,1.00,32,32,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("banana,4.00,8,8,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mango,6.00,62,62,"), std::string::npos) << r.out;
}
