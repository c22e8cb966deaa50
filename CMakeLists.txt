cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK package config needs it (MPI::MPI_C).
project(HomingLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the Python module (a shared object) and shared
# libraries of users' own link the core's static libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HOMINGLAB_WERROR "Treat warnings as errors" OFF)
option(HOMINGLAB_BUILD_GUI "Build the Qt6/VTK workbench" ON)
option(HOMINGLAB_BUILD_PYTHON "Build the Python module hominglab (pybind11)" ON)
option(HOMINGLAB_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HOMINGLAB_BUILD_BENCHMARKS "Build Google Benchmark programs (with BUILD_TESTING)" ON)
# Tests and benchmarks are optional: a package build (./dev.sh package) needs no GoogleTest.
option(BUILD_TESTING "Build the tests (GoogleTest) and benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(HomingLab)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  if(HOMINGLAB_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
  endif()
  enable_testing()
endif()

set(HOMINGLAB_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/hominglab/version.h @ONLY)

add_subdirectory(core)
add_subdirectory(app/cli)
if(HOMINGLAB_BUILD_PYTHON)
  add_subdirectory(app/python)
endif()
if(HOMINGLAB_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app/gui)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
include(Install)
