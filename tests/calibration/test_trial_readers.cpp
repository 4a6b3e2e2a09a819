// Readers of every trial-log format: good files parse; malformed ones (missing column,
// non-numeric cell, empty file, ragged row, bad metadata) fail with messages that name the file,
// the line/column and what was expected; a folder in a file's place is called a folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "calibration/csv_table.h"
#include "calibration/fruit_trial_reader.h"
#include "calibration/hyperelastic_fit.h"
#include "calibration/synthetic_trials.h"
#include "calibration/trial_log_format.h"
#include "core/error.h"
#include "temp_dir.h"

namespace cal = twin::calibration;
namespace fs = std::filesystem;

namespace {

// Each test's scratch folder.
class TempDir : public cal_test::TempDir {
 public:
  TempDir() : cal_test::TempDir("twin_cal_readers") {}
};

/// Runs `f`, expects an InputError, returns its message.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const twin::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

const char* kGoodFruit =
    "t_s,force_N,goal_force_N,position_mm\n"
    "0.0,0.2,0.2,35.0\n"
    "0.01,0.3,0.3,35.1\n"
    "0.02,0.4,0.4,35.2\n";

}  // namespace

TEST(FruitTrialReader, ReadsColumnsAndAssignsPad) {
  TempDir d;
  const auto p = d.write("kiwi/a.csv", kGoodFruit);
  const cal::SqueezeTrial t = cal::readFruitSqueezeTrial(p, "kiwi");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t.force_N[2], 0.4);
  EXPECT_DOUBLE_EQ(t.closure_mm[1], 35.1);
  EXPECT_EQ(t.goal_force_N.size(), 3u);
  EXPECT_NEAR(t.fingertip.a_N_per_mm2, 4.2755, 1e-3);
  EXPECT_NEAR(cal::readFruitSqueezeTrial(p, "mango").fingertip.b_N_per_mm, 4.4405, 1e-3);
}

TEST(FruitTrialReader, MissingColumnNamesFileLineAndExpectedColumns) {
  TempDir d;
  const auto p = d.write("bad.csv", "t_s,force_N,goal_force_N\n0,1,1\n");
  const std::string m = errorOf([&] { cal::readFruitSqueezeTrial(p, "kiwi"); });
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("line 1"), std::string::npos) << m;
  EXPECT_NE(m.find("missing required column 'position_mm'"), std::string::npos) << m;
  EXPECT_NE(m.find("found t_s,force_N,goal_force_N"), std::string::npos) << m;
}

TEST(FruitTrialReader, NonNumericCellNamesLineColumnAndText) {
  TempDir d;
  const auto p = d.write("bad.csv", "t_s,force_N,goal_force_N,position_mm\n0,0.2,0.2,35\n0.01,abc,0.3,35.1\n");
  const std::string m = errorOf([&] { cal::readFruitSqueezeTrial(p, "kiwi"); });
  EXPECT_NE(m.find(p), std::string::npos) << m;
  EXPECT_NE(m.find("field 'force_N'"), std::string::npos) << m;
  EXPECT_NE(m.find("line 3, column 2"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a finite number, found 'abc'"), std::string::npos) << m;
}

// A folder given where a trial file belongs opens as a stream that reads nothing: it must be
// called a folder, not "file is empty".
TEST(TrialFiles, AFolderIsCalledAFolder) {
  TempDir d;
  d.write("sub/x.csv", "");
  const std::string folder = d.path() + "/sub";
  const std::string m = errorOf([&] { cal::readAnyTrialFile(folder, "kiwi"); });
  EXPECT_NE(m.find(folder), std::string::npos) << m;
  EXPECT_NE(m.find("is a folder"), std::string::npos) << m;
}

TEST(FruitTrialReader, EmptyFileAndHeaderOnly) {
  TempDir d;
  const auto empty = d.write("empty.csv", "");
  std::string m = errorOf([&] { cal::readFruitSqueezeTrial(empty, "kiwi"); });
  EXPECT_NE(m.find(empty), std::string::npos) << m;
  EXPECT_NE(m.find("file is empty"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a header line"), std::string::npos) << m;
  const auto header = d.write("header.csv", "t_s,force_N,goal_force_N,position_mm\n");
  m = errorOf([&] { cal::readFruitSqueezeTrial(header, "kiwi"); });
  EXPECT_NE(m.find("no data rows after the header on line 1"), std::string::npos) << m;
}

TEST(FruitTrialReader, RaggedRowAndMissingFile) {
  TempDir d;
  const auto p = d.write("ragged.csv", "t_s,force_N,goal_force_N,position_mm\n0,1,1,35\n0.1,1,1\n");
  std::string m = errorOf([&] { cal::readFruitSqueezeTrial(p, "kiwi"); });
  EXPECT_NE(m.find("line 3: expected 4 cells"), std::string::npos) << m;
  EXPECT_NE(m.find("found 3"), std::string::npos) << m;
  m = errorOf([&] { cal::readFruitSqueezeTrial(d.path() + "/nope.csv", "kiwi"); });
  EXPECT_NE(m.find("nope.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
}

TEST(FruitTrialReader, TimeGoingBackwardsIsAnError) {
  TempDir d;
  const auto p = d.write("t.csv", "t_s,force_N,goal_force_N,position_mm\n0.1,1,1,35\n0.05,1,1,35\n");
  const std::string m = errorOf([&] { cal::readFruitSqueezeTrial(p, "kiwi"); });
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  EXPECT_NE(m.find("non-decreasing time"), std::string::npos) << m;
}

TEST(FruitTrialIndex, DatasetChecksSampleCountsAndLabels) {
  TempDir d;
  d.write("kiwi/a.csv", kGoodFruit);
  d.write("trials.csv", "file,fruit,split,rupture_force_N,samples\nkiwi/a.csv,kiwi,train,5.5,3\n");
  const auto trials = cal::loadFruitSqueezeDataset(d.path());
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_DOUBLE_EQ(*trials[0].rupture_force_N, 5.5);
  EXPECT_EQ(trials[0].outcome, "ruptured");

  d.write("trials.csv", "file,fruit,split,rupture_force_N,samples\nkiwi/a.csv,kiwi,train,5.5,4\n");
  std::string m = errorOf([&] { cal::loadFruitSqueezeDataset(d.path()); });
  EXPECT_NE(m.find("trials.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("line 2: says 4 samples"), std::string::npos) << m;

  d.write("trials.csv", "file,fruit,split,rupture_force_N,samples\nkiwi/a.csv,kiwi,train,five,3\n");
  m = errorOf([&] { cal::loadFruitSqueezeDataset(d.path()); });
  EXPECT_NE(m.find("field 'rupture_force_N'"), std::string::npos) << m;
  EXPECT_NE(m.find("line 2, column 4"), std::string::npos) << m;

  d.write("trials.csv", "file,split,rupture_force_N,samples\nkiwi/a.csv,train,5,3\n");
  m = errorOf([&] { cal::loadFruitSqueezeDataset(d.path()); });
  EXPECT_NE(m.find("missing required column 'fruit'"), std::string::npos) << m;
}

TEST(TwinTrialLog, RoundTripThroughTheFileFormat) {
  TempDir d;
  cal::SyntheticSqueezeSpec spec;
  spec.category = "tomato";
  spec.rupture_force_N = 3.0;
  const cal::TwinTrialRecord rec = cal::synthesizeSqueeze(spec);
  const std::string p = d.path() + "/trial.csv";
  cal::writeTwinTrialLog(p, rec);
  const cal::SqueezeTrial t = cal::readAnyTrialFile(p, "ignored");
  EXPECT_EQ(t.format, "twin-trial-v1");
  EXPECT_EQ(t.category, "tomato");
  EXPECT_EQ(t.outcome, "ruptured");
  EXPECT_NEAR(*t.rupture_force_N, 3.0, 1e-9);
  ASSERT_EQ(t.size(), rec.t_s.size());
  // Squeeze force is the tactile one; closure is the aperture's decrease.
  EXPECT_NEAR(t.force_N[10], rec.tactile_force_N[10], 1e-5);
  EXPECT_NEAR(t.closure_mm[10], rec.gripper_aperture_mm[0] - rec.gripper_aperture_mm[10], 1e-5);
  EXPECT_NEAR(t.fingertip.a_N_per_mm2, spec.pad.a_N_per_mm2, 1e-9);
}

TEST(TwinTrialLog, MalformedFilesAreReported) {
  cal::SyntheticSqueezeSpec spec;
  std::string text = cal::formatTwinTrialLog(cal::synthesizeSqueeze(spec));
  // Missing F/T column.
  std::string no_ft = text;
  no_ft.replace(no_ft.find("ft_tz_Nm"), 8, "torque_z");
  std::string m = errorOf([&] { cal::parseTwinTrialLog(no_ft, "x.csv"); });
  EXPECT_NE(m.find("x.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("missing required column 'ft_tz_Nm'"), std::string::npos) << m;
  // No format line.
  std::string no_format = text.substr(text.find('\n') + 1);
  m = errorOf([&] { cal::parseTwinTrialLog(no_format, "y.csv"); });
  EXPECT_NE(m.find("# format: twin-trial-v1"), std::string::npos) << m;
  // Ruptured without a rupture force.
  std::string no_label = text;
  const auto at = no_label.find("# rupture_force_N");
  no_label.erase(at, no_label.find('\n', at) - at + 1);
  m = errorOf([&] { cal::parseTwinTrialLog(no_label, "z.csv"); });
  EXPECT_NE(m.find("rupture_force_N"), std::string::npos) << m;
  // Bad outcome word, with its line.
  std::string bad_outcome = text;
  bad_outcome.replace(bad_outcome.find("ruptured"), 8, "squashed");
  m = errorOf([&] { cal::parseTwinTrialLog(bad_outcome, "w.csv"); });
  EXPECT_NE(m.find("line 3: expected ruptured, intact or unknown, found 'squashed'"), std::string::npos) << m;
  // A metadata key given twice: the second category must not silently win over the first.
  std::string two_categories = text;
  const auto cat = two_categories.find("# category:");
  two_categories.insert(two_categories.find('\n', cat) + 1, "# category: kiwi\n");
  m = errorOf([&] { cal::parseTwinTrialLog(two_categories, "v.csv"); });
  EXPECT_NE(m.find("v.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("line 3: '# category:' is given twice (lines 2 and 3); expected each metadata key once"),
            std::string::npos)
      << m;
}

TEST(RigExportLog, ReadsGelSightForceAndRejectsMissingForce) {
  const std::string ok =
      "# format: rig-export-v1\n# category: peach\n# outcome: intact\n"
      "t_s,gripper_aperture_mm,gripper_force_N,gelsight_force_N\n"
      "0,80,0.1,0.2\n0.01,79.9,0.2,0.3\n";
  const cal::SqueezeTrial t = cal::parseRigExportLog(ok, "rig.csv");
  EXPECT_EQ(t.category, "peach");
  EXPECT_DOUBLE_EQ(t.force_N[1], 0.3);  // GelSight preferred over the actuator estimate
  EXPECT_NEAR(t.closure_mm[1], 0.1, 1e-12);
  EXPECT_TRUE(t.fingertip.isRigid());
  const std::string no_force = "# format: rig-export-v1\n# category: peach\nt_s,gripper_aperture_mm\n0,80\n";
  const std::string m = errorOf([&] { cal::parseRigExportLog(no_force, "rig.csv"); });
  EXPECT_NE(m.find("gelsight_force_N or gripper_force_N"), std::string::npos) << m;
  const std::string no_cat = "# format: rig-export-v1\nt_s,gripper_aperture_mm,gripper_force_N\n0,80,1\n";
  EXPECT_NE(errorOf([&] { cal::parseRigExportLog(no_cat, "rig.csv"); }).find("# category: NAME"), std::string::npos);
}

TEST(TensileReader, ParsesParameterBlockAndReportsBadCells) {
  TempDir d;
  const std::string head =
      "PARAMETER;INFO;URL;;\nSpecimen Thickness (mm);3;;;\nMaterial;TestSil;;;\n;;;;\n"
      "Time (s);True Strain;True Stress (MPa);Engineering Strain;Engineering Stress (MPa)\n";
  const auto p = d.write("s.csv", head + "0.1;0.1;0.011;0.105;0.01\n0.2;0.2;0.024;0.22;0.02\n");
  const cal::TensileCurve c = cal::readTensileCurve(p);
  EXPECT_EQ(c.material, "TestSil");
  EXPECT_EQ(c.parameters.at("Specimen Thickness (mm)"), "3");
  ASSERT_EQ(c.engineering_strain.size(), 2u);
  EXPECT_DOUBLE_EQ(c.engineering_stress_MPa[1], 0.02);
  const auto bad = d.write("b.csv", head + "0.1;0.1;0.011;x;0.01\n");
  const std::string m = errorOf([&] { cal::readTensileCurve(bad); });
  EXPECT_NE(m.find("line 6, column 4"), std::string::npos) << m;
  EXPECT_NE(m.find("Engineering Strain"), std::string::npos) << m;
  const auto no_header = d.write("n.csv", "PARAMETER;INFO\nMaterial;X\n");
  EXPECT_NE(errorOf([&] { cal::readTensileCurve(no_header); }).find("missing data header"), std::string::npos);
  const auto empty = d.write("e.csv", "");
  EXPECT_NE(errorOf([&] { cal::readTensileCurve(empty); }).find("file is empty"), std::string::npos);
}
