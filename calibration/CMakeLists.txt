# twin_calibration: trial-log readers, Ceres fits (stiffness, damping, rupture, hyperelastic),
# leave-one-out evaluation, model/overlay files, PNG report. See docs/calibration.md.
if(NOT Ceres_FOUND)
  message(FATAL_ERROR
    "calibration/ needs Ceres Solver (libceres-dev), which CMake could not find. "
    "Run scripts/setup_debian.sh (it installs libceres-dev and libpng-dev), then re-run cmake.")
endif()
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

file(GLOB TWIN_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(twin_calibration ${TWIN_CALIBRATION_SOURCES})
target_include_directories(twin_calibration PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(twin_calibration
  PUBLIC twin_core Ceres::ceres
  PRIVATE PkgConfig::PNG twin_warnings)
target_compile_definitions(twin_calibration PRIVATE TWIN_DEFAULT_DATA_DIR="${TWIN_DEFAULT_DATA_DIR}")

# twin_calibration_sim: the calibrated parameters back in the Bullet twin (a simulated squeeze of the
# fitted object, the replay of real trials against it, and twin-produced trials for the recovery
# test). Kept out of twin_calibration so that the Ceres fits never depend on the simulator.
file(GLOB TWIN_CALIBRATION_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/twin/*.cpp)
add_library(twin_calibration_sim ${TWIN_CALIBRATION_SIM_SOURCES})
target_include_directories(twin_calibration_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(twin_calibration_sim PUBLIC twin_calibration twin_sim PRIVATE twin_warnings)
