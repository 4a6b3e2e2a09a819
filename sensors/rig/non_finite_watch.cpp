#include "sensors/rig/non_finite_watch.h"

#include "core/error.h"
#include "core/message_checks.h"

namespace twin {

void NonFiniteWatch::onWrench(const WrenchMsg& m, TimeUs delivered_us) {
  note("the wrist F/T", nonFiniteField(m), delivered_us);
  if (next_) next_->onWrench(m, delivered_us);
}

void NonFiniteWatch::onTactile(const TactileMsg& m, TimeUs delivered_us) {
  note(m.finger == 0 ? "the left pad" : "the right pad", nonFiniteField(m), delivered_us);
  if (next_) next_->onTactile(m, delivered_us);
}

// A camera frame's images are integers; its calibration is the scenario's, checked when loaded.
void NonFiniteWatch::onCameraFrame(const CameraFrameMsg& m, TimeUs delivered_us) {
  if (next_) next_->onCameraFrame(m, delivered_us);
}

void NonFiniteWatch::note(const char* sensor, const std::string& field, TimeUs delivered_us) {
  if (field.empty() || !non_finite_.empty()) return;
  non_finite_ = std::string(sensor) + " delivered a non-finite " + field + " at t = " +
                numberForMessage(toSeconds(delivered_us)) + " s";
}

}  // namespace twin
