#include "sensors/rig/episode_dump.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

#include <Eigen/Geometry>

#include "core/error.h"
#include "sensors/depth_preview.h"

namespace twin {
namespace {

constexpr int kSheetFrames = 6;

std::string stamp(int index, TimeUs capture_us, const DumpStampWidths& w) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%0*d_t%0*.4fs", w.index_digits, index, w.second_digits + 5, toSeconds(capture_us));
  return buf;
}

int digits(double n) {
  int d = 1;
  for (double limit = 10; n >= limit && d < 19; limit *= 10) ++d;
  return d;
}

// The CSVs are written under a name of their own and take their place in finish(): a run that
// fails on its way (no EGL display, a bad configuration found late) leaves an earlier dump's CSVs
// whole, listing its frames, and an earlier failed run's .partial ones too unless this run has
// measurements of its own to keep in their place.
constexpr const char* kWriting = ".writing";
constexpr const char* kPartial = ".partial";
constexpr const char* kCsvNames[] = {"ft", "tactile", "camera"};

std::ofstream openCsv(const std::string& path, const char* header) {
  std::ofstream out(path + kWriting);
  if (!out) throw InputError(path + kWriting, "", std::string("cannot write the dump file (") + std::strerror(errno) + ")");
  out << header;
  return out;
}

}  // namespace

DumpStampWidths dumpStampWidthsFor(double max_episode_s, TimeUs shortest_period_us) {
  DumpStampWidths w;
  const double frames = std::floor(max_episode_s * 1e6 / static_cast<double>(std::max<TimeUs>(1, shortest_period_us)));
  w.index_digits = std::max(w.index_digits, digits(frames));
  w.second_digits = std::max(w.second_digits, digits(std::floor(max_episode_s)));
  return w;
}

EpisodeDump::EpisodeDump(const std::string& dir, const DumpStampWidths& widths) : dir_(dir), widths_(widths) {
  try {
    for (const char* sub : {"camera", "tactile"}) {
      const std::filesystem::path folder = std::filesystem::path(dir) / sub;
      if (std::filesystem::create_directories(folder)) made_folders_.push_back(folder.string());
    }
    openCsvs();
  } catch (...) {
    removeWhatItMade();  // no destructor runs for an object whose constructor threw
    throw;
  }
}

void EpisodeDump::openCsvs() {
  const std::string& dir = dir_;
  ft_csv_ = openCsv(dir + "/ft.csv", "capture_s,delivered_s,fx_N,fy_N,fz_N,tx_Nm,ty_Nm,tz_Nm,saturated\n");
  tactile_csv_ = openCsv(dir + "/tactile.csv",
                         "capture_s,delivered_s,finger,in_contact,contact_area_mm2,centroid_x_mm,centroid_y_mm,"
                         "normal_force_estimate_N,max_indentation_mm,shear_x_mm,shear_y_mm,slip_indicator,file,"
                         "mm_per_px,slip_markers\n");
  camera_csv_ = openCsv(dir + "/camera.csv",
                        "frame,capture_s,delivered_s,rgb_file,depth_file,width_px,height_px,fx_px,fy_px,cx_px,cy_px,"
                        "x_m,y_m,z_m,qw,qx,qy,qz\n");
}

void EpisodeDump::onWrench(const WrenchMsg& m, TimeUs delivered_us) {
  ++wrench_samples_;
  char line[256];
  std::snprintf(line, sizeof line, "%.6f,%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d\n", toSeconds(m.capture_us),
                toSeconds(delivered_us), m.force_S_N.x(), m.force_S_N.y(), m.force_S_N.z(), m.torque_S_Nm.x(),
                m.torque_S_Nm.y(), m.torque_S_Nm.z(), m.saturated ? 1 : 0);
  ft_csv_ << line;
}

void EpisodeDump::onTactile(const TactileMsg& m, TimeUs delivered_us) {
  const int f = m.finger == 0 ? 0 : 1;
  const std::string file =
      "tactile/" + std::string(f == 0 ? "left_" : "right_") + stamp(tactile_frames_[f]++, m.capture_us, widths_) + ".png";
  png_.writeRgb8(dir_ + "/" + file, m.width_px, m.height_px, m.rgb);
  // Without contact there is no centroid: its cells stay empty, since (0, 0) is the field's centre.
  char centroid[64] = ",";
  if (m.in_contact)
    std::snprintf(centroid, sizeof centroid, "%.4g,%.4g", m.contact_centroid_mm.x(), m.contact_centroid_mm.y());
  // Nor, when the image could not be inverted into depth (depth_valid), a force or an indentation.
  char depth[64] = ",";
  if (m.depth_valid) std::snprintf(depth, sizeof depth, "%.4g,%.4g", m.normal_force_estimate_N, m.max_indentation_mm);
  char line[448];
  std::snprintf(line, sizeof line, "%.6f,%.6f,%d,%d,%.4g,%s,%s,%.4g,%.4g,%.4g,%s,%.9g,%d\n", toSeconds(m.capture_us),
                toSeconds(delivered_us), f, m.in_contact ? 1 : 0, m.contact_area_mm2, centroid, depth,
                m.mean_shear_mm.x(), m.mean_shear_mm.y(), m.slip_indicator, file.c_str(), m.mm_per_px, m.slip_markers);
  tactile_csv_ << line;
  // The strongest press by its force; where the pad reads no depth (a dead LED), by its area.
  const double press = m.depth_valid ? m.normal_force_estimate_N : m.contact_area_mm2;
  if (press > strongest_press_[f]) {
    strongest_press_[f] = press;
    strongest_tactile_[f] = {m.width_px, m.height_px, m.rgb};
  }
}

void EpisodeDump::onCameraFrame(const CameraFrameMsg& m, TimeUs delivered_us) {
  const int index = camera_frames_++;
  const std::string s = stamp(index, m.capture_us, widths_);
  const int w = m.intrinsics.width_px, h = m.intrinsics.height_px;
  const std::string rgb_file = "camera/rgb_" + s + ".png", depth_file = "camera/depth_" + s + ".png";
  png_.writeRgb8(dir_ + "/" + rgb_file, w, h, m.rgb);
  png_.writeGrey16(dir_ + "/" + depth_file, w, h, m.depth_mm);
  // The frame's calibration as the controller got it: the pose X_WC of the optical frame (x right,
  // y down, z forward) in the world, its rotation as a unit quaternion with qw >= 0 (one of the two
  // that name it, always the same one).
  Eigen::Quaterniond q(m.X_WC.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = m.X_WC.translation();
  const CameraIntrinsics& k = m.intrinsics;
  char line[512];
  std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%s,%s,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                index, toSeconds(m.capture_us), toSeconds(delivered_us), rgb_file.c_str(), depth_file.c_str(), w, h,
                k.fx, k.fy, k.cx, k.cy, p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z());
  camera_csv_ << line;
  sheet_frames_.offer({m.capture_us, {w, h, m.rgb}, m.depth_mm});
}

EpisodeDump::~EpisodeDump() {
  if (finished_) return;
  if (receivedNothing()) removeWhatItMade();
  else keepAsPartial();
}

std::string EpisodeDump::csvPath(int i, const char* suffix) const { return dir_ + "/" + kCsvNames[i] + suffix; }

void EpisodeDump::removeWhatItMade() noexcept {
  std::error_code ignored;  // best effort: this runs while the run's own error is on its way
  for (std::ofstream* csv : {&ft_csv_, &tactile_csv_, &camera_csv_}) csv->close();
  for (int i = 0; i < 3; ++i) {
    const std::string path = csvPath(i, ".csv.writing");
    if (std::filesystem::is_regular_file(path, ignored)) std::filesystem::remove(path, ignored);  // not a folder in its way
  }
  for (const std::string& folder : made_folders_)
    if (std::filesystem::is_empty(folder, ignored)) std::filesystem::remove(folder, ignored);
}

void EpisodeDump::keepAsPartial() noexcept {
  std::error_code ignored;
  for (std::ofstream* csv : {&ft_csv_, &tactile_csv_, &camera_csv_}) csv->close();
  for (int i = 0; i < 3; ++i)
    if (std::filesystem::is_regular_file(csvPath(i, ".csv.writing"), ignored))
      std::filesystem::rename(csvPath(i, ".csv.writing"), csvPath(i, ".csv.partial"), ignored);
}

std::string EpisodeDump::finish(Ending ending) {
  png_.finish();
  // Interrupted, the episode's files take names of their own: a whole earlier dump's CSVs and
  // sheet stay, and nothing reads a stopped episode's as a whole one's.
  const char* as = ending == Ending::kInterrupted ? ".interrupted" : "";
  // A full disk fails the streams' writes silently: say so rather than leave cut-short CSVs unnoticed.
  std::ofstream* csvs[] = {&ft_csv_, &tactile_csv_, &camera_csv_};
  for (int i = 0; i < 3; ++i) {
    csvs[i]->close();
    if (!*csvs[i])
      throw InputError(csvPath(i, ".csv"), "",
                       std::string("cannot write the dump file (") + std::strerror(errno) + "; is the disk full?)");
  }
  for (int i = 0; i < 3; ++i) std::filesystem::rename(csvPath(i, ".csv.writing"), csvPath(i, (std::string(as) + ".csv").c_str()));
  finished_ = true;
  // Six RGB frames evenly spaced from the first to the last, and the depth frame at half the
  // episode (as far as it was filmed) as a viewable image.
  std::vector<sensors::RgbImage> tiles;
  if (!sheet_frames_.empty()) {
    for (const SheetFrame* f : sheet_frames_.evenlySpaced(kSheetFrames)) tiles.push_back(f->rgb);
    const double middle_us = 0.5 * static_cast<double>(sheet_frames_.firstUs() + sheet_frames_.newestUs());
    const SheetFrame& d = *sheet_frames_.nearest(middle_us);
    const sensors::RgbImage preview =
        sensors::depthToRgb(d.rgb.width_px, d.rgb.height_px, d.depth_mm, sensors::depthPreviewRange(d.depth_mm));
    tiles.push_back(preview);
    sensors::writePngRgb8(dir_ + "/depth_preview" + as + ".png", preview.width_px, preview.height_px, preview.rgb);
  }
  for (const auto& t : strongest_tactile_)
    if (!t.rgb.empty()) tiles.push_back(t);
  const std::string path = dir_ + "/contact_sheet" + as + ".png";
  // Four tiles a row, each 240 px high and at most 480 wide: the D435i's 848 x 480 and the pads'
  // 4:3 fit whole; an unusual resolution (4096 x 16) is scaled to the width instead of widening
  // the sheet.
  if (tiles.empty()) return "";
  sensors::writeContactSheet(path, tiles, 240, 4, 4, 480);
  return path;
}

}  // namespace twin
