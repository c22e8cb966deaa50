# The core must not depend on Qt or VTK (docs/architecture.md).
add_test(NAME house_core_has_no_qt_or_vtk
  COMMAND ${CMAKE_COMMAND} -DROOT=${HOMINGLAB_SOURCE_ROOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_includes.cmake)
# The CLI executable must not link Qt or VTK.
add_test(NAME house_cli_links_no_qt_or_vtk
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:hominglab-cli> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_links.cmake)
# Papers cited by author and year, no pointers outside the tree, named docs exist.
add_test(NAME house_repository_stands_alone
  COMMAND ${CMAKE_COMMAND} -DROOT=${HOMINGLAB_SOURCE_ROOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stands_alone.cmake)
# Small files: no C++ file over 450 lines.
add_test(NAME house_file_sizes
  COMMAND ${CMAKE_COMMAND} -DROOT=${HOMINGLAB_SOURCE_ROOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_file_sizes.cmake)
# The AVX2 build of the EKF's dense update shares no symbol with the default build.
if(TARGET hl_homing_avx2)
  add_test(NAME house_isolated_simd
    COMMAND ${CMAKE_COMMAND} -DOBJECTS=$<TARGET_OBJECTS:hl_homing_avx2> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_isolated_simd.cmake)
endif()
