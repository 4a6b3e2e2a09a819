#pragma once
// What the closed loop's controller is handed at its next update: the messages the sensor rig
// delivered since the last one (forwarded to a dump as they arrive), each checked for values that
// are not finite (core/message_checks.h), which end the trial before the controller reads them.
#include <string>

#include "core/control_interface.h"
#include "sensors/rig/non_finite_watch.h"
#include "sensors/rig/sensor_rig.h"

namespace twin {

class InboxSink : public MessageSink {
 public:
  /// `forward`: a dump to pass every message on to, or nullptr.
  explicit InboxSink(MessageSink* forward) : forward_(forward) {}
  void onWrench(const WrenchMsg& m, TimeUs delivered_us) override;
  void onTactile(const TactileMsg& m, TimeUs delivered_us) override;
  void onCameraFrame(const CameraFrameMsg& m, TimeUs delivered_us) override;
  /// Empties the inbox after the controller's update (the joint state stays until replaced).
  void clear();
  SensorInbox inbox;
  /// The first message delivered with a value that is not finite, said ("the wrist F/T delivered a
  /// non-finite force_S_N at t = 1.2 s"); "" while none was.
  const std::string& nonFinite() const { return watch_.nonFinite(); }

 private:
  MessageSink* forward_;
  NonFiniteWatch watch_{nullptr};  // checks each message; the inbox and the dump get it here
};

}  // namespace twin
