// Input checks of the calibration readers found by a new-user audit: an unknown fruit in trials.csv,
// a column named twice, a rig log without its format line, and the replay CSV of a trial that was
// not simulated (its unmeasured quantities are empty cells, never a 0 that reads as a result).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "calibration/csv_table.h"
#include "calibration/fruit_trial_reader.h"
#include "calibration/trial_log_format.h"
#include "calibration/twin/trial_replay.h"
#include "core/error.h"
#include "temp_dir.h"

namespace cal = twin::calibration;
namespace fs = std::filesystem;

namespace {

// Each test's scratch folder.
class TempDir : public cal_test::TempDir {
 public:
  TempDir() : cal_test::TempDir("twin_cal_input_checks") {}
};

/// Runs `f`, expects an InputError, returns it (field and message).
template <typename F>
twin::InputError errorOf(F f) {
  try {
    f();
  } catch (const twin::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return twin::InputError("", "", "");
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string c;
  std::stringstream ss(line);
  while (std::getline(ss, c, ',')) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

const char* kGoodFruit =
    "t_s,force_N,goal_force_N,position_mm\n"
    "0.0,0.2,0.2,35.0\n"
    "0.01,0.3,0.3,35.1\n"
    "0.02,0.4,0.4,35.2\n";

}  // namespace

TEST(FruitTrialIndex, AnUnknownFruitIsRefusedWithItsLineAndTheAllowedNames) {
  TempDir d;
  d.write("kiwi/a.csv", kGoodFruit);
  d.write("trials.csv",
          "file,fruit,split,rupture_force_N,samples\nkiwi/a.csv,kiwi,train,5.5,3\nkiwi/a.csv,apple,train,5.5,3\n");
  const twin::InputError e = errorOf([&] { cal::loadFruitSqueezeDataset(d.path()); });
  const std::string m = e.what();
  EXPECT_EQ(e.field(), "fruit") << m;
  EXPECT_NE(m.find("trials.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("line 3, column 2"), std::string::npos) << m;
  EXPECT_NE(m.find("'apple'"), std::string::npos) << m;
  EXPECT_NE(m.find("banana, kiwi or mango"), std::string::npos) << m;
}

TEST(CsvTable, AColumnNamedTwiceIsAnError) {
  TempDir d;
  const std::string p = d.write("dup.csv", "t_s,force_N,force_N,position_mm\n0,0.2,0.3,35\n");
  const twin::InputError e = errorOf([&] { cal::readFruitSqueezeTrial(p, "kiwi"); });
  const std::string m = e.what();
  EXPECT_EQ(e.field(), "force_N") << m;
  EXPECT_NE(m.find("dup.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("line 1"), std::string::npos) << m;
  EXPECT_NE(m.find("columns 2 and 3"), std::string::npos) << m;
  // The same check covers the twin and rig formats, which share the CSV reader.
  const std::string rig =
      "# format: rig-export-v1\n# category: peach\nt_s,gripper_aperture_mm,gripper_aperture_mm,gripper_force_N\n0,80,80,1\n";
  EXPECT_EQ(errorOf([&] { cal::parseRigExportLog(rig, "rig.csv"); }).field(), "gripper_aperture_mm");
}

TEST(AnyTrialFile, ARigLogWithoutItsFormatLineIsBlamedForTheFormatLine) {
  TempDir d;
  const std::string p =
      d.write("rig.csv", "# category: peach\n# outcome: intact\nt_s,gripper_aperture_mm,gelsight_force_N\n0,80,0.1\n0.01,79.9,0.2\n");
  const twin::InputError e = errorOf([&] { cal::readAnyTrialFile(p, "peach"); });
  const std::string m = e.what();
  EXPECT_EQ(e.field(), "format") << m;
  EXPECT_NE(m.find("rig.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("# format: rig-export-v1"), std::string::npos) << m;
  EXPECT_EQ(m.find("missing required column 'force_N'"), std::string::npos) << m;
  // A fruit-squeeze file (no format line) still reports its own missing column.
  const std::string f = d.write("f.csv", "t_s,force_N,goal_force_N\n0,1,1\n");
  EXPECT_NE(std::string(errorOf([&] { cal::readAnyTrialFile(f, "kiwi"); }).what()).find("'position_mm'"),
            std::string::npos);
}

TEST(ReplayCsv, QuantitiesNotMeasuredAreEmptyCells) {
  cal::CategoryReplay c;
  c.category = "banana";
  cal::TrialReplay r;  // what the replay keeps for a trial beyond the closure cap
  r.category = "banana";
  r.file = "/data/fruit-squeeze/banana/x.csv";
  r.ok = false;
  r.note = "needs 14.1 mm of closure; beyond 20 % of the diameter (6.8 mm): not replayed";
  r.samples = 120;
  r.max_compression_mm = 13.9;
  r.peak_force_N = 9.0;
  r.rupture_force_N = 9.0;
  r.hertz_E_Pa = 5e5;
  r.sim_E_Pa = 4e5;
  r.sim_max_closure_mm = 14.1;
  c.trials.push_back(r);
  std::stringstream csv(cal::formatReplayCsv({c}, cal::ReplayModulus::twin));
  std::string header, row;
  ASSERT_TRUE(std::getline(csv, header));
  ASSERT_TRUE(std::getline(csv, row));
  const auto h = cells(header), v = cells(row);
  ASSERT_EQ(h.size(), v.size()) << row;
  auto cell = [&](const std::string& name) {
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return v[i];
    ADD_FAILURE() << "no column " << name;
    return std::string("?");
  };
  for (const char* unmeasured : {"sim_nodes", "sim_substeps", "sim_wall_s", "rms_N", "rms_over_peak"})
    EXPECT_EQ(cell(unmeasured), "") << unmeasured << " in " << row;
  EXPECT_EQ(cell("ok"), "0");
  EXPECT_EQ(cell("samples"), "120");
  EXPECT_EQ(cell("peak_force_N"), "9.0000");
}
