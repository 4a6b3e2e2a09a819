#pragma once
// `twin bench --tactile`: what one tactile frame (both pads) costs on the contacts the twin actually
// produces (the scenario's object squeezed by the gripper), as opposed to twin_bench_tactile's
// fixed synthetic presses.
#include <string>

namespace twin {
/// Runs the scenario's scripted grasp once and, at every tactile period, builds both pads' contact
/// inputs from the scene and synthesises both pads' frames synchronously, timing each. Prints the
/// medians and p90s, apart for frames with and without contact, as a markdown table. Prints a
/// note instead when the build has no sensor emulators.
void benchTactileScene(const std::string& scenario_path);
}  // namespace twin
