#pragma once
// `twin bench --sensors`: what the emulated sensors add to a scripted grasp's wall time.
#include <string>

namespace twin {
/// Runs the scenario's scripted grasp `repeats` times each without sensors, with every sensor
/// emulated (messages counted, not stored) and with sensors plus the image dump into a temporary
/// folder, one after the other in each repeat, and prints the median wall times and the sensors'
/// overhead (median and range of the per-repeat ratios) as a markdown table.
/// Prints a note instead when the build has no sensor emulators.
void benchSensorCost(const std::string& scenario_path, int repeats);
}  // namespace twin
