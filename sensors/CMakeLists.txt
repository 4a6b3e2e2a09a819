# twin_sensors: emulated sensors (RGB-D camera via headless EGL, tactile, F/T, delay lines).
# Only the top-level sensors/*.cpp are library sources: subfolders (bench/) hold executables.
file(GLOB TWIN_SENSORS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLESV2 REQUIRED IMPORTED_TARGET glesv2)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# The elastic gel's convolutions (elastic_gel.h).
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

add_library(twin_sensors ${TWIN_SENSORS_SOURCES})
# The tactile pads' per-pixel loops (2 x 76,800 pixels at 30 Hz) and the camera's depth rows
# (640 x 480) are written for the vectoriser, which GCC runs fully only at -O3, for loops with a
# square root only without errno (nothing here reads errno), and for selects on float comparisons
# only without trapping math (no value changes: floating-point exceptions are not trapped here).
# No fused multiply-adds, which would change values between CPUs (vector_clones.h). The rest of
# the project stays at the build type's level.
set(TWIN_SENSORS_VECTOR_SOURCES contact_cells.cpp image_noise.cpp tactile_block_mask.cpp tactile_features.cpp
  tactile_feature_rows.cpp tactile_heightmap.cpp tactile_rasterizer.cpp tactile_render.cpp gelsight_model.cpp
  gelsight_markers.cpp d435i_rows.cpp winkler_gel.cpp field_load_share.cpp)
set_source_files_properties(${TWIN_SENSORS_VECTOR_SOURCES}
  PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3;-fno-math-errno;-fno-trapping-math;-ffp-contract=off>")
# vector_clones.h's x86-64-v4 clones have FMA instructions: only -ffp-contract=off keeps them from
# fusing, and so their values equal the other clones'. A source that includes it must be above.
foreach(src ${TWIN_SENSORS_SOURCES})
  file(READ ${src} text)
  get_filename_component(name ${src} NAME)
  string(FIND "${text}" "sensors/vector_clones.h" at)
  if(NOT at EQUAL -1 AND NOT name IN_LIST TWIN_SENSORS_VECTOR_SOURCES)
    message(FATAL_ERROR "sensors/${name} includes vector_clones.h but is not in TWIN_SENSORS_VECTOR_SOURCES "
                        "(sensors/CMakeLists.txt): it must be built with -ffp-contract=off")
  endif()
endforeach()
target_include_directories(twin_sensors PUBLIC ${CMAKE_SOURCE_DIR})
# Only twin_core: the camera takes its scene as plain data (RenderScene) and no sensor source here
# includes sim/ yet; add twin_sim (DESIGN.md allows a read-only view) when one does. libpng is
# public because callers (tests, tools) read the written images back with it.
target_link_libraries(twin_sensors
  PUBLIC twin_core PkgConfig::PNG
  PRIVATE PkgConfig::EGL PkgConfig::GLESV2 PkgConfig::FFTW3 Threads::Threads twin_warnings)

# Frame-cost benchmark of the RGB-D camera (see docs/sensors.md).
add_executable(twin_bench_camera bench/bench_camera.cpp)
target_link_libraries(twin_bench_camera PRIVATE twin_sensors twin_warnings)

# The GL driver's per-pixel floor for the camera's targets: constant shader, full frame, readback.
add_executable(twin_bench_gl_floor bench/bench_gl_floor.cpp)
target_link_libraries(twin_bench_gl_floor PRIVATE twin_sensors twin_warnings)

# Frame-cost benchmark of the two GelSight pads (see docs/sensors.md, "Tactile pads and F/T").
add_executable(twin_bench_tactile bench/bench_tactile.cpp)
target_link_libraries(twin_bench_tactile PRIVATE twin_sensors twin_warnings)

# The bridge from a simulated grasp scene to the sensor models (a read-only view of sim/), kept out
# of twin_sensors so the models stay testable on plain data.
file(GLOB TWIN_SENSOR_RIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rig/*.cpp)
add_library(twin_sensor_rig ${TWIN_SENSOR_RIG_SOURCES})
target_link_libraries(twin_sensor_rig PUBLIC twin_sensors twin_sim PRIVATE twin_warnings)
