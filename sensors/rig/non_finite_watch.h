#pragma once
// A message sink in front of another that notes the first sensor message with a value that is not
// finite (core/message_checks.h) and passes every message on. A sensor model that makes a NaN
// itself would otherwise reach the controller or the dump quietly; the run reports it as a
// simulation failure naming the sensor and the field (the closed loop through its inbox,
// apps/trial/inbox_sink.h; the scripted grasp's --dump directly).
#include <string>

#include "sensors/rig/sensor_rig.h"

namespace twin {

class NonFiniteWatch : public MessageSink {
 public:
  /// `next`: the sink every message is passed on to, or nullptr.
  explicit NonFiniteWatch(MessageSink* next) : next_(next) {}
  void onWrench(const WrenchMsg& m, TimeUs delivered_us) override;
  void onTactile(const TactileMsg& m, TimeUs delivered_us) override;
  void onCameraFrame(const CameraFrameMsg& m, TimeUs delivered_us) override;
  /// The first message delivered with a value that is not finite, said ("the wrist F/T delivered a
  /// non-finite force_S_N at t = 1.2 s"); "" while none was.
  const std::string& nonFinite() const { return non_finite_; }

 private:
  void note(const char* sensor, const std::string& field, TimeUs delivered_us);
  MessageSink* next_;
  std::string non_finite_;
};

}  // namespace twin
