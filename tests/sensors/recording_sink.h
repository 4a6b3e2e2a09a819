#pragma once
// A MessageSink for the rig's tests: keeps every message with its delivery time (tactile messages
// without their image, to keep long runs small).
#include <vector>

#include "sensors/rig/sensor_rig.h"

namespace twin {

struct Recorder : MessageSink {
  struct Wrench { WrenchMsg m; TimeUs delivered; };
  struct Tactile { TactileMsg m; TimeUs delivered; };
  struct Frame { CameraFrameMsg m; TimeUs delivered; };
  std::vector<Wrench> wrenches;
  std::vector<Tactile> tactile;
  std::vector<Frame> frames;
  void onWrench(const WrenchMsg& m, TimeUs d) override { wrenches.push_back({m, d}); }
  void onTactile(const TactileMsg& m, TimeUs d) override {
    TactileMsg light = m;
    light.rgb.clear();  // keep the derived signals only
    tactile.push_back({light, d});
  }
  void onCameraFrame(const CameraFrameMsg& m, TimeUs d) override { frames.push_back({m, d}); }
};

}  // namespace twin
