#pragma once
// Image dumps of an episode, as delivered to the controller: the camera's RGB (8-bit PNG) and
// depth (16-bit PNG, millimetres), both tactile images (PNG), the F/T stream and the tactile
// pipeline's derived signals (CSV), each named by frame index and capture time; the camera's
// calibration per frame (camera.csv: intrinsics and pose, what back-projecting a depth image
// needs); and at the end one contact sheet (PNG) of the episode. The PNGs are compressed on a worker thread
// (sensors/background_png_writer.h), so the dump costs the simulation thread little more than a copy.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "sensors/background_png_writer.h"
#include "sensors/png_writer.h"
#include "sensors/rig/evenly_spaced_frames.h"
#include "sensors/rig/sensor_rig.h"

namespace twin {

/// How wide the images' names stamp the frame index and the capture time, so that names sort in
/// time order: rgb_0113_t003.7620s.png is 4 index digits and 3 whole-second digits, the least.
struct DumpStampWidths {
  int index_digits = 4;
  int second_digits = 3;
};
/// The widths an episode of at most max_episode_s needs when its fastest image stream captures
/// every shortest_period_us: 4 and 3 up to 9,999 frames and 999 s, one more digit for each tenfold.
DumpStampWidths dumpStampWidthsFor(double max_episode_s, TimeUs shortest_period_us);

class EpisodeDump : public MessageSink {
 public:
  /// Makes `dir` with its camera/ and tactile/ folders and the CSVs' headers. The contact sheet's
  /// frames are spaced over the episode as it turns out, whatever its length (evenly_spaced_frames.h).
  explicit EpisodeDump(const std::string& dir, const DumpStampWidths& widths = {});
  /// A dump not finished (its run failed) that received nothing removes what it made: the
  /// header-only CSVs and the camera/ and tactile/ folders it created, if still empty. One that
  /// received measurements keeps them, the CSVs as NAME.csv.partial (replacing an earlier failed
  /// run's; until then they are written as NAME.csv.writing, so that a run that fails before its
  /// first measurement leaves those untouched).
  ~EpisodeDump() override;
  EpisodeDump(const EpisodeDump&) = delete;
  EpisodeDump& operator=(const EpisodeDump&) = delete;
  void onWrench(const WrenchMsg& msg, TimeUs delivered_us) override;
  void onTactile(const TactileMsg& msg, TimeUs delivered_us) override;
  void onCameraFrame(const CameraFrameMsg& msg, TimeUs delivered_us) override;
  /// How the episode ended: run to its end, or stopped by Ctrl-C (or SIGTERM).
  enum class Ending { kComplete, kInterrupted };
  /// Waits for every image to be written (throws the first write error), puts the CSVs in place
  /// (written as NAME.csv.writing until then, so a run that fails first leaves an earlier dump's
  /// CSVs whole), writes the depth preview and the contact sheet; an interrupted episode's CSVs,
  /// preview and sheet are NAME.interrupted.csv / .png, leaving a whole earlier dump's in place.
  /// Returns the sheet's path, or "" when there was nothing to put on it (an episode ended before
  /// its first frame), and then writes none.
  std::string finish(Ending ending = Ending::kComplete);
  int cameraFrames() const { return camera_frames_; }
  int wrenchSamples() const { return wrench_samples_; }
  int tactileFrames() const { return tactile_frames_[0] + tactile_frames_[1]; }
  bool receivedNothing() const { return wrench_samples_ == 0 && camera_frames_ == 0 && tactileFrames() == 0; }
  /// finish() put the CSVs in place under their names (the contact sheet may still have failed).
  bool finished() const { return finished_; }

 private:
  void openCsvs();
  /// The header-only CSVs, and the camera/ and tactile/ folders this dump created if still empty.
  void removeWhatItMade() noexcept;
  /// The CSVs of a failed run that received measurements, under their .partial names.
  void keepAsPartial() noexcept;
  /// dir/ft|tactile|camera + suffix, for CSV i in that order.
  std::string csvPath(int i, const char* suffix) const;
  /// A camera frame kept for the contact sheet and the depth preview.
  struct SheetFrame {
    TimeUs capture_us;
    sensors::RgbImage rgb;
    std::vector<std::uint16_t> depth_mm;  ///< same size as rgb
  };
  std::string dir_;
  DumpStampWidths widths_;
  std::vector<std::string> made_folders_;  // camera/ and tactile/ where this dump created them
  bool finished_ = false;
  sensors::BackgroundPngWriter png_;
  std::ofstream ft_csv_, tactile_csv_, camera_csv_;
  int camera_frames_ = 0;
  int wrench_samples_ = 0;
  int tactile_frames_[2] = {0, 0};
  // 24 kept (at most 25 frames, 38 MB at 640 x 480): the depth preview lands within a 24th of the
  // episode of its middle (the default run: frame 112 of 226, 3.73 s of 7.46).
  EvenlySpacedFrames<SheetFrame> sheet_frames_{24};
  sensors::RgbImage strongest_tactile_[2];
  double strongest_press_[2] = {-1, -1};  // force (N), or area (mm^2) for a pad without depth
};

}  // namespace twin
