// The dump's tactile.csv: a row per pad per frame, with the derived signals as delivered, and no
// made-up value where the pipeline measured nothing; its camera.csv: each frame's calibration.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sensors/rig/episode_dump.h"
#include "tests/sensors/png_test_reader.h"

using namespace twin;
namespace fs = std::filesystem;

namespace {

TactileMsg padFrame(int finger, TimeUs capture_us, bool in_contact) {
  TactileMsg m;
  m.capture_us = capture_us;
  m.finger = finger;
  m.width_px = 4;
  m.height_px = 3;
  m.mm_per_px = 0.0625;
  m.rgb.assign(4 * 3 * 3, 128);
  m.in_contact = in_contact;
  if (in_contact) {
    m.contact_area_mm2 = 12.5;
    m.contact_centroid_mm = {1.5, -2.25};
    m.normal_force_estimate_N = 0.8;
    m.max_indentation_mm = 0.4;
    m.slip_markers = 7;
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

TEST(EpisodeDump, TactileRowsLeaveTheCentroidEmptyWithoutContactAndTheDepthWithoutDepth) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump";
  fs::remove_all(dir);
  {
    EpisodeDump dump(dir.string());
    dump.onTactile(padFrame(0, 17000, false), 29000);
    dump.onTactile(padFrame(1, 50000, true), 62000);
    TactileMsg dark = padFrame(0, 50000, true);  // a dead LED channel: contact, but no depth or force
    dark.depth_valid = false;
    dark.normal_force_estimate_N = dark.max_indentation_mm = 0;
    dump.onTactile(dark, 62000);
    dump.finish();
  }
  const std::vector<std::string> rows = lines(dir / "tactile.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0],
            "capture_s,delivered_s,finger,in_contact,contact_area_mm2,centroid_x_mm,centroid_y_mm,"
            "normal_force_estimate_N,max_indentation_mm,shear_x_mm,shear_y_mm,slip_indicator,file,mm_per_px,slip_markers");
  // (0, 0) would be a contact at the field's centre: without contact the two cells are empty.
  EXPECT_EQ(rows[1], "0.017000,0.029000,0,0,0,,,0,0,0,0,0,tactile/left_0000_t000.0170s.png,0.0625,0");
  EXPECT_EQ(rows[2], "0.050000,0.062000,1,1,12.5,1.5,-2.25,0.8,0.4,0,0,0,tactile/right_0000_t000.0500s.png,0.0625,7");
  // A 0 N force would read as a pad that touches without pressing: the two cells are empty.
  EXPECT_EQ(rows[3], "0.050000,0.062000,0,1,12.5,1.5,-2.25,,,0,0,0,tactile/left_0001_t000.0500s.png,0.0625,7");
  EXPECT_TRUE(fs::exists(dir / "tactile" / "left_0000_t000.0170s.png"));
  EXPECT_TRUE(fs::exists(dir / "tactile" / "right_0000_t000.0500s.png"));
  fs::remove_all(dir);
}

// camera.csv gives what back-projecting a depth image needs, per frame: the intrinsics and the
// optical frame's pose in the world, as the controller was given them, with the frame's files.
TEST(EpisodeDump, CameraRowsCarryEachFramesCalibration) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_camera";
  fs::remove_all(dir);
  CameraFrameMsg m;
  m.capture_us = 33000;
  m.intrinsics = {4, 3, 3.5, 3.25, 1.5, 1.0};
  m.rgb.assign(4 * 3 * 3, 90);
  m.depth_mm.assign(4 * 3, 500);
  // A half-turn and more about a skew axis: the rotation's trace is negative, where a matrix's
  // quaternion may come out with either sign.
  m.X_WC = Eigen::Translation3d(0.1, -0.2, 0.6) * Eigen::AngleAxisd(3.0, Eigen::Vector3d(-1, -2, -3).normalized());
  {
    EpisodeDump dump(dir.string());
    dump.onCameraFrame(m, 51000);
    dump.finish();
  }
  const std::vector<std::string> rows = lines(dir / "camera.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0],
            "frame,capture_s,delivered_s,rgb_file,depth_file,width_px,height_px,fx_px,fy_px,cx_px,cy_px,"
            "x_m,y_m,z_m,qw,qx,qy,qz");
  int frame = -1, w = 0, h = 0;
  double capture = 0, delivered = 0, fx = 0, fy = 0, cx = 0, cy = 0, x = 0, y = 0, z = 0, qw = 0, qx = 0, qy = 0, qz = 0;
  char rgb[128] = {}, depth[128] = {};
  ASSERT_EQ(std::sscanf(rows[1].c_str(), "%d,%lf,%lf,%127[^,],%127[^,],%d,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf",
                        &frame, &capture, &delivered, rgb, depth, &w, &h, &fx, &fy, &cx, &cy, &x, &y, &z, &qw, &qx, &qy,
                        &qz),
            18)
      << rows[1];
  EXPECT_EQ(frame, 0);
  EXPECT_DOUBLE_EQ(capture, 0.033);
  EXPECT_DOUBLE_EQ(delivered, 0.051);
  EXPECT_EQ(std::string(rgb), "camera/rgb_0000_t000.0330s.png");
  EXPECT_EQ(std::string(depth), "camera/depth_0000_t000.0330s.png");
  EXPECT_TRUE(fs::exists(dir / rgb));
  EXPECT_TRUE(fs::exists(dir / depth));
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 3);
  EXPECT_DOUBLE_EQ(fx, 3.5);
  EXPECT_DOUBLE_EQ(fy, 3.25);
  EXPECT_DOUBLE_EQ(cx, 1.5);
  EXPECT_DOUBLE_EQ(cy, 1.0);
  EXPECT_GE(qw, 0.0);
  const Eigen::Isometry3d X_WC = Eigen::Translation3d(x, y, z) * Eigen::Quaterniond(qw, qx, qy, qz);
  EXPECT_LT((X_WC.matrix() - m.X_WC.matrix()).cwiseAbs().maxCoeff(), 1e-8) << rows[1];
  fs::remove_all(dir);
}

// An episode that ends before its first frame (interrupted at once, or a blow-up in the first
// steps) has nothing for the contact sheet: finish() says so with "" and writes none, rather than
// returning a path with no file behind it. With a frame the sheet is written where it says.
TEST(EpisodeDump, ContactSheetOnlyWhenThereIsAFrame) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_sheet";
  fs::remove_all(dir);
  {
    EpisodeDump empty(dir.string());
    EXPECT_EQ(empty.finish(), "");
  }
  EXPECT_FALSE(fs::exists(dir / "contact_sheet.png"));
  EXPECT_TRUE(fs::exists(dir / "ft.csv"));  // the streams' headers are still written
  {
    EpisodeDump one(dir.string());
    one.onTactile(padFrame(0, 17000, true), 29000);
    EXPECT_EQ(one.finish(), (dir / "contact_sheet.png").string());
  }
  EXPECT_TRUE(fs::exists(dir / "contact_sheet.png"));
  fs::remove_all(dir);
}

// The contact sheet holds six RGB frames, the depth preview and both pads' strongest presses: nine
// tiles, three rows of four (240 px tiles, 4 px gaps: 3 * 240 + 4 * 4 = 736 px high), whatever the
// episode's length. The sheet used to space its frames by the expected duration: the last slot,
// due at the episode's end, was never filled (two rows), and a closed-loop trial that ended early
// left most of them empty.
TEST(EpisodeDump, ContactSheetHasSixCameraFramesWhateverTheEpisodesLength) {
  for (int frames : {7, 40, 225}) {
    SCOPED_TRACE(std::to_string(frames) + " camera frames");
    const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_six";
    fs::remove_all(dir);
    {
      EpisodeDump dump(dir.string());
      dump.onTactile(padFrame(0, 17000, true), 29000);
      dump.onTactile(padFrame(1, 17000, true), 29000);
      for (int i = 0; i < frames; ++i) {
        CameraFrameMsg m;
        m.capture_us = 33000 * (i + 1);
        m.intrinsics = {8, 6, 8, 8, 3.5, 2.5};
        m.rgb.assign(8 * 6 * 3, static_cast<std::uint8_t>(i));
        m.depth_mm.assign(8 * 6, static_cast<std::uint16_t>(400 + i));
        dump.onCameraFrame(m, m.capture_us + 18000);
      }
      dump.finish();
    }
    const twin_png_test::Decoded sheet = twin_png_test::readPng((dir / "contact_sheet.png").string());
    EXPECT_EQ(sheet.height, 736u);
    ASSERT_EQ(sheet.width, 1300u);  // four 320 px tiles (8 x 6 and 4 x 3 images, 240 px high), five gaps
    // Each tile is one frame's uniform value (frame i is i): the first and the last frame, four in
    // between in time order, then the depth preview and the pads' presses (128).
    const auto tile = [&](int i) { return sheet.rows[4 + (i / 4) * 244 + 120][3 * (4 + (i % 4) * 324 + 160)]; };
    EXPECT_EQ(tile(0), 0);
    EXPECT_EQ(tile(5), frames - 1);
    for (int k = 1; k < 6; ++k) EXPECT_GT(tile(k), tile(k - 1)) << "tile " << k;
    EXPECT_EQ(tile(7), 128);
    EXPECT_EQ(tile(8), 128);
    EXPECT_TRUE(fs::exists(dir / "depth_preview.png"));
    fs::remove_all(dir);
  }
}

// Names sort in time order however long the episode: the stamp widens past 9,999 frames and 999 s
// (15,000 frames of a 2 kHz camera sorted frame 10000 straight after 0999).
TEST(EpisodeDump, NamesSortInTimeOrderHoweverLongTheEpisode) {
  const auto widths = [](double s, TimeUs period) {
    const DumpStampWidths w = dumpStampWidthsFor(s, period);
    return std::to_string(w.index_digits) + "," + std::to_string(w.second_digits);
  };
  EXPECT_EQ(widths(25, 33000), "4,3");   // the default: rgb_0113_t003.7620s.png
  EXPECT_EQ(widths(999.9, 100000), "4,3");  // 9,999 frames
  EXPECT_EQ(widths(1000, 100000), "5,4");   // 10,000 frames, t1000.0000s
  EXPECT_EQ(widths(25, 500), "5,3");        // 50,000 frames
  EXPECT_EQ(widths(3600, 33000), "6,4");
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_widths";
  fs::remove_all(dir);
  {
    EpisodeDump dump(dir.string(), dumpStampWidthsFor(3600, 500));
    dump.onTactile(padFrame(0, 17000, true), 29000);
    dump.finish();
  }
  EXPECT_TRUE(fs::exists(dir / "tactile" / "left_0000000_t0000.0170s.png"));
  const std::vector<std::string> rows = lines(dir / "tactile.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NE(rows[1].find("tactile/left_0000000_t0000.0170s.png"), std::string::npos) << rows[1];
  fs::remove_all(dir);
}

// A disk that fills up under the dump's CSV streams (here ft.csv, written as ft.csv.writing until
// the dump finishes, points at /dev/full): finish()
// names the file instead of leaving it cut short without a word.
TEST(EpisodeDump, AStreamThatCannotBeWrittenIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_full";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/dev/full", dir / "ft.csv.writing");
  {
    EpisodeDump dump(dir.string());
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

// A run that fails after its dump was opened (no EGL display, a late configuration error) must not
// cost an earlier dump in the same folder its CSVs: they are replaced only when the dump finishes.
TEST(EpisodeDump, AnEarlierDumpsCsvsStayUntilTheNewOneFinishes) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_keep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"ft.csv", "tactile.csv", "camera.csv"}) std::ofstream(dir / name) << "earlier\n";
  {
    EpisodeDump dump(dir.string());
    dump.onTactile(padFrame(0, 17000, false), 29000);
  }  // dropped without finish(), as when the run throws
  for (const char* name : {"ft.csv", "tactile.csv", "camera.csv"}) {
    const std::vector<std::string> rows = lines(dir / name);
    ASSERT_EQ(rows.size(), 1u) << name;
    EXPECT_EQ(rows[0], "earlier") << name;
  }
  {
    EpisodeDump dump(dir.string());
    dump.onTactile(padFrame(0, 17000, false), 29000);
    dump.finish();
  }
  EXPECT_EQ(lines(dir / "tactile.csv").size(), 2u);  // header and the row
  EXPECT_FALSE(fs::exists(dir / "tactile.csv.writing"));
  // The failed run's measurements stay as its error message said, beside the whole dump's.
  EXPECT_EQ(lines(dir / "tactile.csv.partial").size(), 2u);
  fs::remove_all(dir);
}

// A run that fails before any measurement arrived (no EGL display, a bad setting found late) leaves
// no dump behind: the header-only CSVs and the folders the dump made go; one that got measurements
// keeps them as .partial files, and an earlier dump's files in a reused folder stay untouched.
TEST(EpisodeDump, AnUnfinishedDumpRemovesWhatItMadeOnlyWhenItReceivedNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_unfinished";
  fs::remove_all(dir);
  { EpisodeDump dump(dir.string()); }
  EXPECT_TRUE(fs::is_empty(dir)) << "nothing received: nothing left but the folder the run's caller made";
  fs::create_directories(dir / "camera");
  std::ofstream(dir / "camera" / "rgb_0000_t000.0330s.png") << "earlier";
  std::ofstream(dir / "ft.csv") << "earlier\n";
  { EpisodeDump dump(dir.string()); }
  EXPECT_TRUE(fs::exists(dir / "camera" / "rgb_0000_t000.0330s.png"));
  EXPECT_EQ(lines(dir / "ft.csv"), std::vector<std::string>{"earlier"});
  EXPECT_FALSE(fs::exists(dir / "tactile")) << "made by the dump, empty: removed";
  EXPECT_FALSE(fs::exists(dir / "ft.csv.partial"));
  {
    EpisodeDump dump(dir.string());
    WrenchMsg w;
    w.capture_us = 500;
    dump.onWrench(w, 4500);
  }
  EXPECT_EQ(lines(dir / "ft.csv.partial").size(), 2u) << "the header and the sample delivered";
  EXPECT_TRUE(fs::exists(dir / "tactile.csv.partial"));
  EXPECT_FALSE(fs::exists(dir / "ft.csv.writing"));
  EXPECT_EQ(lines(dir / "ft.csv"), std::vector<std::string>{"earlier"});
  // A later run that fails before its first measurement leaves those .partial files as they are
  // (until 2026-12-25 it emptied them on opening its own, then removed them).
  { EpisodeDump dump(dir.string()); }
  EXPECT_EQ(lines(dir / "ft.csv.partial").size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "ft.csv.writing"));
  fs::remove_all(dir);
}

// Stopped by Ctrl-C, an episode's CSVs, depth preview and contact sheet take names of their own:
// a whole earlier dump's in the same folder stay, and still list their frames.
TEST(EpisodeDump, AnInterruptedDumpLeavesAWholeEarlierOnesCsvsAndSheet) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_interrupted";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"ft.csv", "tactile.csv", "camera.csv", "contact_sheet.png"})
    std::ofstream(dir / name) << "earlier\n";
  {
    EpisodeDump dump(dir.string());
    dump.onTactile(padFrame(0, 17000, true), 29000);
    EXPECT_EQ(dump.finish(EpisodeDump::Ending::kInterrupted), (dir / "contact_sheet.interrupted.png").string());
  }
  for (const char* name : {"ft.csv", "tactile.csv", "camera.csv", "contact_sheet.png"})
    EXPECT_EQ(lines(dir / name), std::vector<std::string>{"earlier"}) << name;
  EXPECT_EQ(lines(dir / "tactile.interrupted.csv").size(), 2u);  // header and the row
  EXPECT_TRUE(fs::exists(dir / "ft.interrupted.csv"));
  EXPECT_FALSE(fs::exists(dir / "tactile.csv.writing"));
  EXPECT_FALSE(fs::exists(dir / "tactile.csv.partial"));
  fs::remove_all(dir);
}

// A dump that cannot even open its CSVs (here a folder holds tactile.csv.writing's name) throws,
// and takes away what it had made by then: no destructor runs after a constructor that threw.
TEST(EpisodeDump, ADumpThatCannotStartLeavesNothingOfItsOwn) {
  const fs::path dir = fs::path(::testing::TempDir()) / "twin_episode_dump_blocked";
  fs::remove_all(dir);
  fs::create_directories(dir / "tactile.csv.writing" / "x");
  EXPECT_ANY_THROW(EpisodeDump dump(dir.string()));
  EXPECT_FALSE(fs::exists(dir / "camera"));
  EXPECT_FALSE(fs::exists(dir / "tactile"));
  EXPECT_FALSE(fs::exists(dir / "ft.csv.writing"));
  EXPECT_TRUE(fs::exists(dir / "tactile.csv.writing" / "x")) << "not the dump's: kept";
  fs::remove_all(dir);
  // Nor when its second folder cannot be made (a file holds tactile/'s name): the camera/ it
  // had made goes (until 2026-12-25 the folders were made outside the clean-up).
  fs::create_directories(dir);
  std::ofstream(dir / "tactile") << "a file";
  EXPECT_ANY_THROW(EpisodeDump dump(dir.string()));
  EXPECT_FALSE(fs::exists(dir / "camera"));
  EXPECT_TRUE(fs::is_regular_file(dir / "tactile"));
  fs::remove_all(dir);
}
