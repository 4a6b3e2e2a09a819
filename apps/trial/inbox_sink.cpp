#include "apps/trial/inbox_sink.h"

#include "core/error.h"
#include "core/message_checks.h"

namespace twin {

void InboxSink::onWrench(const WrenchMsg& m, TimeUs delivered_us) {
  noteNonFinite("the wrist F/T", nonFiniteField(m), delivered_us);
  inbox.wrenches.push_back(m);
  if (forward_) forward_->onWrench(m, delivered_us);
}

void InboxSink::onTactile(const TactileMsg& m, TimeUs delivered_us) {
  noteNonFinite(m.finger == 0 ? "the left pad" : "the right pad", nonFiniteField(m), delivered_us);
  inbox.tactile.push_back(m);
  if (forward_) forward_->onTactile(m, delivered_us);
}

void InboxSink::onCameraFrame(const CameraFrameMsg& m, TimeUs delivered_us) {
  inbox.frames.push_back(m);
  if (forward_) forward_->onCameraFrame(m, delivered_us);
}

void InboxSink::clear() {
  inbox.wrenches.clear();
  inbox.tactile.clear();
  inbox.frames.clear();
}

void InboxSink::noteNonFinite(const char* sensor, const std::string& field, TimeUs delivered_us) {
  if (field.empty() || !non_finite_.empty()) return;
  non_finite_ = std::string(sensor) + " delivered a non-finite " + field + " at t = " +
                numberForMessage(toSeconds(delivered_us)) + " s";
}

}  // namespace twin
