// The dump's tactile.csv: a row per pad per frame, with the derived signals as delivered, and no
// made-up value where the pipeline measured nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sensors/rig/episode_dump.h"

using namespace twin;
namespace fs = std::filesystem;

namespace {

TactileMsg padFrame(int finger, TimeUs capture_us, bool in_contact) {
  TactileMsg m;
  m.capture_us = capture_us;
  m.finger = finger;
  m.width_px = 4;
  m.height_px = 3;
  m.rgb.assign(4 * 3 * 3, 128);
  m.in_contact = in_contact;
  if (in_contact) {
    m.contact_area_mm2 = 12.5;
    m.contact_centroid_mm = {1.5, -2.25};
    m.normal_force_estimate_N = 0.8;
    m.max_indentation_mm = 0.4;
  }
  return m;
}

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(EpisodeDump, TactileRowsLeaveTheCentroidEmptyWithoutContact) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump";
  fs::remove_all(dir);
  {
    EpisodeDump dump(dir.string(), 1.0);
    dump.onTactile(padFrame(0, 17000, false), 29000);
    dump.onTactile(padFrame(1, 50000, true), 62000);
    dump.finish();
  }
  const std::vector<std::string> rows = lines(dir / "tactile.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0],
            "capture_s,delivered_s,finger,in_contact,contact_area_mm2,centroid_x_mm,centroid_y_mm,"
            "normal_force_estimate_N,max_indentation_mm,shear_x_mm,shear_y_mm,slip_indicator");
  // (0, 0) would be a contact at the field's centre: without contact the two cells are empty.
  EXPECT_EQ(rows[1], "0.0170,0.0290,0,0,0,,,0,0,0,0,0");
  EXPECT_EQ(rows[2], "0.0500,0.0620,1,1,12.5,1.5,-2.25,0.8,0.4,0,0,0");
  EXPECT_TRUE(fs::exists(dir / "tactile" / "left_0000_t000.0170s.png"));
  fs::remove_all(dir);
}

// An episode that ends before its first frame (interrupted at once, or a blow-up in the first
// steps) has nothing for the contact sheet: finish() says so with "" and writes none, rather than
// returning a path with no file behind it. With a frame the sheet is written where it says.
TEST(EpisodeDump, ContactSheetOnlyWhenThereIsAFrame) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_sheet";
  fs::remove_all(dir);
  {
    EpisodeDump empty(dir.string(), 1.0);
    EXPECT_EQ(empty.finish(), "");
  }
  EXPECT_FALSE(fs::exists(dir / "contact_sheet.png"));
  EXPECT_TRUE(fs::exists(dir / "ft.csv"));  // the streams' headers are still written
  {
    EpisodeDump one(dir.string(), 1.0);
    one.onTactile(padFrame(0, 17000, true), 29000);
    EXPECT_EQ(one.finish(), (dir / "contact_sheet.png").string());
  }
  EXPECT_TRUE(fs::exists(dir / "contact_sheet.png"));
  fs::remove_all(dir);
}

// A disk that fills up under the dump's CSV streams (here ft.csv points at /dev/full): finish()
// names the file instead of leaving it cut short without a word.
TEST(EpisodeDump, AStreamThatCannotBeWrittenIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_full";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "ft.csv");
  {
    EpisodeDump dump(dir.string(), 1.0);
    dump.onWrench(WrenchMsg{}, 4000);
    try {
      dump.finish();
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ft.csv"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("is the disk full?"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}
