# Every tests/<label>/test_*.cpp is one GoogleTest executable; its folder name is its ctest label
# (unit, physics, scenario, calibration, ...), so `ctest -L physics` runs the physics regressions.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB TWIN_TEST_LABEL_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TWIN_TEST_LABEL_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(label ${dir} NAME)
  if(label STREQUAL "controller" AND NOT TARGET twin_controller)
    continue()  # -DTWIN_WITH_CONTROLLER=OFF: there is no controller to link or test
  endif()
  file(GLOB tests CONFIGURE_DEPENDS ${dir}/test_*.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE twin_sim GTest::gtest GTest::gtest_main twin_warnings)
    if(TARGET twin_sensor_rig AND label STREQUAL "sensors")
      target_link_libraries(${name} PRIVATE twin_sensor_rig)
    endif()
    if(TARGET twin_trial AND label STREQUAL "scenario")
      target_link_libraries(${name} PRIVATE twin_trial)
    endif()
    if(name STREQUAL "test_run_folders")
      target_sources(${name} PRIVATE ${CMAKE_SOURCE_DIR}/apps/run_folders.cpp)  # part of the twin executable
    endif()
    if(label STREQUAL "app")
      add_dependencies(${name} twin)  # these tests run the command line as a user would
      foreach(bench twin_bench_tactile twin_bench_camera twin_bench_gl_floor)
        if(TARGET ${bench})
          add_dependencies(${name} ${bench})  # test_bench_cli runs the benchmarks' command lines
        endif()
      endforeach()
    endif()
    if(label STREQUAL "calibration")
      target_link_libraries(${name} PRIVATE twin_calibration twin_calibration_sim)
    endif()
    if(TARGET twin_controller AND label STREQUAL "controller")
      target_link_libraries(${name} PRIVATE twin_controller)
    endif()
    target_compile_definitions(${name} PRIVATE
      TWIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TWIN_BINARY_DIR="${CMAKE_BINARY_DIR}"
      TWIN_TWIN_EXE="$<TARGET_FILE:twin>")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 900 DISCOVERY_TIMEOUT 120)
  endforeach()
endforeach()
