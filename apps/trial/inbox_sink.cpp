#include "apps/trial/inbox_sink.h"

namespace twin {

void InboxSink::onWrench(const WrenchMsg& m, TimeUs delivered_us) {
  watch_.onWrench(m, delivered_us);
  inbox.wrenches.push_back(m);
  if (forward_) forward_->onWrench(m, delivered_us);
}

void InboxSink::onTactile(const TactileMsg& m, TimeUs delivered_us) {
  watch_.onTactile(m, delivered_us);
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

}  // namespace twin
