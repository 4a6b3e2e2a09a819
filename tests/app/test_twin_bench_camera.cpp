// `twin bench --camera` on a short grasp, as the README's frame-cost table and the GPU check
// (scripts/gpu_camera_check.sh) read it: the heading names the renderer and the EGL platform
// (llvmpipe runs under both surfaceless and device, so a log of the GPU check must show which was
// chosen), and the frame's rows are there with finite figures. What the figures are is the
// benchmark's to measure, not this test's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "tests/app/twin_cli_fixture.h"

using namespace twin_cli_test;

namespace {
/// The first number after `row` in `text` (NaN if the row is missing).
double firstNumberAfter(const std::string& text, const std::string& row) {
  const std::size_t at = text.find(row);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + row.size()));
}
}  // namespace

TEST(TwinBenchCamera, HeadingNamesRendererAndPlatformAndRowsAreMeasured) {
  const fs::path dir = freshDir("twin_bench_camera");
  const fs::path scenario = writeShortScenario(dir);
  std::string out;
  setenv("TWIN_EGL_PLATFORM", "surfaceless", 1);  // the platform the heading must then name, on any machine
  const int rc = runTwin("bench --max-nodes 10 --skip-grasp --camera --scenario " + scenario.string(), &out);
  unsetenv("TWIN_EGL_PLATFORM");
  ASSERT_EQ(rc, 0) << out;
  const std::size_t heading = out.find("## Camera frame on the scenario's own scene (short; 640x480; ");
  ASSERT_NE(heading, std::string::npos) << out;
  const std::string line = out.substr(heading, out.find('\n', heading) - heading);
  EXPECT_NE(line.find(" on the EGL surfaceless platform"), std::string::npos) << line;
  for (const char* row :
       {"| wall time | ", "| render + readback (submit + wait) | ", "| - D435i model (depth + RGB) | "}) {
    const double ms = firstNumberAfter(out, row);
    EXPECT_TRUE(std::isfinite(ms) && ms > 0) << row << " in " << out;
  }
  fs::remove_all(dir);
}
