#pragma once
// Sensor messages with a value that is not finite. Physics that turns NaN is caught at its own
// step, before any capture of it is delivered (sim/ground_truth_observer.h); a sensor model that
// makes a NaN or an infinity itself (a bug, or a degenerate input it does not handle) would reach
// the controller quietly (a NaN force rate turns the slip detector's score to 0, max(0, NaN) a
// payload to 0). The closed loop checks each message as it is delivered and ends the trial as a
// simulation failure naming the sensor and the field.
#include <string>

#include "core/messages.h"

namespace twin {

/// The first field of `m` that is not finite ("force_S_N", "markers"...), or "" when all are.
std::string nonFiniteField(const WrenchMsg& m);
std::string nonFiniteField(const TactileMsg& m);

}  // namespace twin
