// Frame cost of the emulated RGB-D camera: render + readback + D435i sensor model per frame, for a
// scene like the twin's (an arm of cylinders, a deforming soft sphere re-uploaded every frame, a
// table; about 40k triangles), at each requested LP_NUM_THREADS (llvmpipe's rasteriser threads).
// Each thread count runs in a forked child, because llvmpipe reads LP_NUM_THREADS once at start-up.
//
//   twin_bench_camera [--frames N] [--threads 1,2] [--width 640 --height 480] [--overlap-ms 12]
//                     [--no-trim-fix] [--no-cull] [--png out_prefix]
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sensors/bench/bench_args.h"
#include "sensors/depth_preview.h"
#include "sensors/png_writer.h"
#include "sensors/rgbd_camera.h"

using namespace twin;
using namespace twin::sensors;

namespace {

double cpuMs(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A capped cylinder along +z of its frame, from z = 0 to z = length, with smooth side normals.
bool cull = true;  // --no-cull turns back-face culling off

RenderMesh cylinder(std::uint64_t id, double radius, double length, int segments, int rings) {
  RenderMesh m;
  m.id = id;
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.positions_M.emplace_back(radius * std::cos(a), radius * std::sin(a), length * r / rings);
      m.normals_M.emplace_back(std::cos(a), std::sin(a), 0);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = r * segments + s, b = r * segments + (s + 1) % segments;
      const std::uint32_t c = a + segments, d = b + segments;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  for (int cap = 0; cap < 2; ++cap) {
    const std::uint32_t centre = static_cast<std::uint32_t>(m.positions_M.size());
    const float z = cap ? static_cast<float>(length) : 0.f, nz = cap ? 1.f : -1.f;
    m.positions_M.emplace_back(0.f, 0.f, z);
    m.normals_M.emplace_back(0.f, 0.f, nz);
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.positions_M.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
      m.normals_M.emplace_back(0.f, 0.f, nz);
    }
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t p = centre + 1 + s, q = centre + 1 + (s + 1) % segments;
      // Counter-clockwise seen from outside: +z out of the top cap, -z out of the bottom one.
      if (cap) m.indices.insert(m.indices.end(), {centre, p, q});
      else m.indices.insert(m.indices.end(), {centre, q, p});
    }
  }
  m.albedo = Eigen::Vector3f(0.6f, 0.62f, 0.65f);
  m.cull_back_faces = cull;
  m.specular = 0.3f;
  return m;
}

struct SphereGrid {
  int stacks, slices;
};

RenderMesh sphere(std::uint64_t id, const SphereGrid& g) {
  RenderMesh m;
  m.id = id;
  m.dynamic = true;
  for (int i = 0; i <= g.stacks; ++i)
    for (int j = 0; j <= g.slices; ++j) m.positions_M.emplace_back(0.f, 0.f, 0.f);
  for (int i = 0; i < g.stacks; ++i)
    for (int j = 0; j < g.slices; ++j) {
      const std::uint32_t a = i * (g.slices + 1) + j, b = a + 1, c = a + g.slices + 1, d = c + 1;
      if (i > 0) m.indices.insert(m.indices.end(), {a, c, b});
      if (i < g.stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  m.albedo = Eigen::Vector3f(0.8f, 0.35f, 0.2f);
  m.cull_back_faces = cull;
  m.specular = 0.15f;
  return m;
}

// A squashing, wobbling soft ball: what a Bullet soft body's surface does between frames.
void deform(RenderMesh& m, const SphereGrid& g, double t_s) {
  const double R = 0.04;
  std::size_t k = 0;
  for (int i = 0; i <= g.stacks; ++i) {
    const double th = M_PI * i / g.stacks;
    for (int j = 0; j <= g.slices; ++j, ++k) {
      const double ph = 2 * M_PI * j / g.slices;
      const double r = R * (1 + 0.06 * std::sin(3 * th + 7 * t_s) * std::cos(2 * ph));
      m.positions_M[k] = Eigen::Vector3f(static_cast<float>(r * std::sin(th) * std::cos(ph)),
                                         static_cast<float>(r * std::sin(th) * std::sin(ph)),
                                         static_cast<float>(r * std::cos(th) * (1 - 0.1 * std::sin(5 * t_s))));
    }
  }
  computeVertexNormals(m.positions_M, m.indices, m.normals_M);
}

RenderScene makeScene(const SphereGrid& g) {
  RenderScene s;
  // Table top: a 1.2 x 0.8 m slab at z = 0.
  RenderMesh table;
  table.id = 1;
  const float hx = 0.6f, hy = 0.4f, hz = 0.02f;
  for (int i = 0; i < 8; ++i)
    table.positions_M.emplace_back((i & 1) ? hx : -hx, (i & 2) ? hy : -hy, (i & 4) ? 0.f : -2 * hz);
  table.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  table.albedo = Eigen::Vector3f(0.55f, 0.42f, 0.3f);
  s.meshes.push_back(table);
  // Arm: base, shoulder, upper arm, forearm, three wrists; ~33k triangles.
  struct Link { double r, len; Eigen::Vector3d p; Eigen::Vector3d axis; };
  const Link links[] = {{0.075, 0.09, {-0.35, 0, 0}, {0, 0, 1}},       {0.06, 0.14, {-0.35, -0.07, 0.16}, {0, 1, 0}},
                        {0.055, 0.42, {-0.35, 0, 0.16}, {0.5, 0, 0.86}}, {0.045, 0.39, {-0.14, 0, 0.52}, {0.9, 0, -0.3}},
                        {0.04, 0.1, {0.23, 0, 0.4}, {0, 1, 0}},        {0.04, 0.1, {0.23, 0.05, 0.4}, {0, 0, -1}},
                        {0.038, 0.08, {0.23, 0.05, 0.3}, {0, 1, 0}}};
  std::uint64_t id = 10;
  for (const Link& l : links) {
    RenderMesh c = cylinder(id++, l.r, l.len, 64, 36);
    c.X_WM = Eigen::Isometry3d::Identity();
    c.X_WM.translation() = l.p;
    c.X_WM.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), l.axis.normalized()).toRotationMatrix();
    s.meshes.push_back(std::move(c));
  }
  RenderMesh ball = sphere(100, g);
  ball.X_WM.translation() = Eigen::Vector3d(0.23, 0.05, 0.045);
  s.meshes.push_back(std::move(ball));
  Light key;
  key.vector_W = Eigen::Vector3d(-0.3, 0.4, -1.0);
  key.intensity = 0.9f;
  Light fill;
  fill.vector_W = Eigen::Vector3d(0.6, -0.5, -0.4);
  fill.intensity = 0.35f;
  Light lamp;
  lamp.kind = Light::Kind::Point;
  lamp.vector_W = Eigen::Vector3d(0.3, -0.3, 0.9);
  lamp.intensity = 0.4f;
  s.lights = {key, fill, lamp};
  return s;
}

struct Stats {
  double median = 0, p90 = 0;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Stats s;
  if (v.empty()) return s;
  s.median = v[v.size() / 2];
  s.p90 = v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(0.9 * v.size())) - 1)];
  return s;
}

void busyWaitMs(double ms) {
  const double end = nowMs() + ms;
  volatile double x = 0;
  while (nowMs() < end) x = x + 1;
}

int runOne(int frames, int width, int height, double overlap_ms, bool trim_fix, const std::string& png_prefix) {
  CameraSettings settings;
  settings.intrinsics = d435iIntrinsics(width, height);
  settings.X_WC = lookAt(Eigen::Vector3d(0.45, -0.75, 0.6), Eigen::Vector3d(0.0, 0.0, 0.2));
  EglContextOptions opt;
  opt.malloc_trim_fix = trim_fix;
  const double t_start = nowMs();
  RgbdCamera cam(settings, EglContext::create(opt));
  const SphereGrid grid{50, 50};
  RenderScene scene = makeScene(grid);
  RenderMesh& ball = scene.meshes.back();
  Rng rng(7);
  CameraFrameMsg msg;
  deform(ball, grid, 0);
  cam.capture(scene, 0, rng, msg);
  const double first_frame_ms = nowMs() - t_start;
  std::size_t tris = 0;
  for (const auto& m : scene.meshes) tris += m.indices.size() / 3;

  std::vector<double> sync_total, sync_submit, sync_read, sync_model, deform_ms;
  std::vector<double> ov_thread, ov_finish, ov_cpu_thread, sync_cpu_thread, sync_cpu_proc;
  const int warmup = 10;
  for (int f = 0; f < warmup + frames; ++f) {
    const double t_s = f / 30.0;
    const double a = nowMs();
    deform(ball, grid, t_s);
    const double b = nowMs();
    const double ct0 = cpuMs(CLOCK_THREAD_CPUTIME_ID), cp0 = cpuMs(CLOCK_PROCESS_CPUTIME_ID);
    cam.capture(scene, fromSeconds(t_s), rng, msg);
    const double c = nowMs();
    sync_cpu_thread.push_back(cpuMs(CLOCK_THREAD_CPUTIME_ID) - ct0);
    sync_cpu_proc.push_back(cpuMs(CLOCK_PROCESS_CPUTIME_ID) - cp0);
    if (f >= warmup) {
      deform_ms.push_back(b - a);
      sync_total.push_back(c - b);
      sync_submit.push_back(cam.lastTimings().submit_ms);
      sync_read.push_back(cam.lastTimings().readback_ms);
      sync_model.push_back(cam.lastTimings().model_ms);
    }
  }
  for (int f = 0; f < warmup + frames; ++f) {
    const double t_s = f / 30.0;
    deform(ball, grid, t_s);
    const double a = nowMs(), ca = cpuMs(CLOCK_THREAD_CPUTIME_ID);
    cam.beginCapture(scene, fromSeconds(t_s));
    const double b = nowMs(), cb = cpuMs(CLOCK_THREAD_CPUTIME_ID);
    busyWaitMs(overlap_ms);  // stands in for physics stepped during the camera's latency
    const double c = nowMs(), cc = cpuMs(CLOCK_THREAD_CPUTIME_ID);
    cam.finishCapture(rng, msg);
    const double d = nowMs(), cd = cpuMs(CLOCK_THREAD_CPUTIME_ID);
    if (f >= warmup) {
      ov_cpu_thread.push_back((cb - ca) + (cd - cc));
      ov_thread.push_back((b - a) + (d - c));
      ov_finish.push_back(d - c);
    }
  }
  if (!png_prefix.empty()) {
    writePngRgb8(png_prefix + "_rgb.png", width, height, msg.rgb);
    writePngGrey16(png_prefix + "_depth.png", width, height, msg.depth_mm);
    RgbImage rgb{width, height, msg.rgb};
    writeContactSheet(png_prefix + "_sheet.png", {rgb, depthToRgb(width, height, msg.depth_mm, depthPreviewRange(msg.depth_mm))}, 240, 0, 4, 480);
  }
  const char* lp = std::getenv("LP_NUM_THREADS");
  const Stats t = stats(sync_total), s = stats(sync_submit), r = stats(sync_read), m = stats(sync_model);
  const Stats ctt = stats(sync_cpu_thread), cpp = stats(sync_cpu_proc);
  const Stats o = stats(ov_thread), of = stats(ov_finish), dm = stats(deform_ms), oc = stats(ov_cpu_thread);
  std::printf("LP_NUM_THREADS=%s  renderer=\"%s\"  platform=%s  %dx%d  %zu triangles  trim_fix=%s  first frame %.0f ms\n",
              lp ? lp : "(unset)", cam.rendererName().c_str(), cam.renderer().context().platform().c_str(), width, height,
              tris, trim_fix ? "on" : "off", first_frame_ms);
  std::printf("  synchronous capture   median %6.2f ms  p90 %6.2f ms   (submit %.2f, wait+readback %.2f, sensor model %.2f; medians)\n",
              t.median, t.p90, s.median, r.median, m.median);
  std::printf("  CPU time per synchronous frame: calling thread %.2f ms, whole process (all llvmpipe threads) %.2f ms; medians\n",
              ctt.median, cpp.median);
  std::printf("  overlapped (%.0f ms of other work between begin and finish): calling thread median %6.2f ms  p90 %6.2f ms"
              "  (finish alone %.2f; calling-thread CPU %.2f)\n",
              overlap_ms, o.median, o.p90, of.median, oc.median);
  std::printf("  (not counted: soft-sphere deformation + normals on the CPU, median %.2f ms)\n", dm.median);
  std::fflush(stdout);
  return 0;
}

constexpr const char* kUsage =
    "usage: twin_bench_camera [--frames N] [--threads 1,2] [--width W --height H] [--overlap-ms MS]\n"
    "                         [--no-trim-fix] [--no-cull] [--png PREFIX]\n"
    "  --frames N       timed frames per run, a whole number in 1 .. 1000000 (default 200)\n"
    "  --threads LIST   comma-separated LP_NUM_THREADS values, whole numbers in 0 .. 1024 (0: llvmpipe\n"
    "                   rasterises on the calling thread); one run each (default 1,2)\n"
    "  --width W        image width, a whole number in 16 .. 8192 (default 640)\n"
    "  --height H       image height, a whole number in 16 .. 8192 (default 480)\n"
    "  --overlap-ms MS  other work between begin and finish of an overlapped capture, ms >= 0 (default 12)\n"
    "  --no-trim-fix    turn off the malloc-trim fix\n"
    "  --no-cull        turn off back-face culling\n"
    "  --png PREFIX     write the last frame of each run as PREFIX_lpN_{rgb,depth,sheet}.png\n"
    "  -h, --help       this help\n";

[[noreturn]] void usageError(const std::string& message) {
  std::fprintf(stderr, "twin_bench_camera: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
}


}  // namespace

int main(int argc, char** argv) {
  int frames = 200, width = 640, height = 480;
  double overlap_ms = 12;
  bool trim_fix = true;
  std::string png;
  std::vector<std::string> threads = {"1", "2"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usageError(a + " needs a value");
      return argv[++i];
    };
    // A whole number in [lo, hi] or a usage error that says so (no silent truncation of 2.5).
    auto whole = [&](long lo, long hi) {
      const std::string v = next();
      long x = 0;
      if (!twin::bench::parseWholeNumber(v, lo, hi, x))
        usageError(a + ": expected a whole number in " + std::to_string(lo) + " .. " + std::to_string(hi) + ", got '" + v + "'");
      return static_cast<int>(x);
    };
    if (a == "--frames") frames = whole(1, 1000000);
    else if (a == "--width") width = whole(16, 8192);
    else if (a == "--height") height = whole(16, 8192);
    else if (a == "--overlap-ms") {
      const std::string v = next();
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(x) || !(x >= 0))
        usageError("--overlap-ms: expected a number of milliseconds >= 0, got '" + v + "'");
      overlap_ms = x;
    } else if (a == "--threads") {
      // LP_NUM_THREADS values, each passed on in plain decimal (llvmpipe reads the variable with
      // strtol base 0, so "010" would be 8 threads labelled as 010).
      const std::string v = next();
      threads.clear();
      std::size_t start = 0;
      while (true) {
        const std::size_t comma = v.find(',', start);
        const std::string item = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        long n = 0;
        if (!twin::bench::parseWholeNumber(item, 0, 1024, n) || item[0] == '-' || item[0] == '+')
          usageError("--threads: expected a comma-separated list of whole numbers in 0 .. 1024 (LP_NUM_THREADS "
                     "values, e.g. 1,2), got '" + v + "'");
        threads.push_back(std::to_string(n));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a == "--no-trim-fix") trim_fix = false;
    else if (a == "--no-cull") cull = false;
    else if (a == "--png") png = next();
    else usageError("unknown argument '" + a + "'");
  }
  int rc = 0;
  for (const std::string& item : threads) {
    const pid_t pid = fork();
    if (pid == 0) {
      setenv("LP_NUM_THREADS", item.c_str(), 1);
      try {
        _exit(runOne(frames, width, height, overlap_ms, trim_fix, png.empty() ? "" : png + "_lp" + item));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench failed: %s\n", e.what());
        _exit(1);
      }
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) rc = 1;
  }
  return rc;
}
