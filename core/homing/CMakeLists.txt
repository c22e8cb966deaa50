# Homing methods of the three papers (docs/PAPERS.md) behind one interface (docs/algorithms.md).
hominglab_add_library(hl_homing
  SOURCES
    alv.cpp
    argyros.cpp
    comparison.cpp
    compass_bearings.cpp
    correspondence.cpp
    goal_ekf.cpp
    goedeme_ekf.cpp
    goedeme_ransac.cpp
    goedeme_tracker.cpp
    gradient.cpp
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
  DEPS hl_nav hl_geometry hl_dataset Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)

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
