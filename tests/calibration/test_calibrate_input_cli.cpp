// User input to `twin calibrate` found wrong by a new-user audit: an unknown fruit in trials.csv,
// --until-force values that are not finite or are given twice, a leave-one-out that predicts
// nothing (printed as empty fields, not as a perfect 0), data paths that are missing or plain files,
// predict beyond the model's last node, squeeze-check closures the geometry cannot take, and (from
// fuzzing the command line) numbers that pass "positive" but are no plausible value of their option.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "calibration/fruit_trial_reader.h"
#include "cli_fixture.h"

namespace cal = twin::calibration;
namespace fs = std::filesystem;
using cli_fixture::RealData;
using cli_fixture::RunResult;
using cli_fixture::run;

namespace {

std::string lineStartingWith(const std::string& text, const std::string& prefix) {
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

}  // namespace

TEST_F(RealData, AnUnknownFruitInTrialsCsvIsRefused) {
  // The real kiwi trials, listed with one row's fruit changed to one the data set does not have.
  const fs::path data = tmp_ / "data" / "fruit-squeeze";
  fs::create_directories(data);
  fs::create_directory_symlink(fs::path(fruit_dir_) / "kiwi", data / "kiwi");
  std::ifstream in(fruit_dir_ + "/trials.csv");
  std::ofstream out(data / "trials.csv");
  std::string line;
  int written = 0;
  while (std::getline(in, line)) {
    if (written == 0 || line.find(",kiwi,") != std::string::npos) {
      if (written == 2) line.replace(line.find(",kiwi,"), 6, ",apple,");
      out << line << "\n";
      ++written;
    }
  }
  out.close();
  const RunResult r = run("calibrate loo --data " + (tmp_ / "data").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("trials.csv"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("field 'fruit'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("line 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'apple'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("banana, kiwi or mango"), std::string::npos) << r.out;
}

TEST_F(RealData, ALeaveOneOutThatPredictsNothingPrintsEmptyFieldsNotZero) {
  const RunResult r = run("calibrate loo --data " + data_root() + " --until-force kiwi=50");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // No kiwi is intact at 50 N: nothing is predicted, so there is no error to report.
  EXPECT_EQ(lineStartingWith(r.out, "kiwi,"), "kiwi,50.00,32,0,,,,") << r.out;
  EXPECT_NE(lineStartingWith(r.out, "mango,").find("mango,6.00,62,62,"), std::string::npos) << r.out;
}

TEST_F(RealData, UntilForceMustBeFiniteAndGivenOncePerFruit) {
  RunResult r = run("calibrate loo --data " + data_root() + " --until-force kiwi=1e999");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--until-force"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[0.01, 10000] N"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1e999"), std::string::npos) << r.out;
  r = run("calibrate loo --data " + data_root() + " --until-force kiwi=inf");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run("calibrate loo --data " + data_root() + " --until-force kiwi=1e308");  // finite, not a force
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run("calibrate loo --data " + data_root() + " --until-force kiwi=1,kiwi=2");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("kiwi"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("given twice"), std::string::npos) << r.out;
}

TEST_F(RealData, UntilForceNamesAreTrimmedAndAnUnknownOrEmptyNameIsExplained) {
  // As typed with spaces after the commas: the same as without.
  RunResult r = run("calibrate loo --data " + data_root() + " --until-force 'kiwi=50, mango = 6'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(lineStartingWith(r.out, "kiwi,"), "kiwi,50.00,32,0,,,,") << r.out;
  EXPECT_NE(lineStartingWith(r.out, "mango,").find("mango,6.00,62,62,"), std::string::npos) << r.out;
  r = run("calibrate loo --data " + data_root() + " --until-force tomato=5");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("field 'tomato': no trials of this category in the data; expected one of banana, kiwi, mango"),
            std::string::npos)
      << r.out;
  r = run("calibrate loo --data " + data_root() + " --until-force =5");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("with a category name before '='"), std::string::npos) << r.out;
}

TEST_F(RealData, AMissingDataFolderAndAPlainFileAreToldApart) {
  RunResult r = run("calibrate loo --data " + (tmp_ / "nowhere").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("nowhere"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("does not exist"), std::string::npos) << r.out;
  std::ofstream(tmp_ / "plainfile") << "not a folder\n";
  r = run("calibrate loo --data " + (tmp_ / "plainfile").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("plainfile"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("not a folder"), std::string::npos) << r.out;
  fs::create_directories(tmp_ / "empty");
  r = run("calibrate loo --data " + (tmp_ / "empty").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no fruit-squeeze/trials.csv"), std::string::npos) << r.out;
}

TEST_F(RealData, PredictBeyondTheModelsLastNodeWarnsThatItExtrapolates) {
  const std::string model = (tmp_ / "model.yaml").string();
  ASSERT_EQ(run("calibrate fit --no-twin-mapping --data " + data_root() + " --out " + model).exit_code, 0);
  const auto index = cal::readFruitTrialIndex(fruit_dir_ + "/trials.csv");
  const std::string kiwi = fruit_dir_ + "/" + index.front().file;
  RunResult r = run("calibrate predict --model " + model + " --category kiwi --until-force 1.0 " + kiwi);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  r = run("calibrate predict --model " + model + " --category kiwi --until-force 100 " + kiwi);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("extrapolat"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("100"), std::string::npos) << r.out;
}

TEST(SqueezeCheckCli, AClosureBeyondTheGeometryIsRefusedAtOnce) {
  const RunResult r = run("calibrate squeeze-check --radius-mm 25 --closure-mm 60", 60);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--closure-mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("10.0 mm"), std::string::npos) << r.out;  // 20 % of the 50 mm diameter
}

TEST(SqueezeCheckCli, TheHeaderNamesTheClosingRateAndTheDensity) {
  RunResult r = run("calibrate squeeze-check --closure-mm 0.6", 300);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string header = lineStartingWith(r.out, "# R ");
  EXPECT_NE(header.find("density 4000 kg/m^3"), std::string::npos) << r.out;
  EXPECT_NE(header.find("closing at 10 mm/s"), std::string::npos) << r.out;
  r = run("calibrate squeeze-check --closure-mm 0.6 --rate-mm-s 20 --density 1000", 300);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(lineStartingWith(r.out, "# R ").find("density 1000 kg/m^3, closing at 20 mm/s"), std::string::npos) << r.out;
}

// Each of these passed the old "positive number" (or CLI11 Range) checks and then crashed in
// Bullet (NaN Poisson ratio, 1e308 Pa, 1e-308 kg/m^3: segfaults), ran for ever (1e-308 mm/s; fit
// nodes 1e-308 N apart) or failed an internal invariant (a 1e20 mm radius). Now each is an input
// error naming the option and its range, before anything is simulated.
TEST(SqueezeCheckCli, ImplausibleNumbersAreRefusedWithTheirOptionsRange) {
  const std::pair<const char*, const char*> cases[] = {
      {"calibrate squeeze-check --poisson nan", "--poisson: expected a number in [0, 0.49]"},
      {"calibrate squeeze-check --modulus-Pa 1e308", "--modulus-Pa: expected a number in [100, 1e+10] Pa"},
      {"calibrate squeeze-check --density 1e-308", "--density: expected a number in [1, 20000] kg/m^3"},
      {"calibrate squeeze-check --rate-mm-s 1e-308", "--rate-mm-s: expected a number in [0.1, 1000] mm/s"},
      {"calibrate squeeze-check --radius-mm 1e20", "--radius-mm: expected a number in [1, 250] mm"},
      {"calibrate squeeze-check --cells 100000", "--cells: expected an even integer in [4, 24]"},
      {"calibrate squeeze-check --polar-grading 1e-308", "--polar-grading: expected a number in [0.05, 1]"},
      {"calibrate fit --no-twin-mapping --out m.yaml --node-step 1e-308", "--node-step: expected a number in [0.05, 50] N"},
      {"calibrate bench --repeat 2.5", "--repeat: expected an integer in [1, 1000], got '2.5'"},
  };
  for (const auto& [args, message] : cases) {
    const RunResult r = run(args, 60);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  }
}

// A sphere too soft to reach 0.02 N, where a trial's loading curve starts, has no Hertz fit: the
// summary says so instead of printing a fitted k of 0 and E_fit / E = 0.
TEST(SqueezeCheckCli, NoLoadingCurveMeansNoFitNotAFitOfZero) {
  const RunResult r = run("calibrate squeeze-check --modulus-Pa 100", 300);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("# production Hertz fit: none (0 samples"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("E_fit / E = 0.0000"), std::string::npos) << r.out;
}
