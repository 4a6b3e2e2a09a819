#pragma once
// `twin bench --camera`: what one camera frame costs on the scene the twin actually renders (the
// scenario's robot, table and deforming object, seen from the scenario's camera pose), as opposed
// to twin_bench_camera's fixed synthetic scene.
#include <string>

namespace twin {
/// Runs the scenario's scripted grasp once and, at every camera period, renders the frame
/// synchronously (render + readback + D435i model), timing each capture's wall time and the
/// whole process's CPU time. Prints the medians and p90s as a markdown table. Prints a note
/// instead when the build has no sensor emulators.
void benchCameraScene(const std::string& scenario_path);
}  // namespace twin
