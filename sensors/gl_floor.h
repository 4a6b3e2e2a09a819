#pragma once
// The least a camera frame can cost on the current GL driver: clear, fill the whole image with a
// grid of triangles whose fragment shader writes constants, and read the targets back, with the
// first 1, 2 or 3 of the camera's targets (RGBA8 colour, R32F linear depth, RGBA8 material; see
// mesh_renderer.h). No lighting, no sensor model: what is left is the driver's per-pixel floor.
//
// Used by twin_bench_gl_floor, and by `twin bench --camera`, which measures it in the same minutes
// as the camera's frames: on a shared machine both move with the load, and their ratio says what
// the scene's shading adds over the driver's floor whatever the load was.

namespace twin::sensors {

/// Median wall time (ms) of clear + draw + readback over `frames` timed frames (after 5 untimed
/// ones that warm the JIT and the allocator), on the EGL context current on this thread.
/// targets in [1, 3]; width_px, height_px in [1, 8192]; triangles >= 2; frames >= 1.
/// Throws EglError on a GL error, or when the image's centre was not drawn (a silent no-op would
/// time nothing).
double glFloorFrameMs(int targets, int width_px, int height_px, int triangles, int frames);

}  // namespace twin::sensors
