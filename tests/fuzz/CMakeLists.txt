# libFuzzer targets for every text parser of the dataset module. A standalone project (not
# part of the main build): it adds the core folders it needs itself, built with clang and
# -fsanitize=fuzzer,address,undefined. Use run_fuzzers.sh [SECONDS_PER_TARGET].
cmake_minimum_required(VERSION 3.25)
project(HomingLabFuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz targets need clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++ ...")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
get_filename_component(HOMINGLAB_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
list(APPEND CMAKE_MODULE_PATH ${HOMINGLAB_SOURCE_ROOT}/cmake)
include(HomingLab)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Everything is instrumented for coverage and checked by ASan and UBSan; only the targets
# link libFuzzer's main().
set(HL_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${HL_FUZZ_FLAGS})
add_link_options(-fsanitize=address,undefined)

add_subdirectory(${HOMINGLAB_SOURCE_ROOT}/core/util core/util)
add_subdirectory(${HOMINGLAB_SOURCE_ROOT}/core/geometry core/geometry)
add_subdirectory(${HOMINGLAB_SOURCE_ROOT}/core/jobs core/jobs)
add_subdirectory(${HOMINGLAB_SOURCE_ROOT}/core/dataset core/dataset)

set(HL_FUZZ_TARGETS fuzz_csv fuzz_yaml fuzz_pose fuzz_tum fuzz_image_header fuzz_pattern)
foreach(t ${HL_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE hl_dataset yaml-cpp)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
