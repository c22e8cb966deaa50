add_library(hl_testing STATIC testing/testing.cpp)
target_include_directories(hl_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(hl_testing PUBLIC GTest::gtest)
# Every test program's main(): reports skipped tests to ctest as skipped.
add_library(hl_test_main STATIC testing/test_main.cpp)
target_link_libraries(hl_test_main PRIVATE hl_testing)
# hominglab-cli in-process, for the tests of its commands.
add_library(hl_testing_cli STATIC testing/cli_runner.cpp)
target_link_libraries(hl_testing_cli PUBLIC hl_testing hl_cli)
hominglab_warnings(hl_testing_cli)

add_subdirectory(house)
add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(dataset)
add_subdirectory(sim)
add_subdirectory(nav)
add_subdirectory(holistic)
add_subdirectory(homing)
add_subdirectory(features)
add_subdirectory(playback)
add_subdirectory(eval)
add_subdirectory(experiments)
add_subdirectory(readme)
add_subdirectory(cli)
if(HOMINGLAB_BUILD_GUI)
  add_subdirectory(widgets)
endif()
if(HOMINGLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HOMINGLAB_BUILD_PYTHON)
  add_subdirectory(python)
endif()


# Installation (README "Install"): the installed programs away from the source tree, the CMake
# package from a consumer project, and the Debian packages. Not in the sanitizer build: a
# consumer compiled without -fsanitize cannot link instrumented libraries.
if(NOT HOMINGLAB_SANITIZE)
  add_subdirectory(install)
endif()
