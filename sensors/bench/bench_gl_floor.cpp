// The least a camera frame can cost on this GL driver (sensors/gl_floor.h), for 1, 2 and 3 of the
// camera's targets: the floor against which the camera's frame cost (twin_bench_camera,
// `twin bench --camera`, which also measures the three-target floor itself) can be judged.
//
//   twin_bench_gl_floor [--frames N] [--width 640 --height 480] [--triangles 6000]
//
// Run it as LP_NUM_THREADS=1 taskset -c 1 ... for llvmpipe on one core.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sensors/bench/bench_args.h"
#include "sensors/egl_context.h"
#include "sensors/gl_floor.h"

using namespace twin::sensors;

namespace {

constexpr const char* kUsage =
    "usage: twin_bench_gl_floor [--frames N] [--width W --height H] [--triangles T]\n"
    "  --frames N     timed frames per target count, a whole number in 1 .. 1000000 (default 200)\n"
    "  --width W      image width, a whole number in 1 .. 8192 (default 640)\n"
    "  --height H     image height, a whole number in 1 .. 8192 (default 480)\n"
    "  --triangles T  triangles over the image, a whole number in 2 .. 10000000 (default 6000)\n"
    "  -h, --help     this help\n"
    "llvmpipe's rasteriser threads come from the environment: LP_NUM_THREADS=1 taskset -c 1 ...\n";

[[noreturn]] void usageError(const std::string& message) {
  std::fprintf(stderr, "twin_bench_gl_floor: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 200, width = 640, height = 480, triangles = 6000;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // A whole number in [lo, hi] or a usage error that says so.
    auto value = [&](long lo, long hi) {
      if (i + 1 >= argc) usageError(a + " needs a value");
      const std::string v = argv[++i];
      long x = 0;
      if (!twin::bench::parseWholeNumber(v, lo, hi, x))
        usageError(a + ": expected a whole number in " + std::to_string(lo) + " .. " + std::to_string(hi) + ", got '" + v + "'");
      return static_cast<int>(x);
    };
    if (a == "--frames") frames = value(1, 1000000);
    else if (a == "--width") width = value(1, 8192);
    else if (a == "--height") height = value(1, 8192);
    else if (a == "--triangles") triangles = value(2, 10000000);
    else if (a == "--threads")
      usageError("unknown argument '--threads' (this benchmark takes llvmpipe's threads from LP_NUM_THREADS in the "
                 "environment)");
    else usageError("unknown argument '" + a + "'");
  }
  try {
    auto ctx = EglContext::create();
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::printf("renderer=\"%s\"  platform=%s  LP_NUM_THREADS=%s  %dx%d  %d frames\n", ctx->glRenderer().c_str(),
                ctx->platform().c_str(), lp ? lp : "(unset)", width, height, frames);
    const char* names[3] = {"colour", "colour + linear depth", "colour + linear depth + material"};
    for (int targets = 1; targets <= 3; ++targets)
      std::printf("  constant shader, full frame, %-33s median %6.2f ms (clear + draw + readback)\n", names[targets - 1],
                  glFloorFrameMs(targets, width, height, triangles, frames));
  } catch (const EglError& e) {
    std::fprintf(stderr, "twin_bench_gl_floor: %s\n", e.what());
    return 1;
  }
  return 0;
}
