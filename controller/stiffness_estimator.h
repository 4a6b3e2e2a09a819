#pragma once
// Online squeeze stiffness of the grasped object: k in f = k * closure, closure = (width at first
// contact) - (width now), fitted by recursive least squares through the origin with exponential
// forgetting, started from the prior's expected stiffness with the weight of prior_closure_m of
// evidence. The prior is nominal; this is how the controller copes with an object that is
// stiffer or softer than its category's nominal value.
#include <algorithm>

namespace twin {

class StiffnessEstimator {
 public:
  /// k_prior_N_m: expected stiffness; prior_closure_m: how much closure the prior is worth.
  /// The prior is worth 2 mm of closure: the first contact samples carry the touch force at almost
  /// no closure, and with 0.5 mm the estimate (and the f_d built on it) spiked 14x in 15 ms.
  void reset(double k_prior_N_m, double prior_closure_m = 0.002, double forgetting = 0.999);
  /// The width (m) at which both pads first touched.
  void setContactWidth(double width_m) { w0_ = width_m; has_contact_ = true; }
  bool hasContact() const { return has_contact_; }
  double contactWidth() const { return w0_; }
  /// One sample of (gripper width m, tactile normal force N).
  void update(double width_m, double force_N);
  double stiffness() const { return sxx_ > 0 ? sxf_ / sxx_ : k_prior_; }
  double closure(double width_m) const { return has_contact_ ? std::max(0.0, w0_ - width_m) : 0.0; }

 private:
  double k_prior_ = 1000, forgetting_ = 0.999, prior_xx_ = 0;
  double sxx_ = 0, sxf_ = 0, w0_ = 0;
  bool has_contact_ = false;
};

}  // namespace twin
