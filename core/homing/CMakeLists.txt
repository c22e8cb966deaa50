# Homing methods of the three papers (docs/PAPERS.md) behind one interface (docs/algorithms.md).
hominglab_add_library(hl_homing
  SOURCES
    alv.cpp
    argyros.cpp
    comparison.cpp
    compass_bearings.cpp
    correspondence.cpp
    dense_update.cpp
    goal_ekf.cpp
    goedeme_ekf.cpp
    goedeme_ransac.cpp
    goedeme_tracker.cpp
    gradient.cpp
    holistic_methods.cpp
    homing_method.cpp
    homing_vector.cpp
    hsv.cpp
    hsv_core.cpp
    local_map_ekf.cpp
    predsearch.cpp
    preset.cpp
    preset_fields.cpp
    registry.cpp
    rhsv.cpp
    rigid.cpp
    rigid_fit.cpp
    synthetic.cpp
  DEPS hl_nav hl_holistic hl_geometry hl_dataset Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)

# The AVX2 + FMA build of the EKF's dense update (dense_update.h), x86-64 only: its own
# object, so that the flags reach this file only and house_isolated_simd can inspect it.
set_source_files_properties(dense_update.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)  # it sets macros
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_library(hl_homing_avx2 OBJECT dense_update_avx2.cpp)
  target_include_directories(hl_homing_avx2 PRIVATE ${HOMINGLAB_SOURCE_ROOT}/core)
  target_link_libraries(hl_homing_avx2 PRIVATE Eigen3::Eigen)
  target_compile_options(hl_homing_avx2 PRIVATE -mavx2 -mfma)
  set_target_properties(hl_homing_avx2 PROPERTIES UNITY_BUILD OFF)
  hominglab_warnings(hl_homing_avx2)
  target_sources(hl_homing PRIVATE $<TARGET_OBJECTS:hl_homing_avx2>)
  set_source_files_properties(dense_update.cpp PROPERTIES COMPILE_DEFINITIONS HL_HAVE_AVX2_DENSE_UPDATE)
endif()

# PredSearchEDA's search loop (360 directions x every landmark) needs -O3 to be vectorised.
set_source_files_properties(predsearch.cpp PROPERTIES COMPILE_OPTIONS -O3 SKIP_UNITY_BUILD_INCLUSION ON)

# Built-in presets (resources/presets/*.yaml) compiled in, so `--preset table-4.1` works
# from any folder; editing a preset re-runs CMake.
set(HL_PRESET_FILES ${HOMINGLAB_SOURCE_ROOT}/resources/presets/table-4.1.yaml
                    ${HOMINGLAB_SOURCE_ROOT}/resources/presets/table-4.1-printed.yaml)
set(HL_PRESET_ENTRIES "")
foreach(f ${HL_PRESET_FILES})
  get_filename_component(n ${f} NAME_WLE)
  file(READ ${f} text)
  string(APPEND HL_PRESET_ENTRIES "    {\"${n}\", R\"hlpreset(${text})hlpreset\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
endforeach()
configure_file(builtin_presets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_presets.cpp @ONLY)
target_sources(hl_homing PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/builtin_presets.cpp)
