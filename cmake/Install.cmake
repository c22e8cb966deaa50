# What `cmake --install` puts where (GNU and XDG layout), in two components that are also
# the two Debian packages of cmake/Packaging.cmake:
#   runtime      bin/hominglab-cli, bin/hominglab, the desktop file and icons, manual pages,
#                bash completion, share/hominglab/{presets,datasets}
#   development  the core's static libraries, headers under include/hominglab/ and the CMake
#                package (find_package(HomingLab): HomingLab::core and HomingLab::<module>)
include(CMakePackageConfigHelpers)

set(HL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/HomingLab)
set(HL_CORE_MODULES geometry util jobs dataset sim nav holistic homing features pipeline playback eval experiments)

# --- development ---
set(hl_core_targets hl_core)
foreach(m ${HL_CORE_MODULES})
  # libhominglab_<module>.a: a name of its own in a shared lib/.
  set_target_properties(hl_${m} PROPERTIES EXPORT_NAME ${m} OUTPUT_NAME hominglab_${m})
  list(APPEND hl_core_targets hl_${m})
endforeach()
set_target_properties(hl_core PROPERTIES EXPORT_NAME core)
install(TARGETS ${hl_core_targets} EXPORT HomingLabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
foreach(m ${HL_CORE_MODULES})
  install(DIRECTORY ${HOMINGLAB_SOURCE_ROOT}/core/${m} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hominglab
          COMPONENT development FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/hominglab/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hominglab/hominglab COMPONENT development)
install(EXPORT HomingLabTargets NAMESPACE HomingLab:: DESTINATION ${HL_INSTALL_CMAKEDIR} COMPONENT development)
configure_package_config_file(${HOMINGLAB_SOURCE_ROOT}/cmake/HomingLabConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/HomingLabConfig.cmake INSTALL_DESTINATION ${HL_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/HomingLabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/HomingLabConfig.cmake ${CMAKE_BINARY_DIR}/HomingLabConfigVersion.cmake
        DESTINATION ${HL_INSTALL_CMAKEDIR} COMPONENT development)

# --- runtime ---
install(TARGETS hominglab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY ${CMAKE_BINARY_DIR}/share/man/ DESTINATION ${CMAKE_INSTALL_MANDIR} COMPONENT runtime)
install(FILES ${CMAKE_BINARY_DIR}/share/bash-completion/completions/hominglab-cli
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT runtime)
install(DIRECTORY ${HOMINGLAB_SOURCE_ROOT}/resources/presets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hominglab/presets
        COMPONENT runtime)
install(DIRECTORY ${HOMINGLAB_SOURCE_ROOT}/datasets/lab-stereo ${HOMINGLAB_SOURCE_ROOT}/datasets/room-panorama
        DESTINATION ${CMAKE_INSTALL_DATADIR}/hominglab/datasets COMPONENT runtime)
install(FILES ${HOMINGLAB_SOURCE_ROOT}/datasets/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/hominglab/datasets
        COMPONENT runtime)
if(TARGET hominglab)
  install(TARGETS hominglab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  install(FILES ${HOMINGLAB_SOURCE_ROOT}/resources/hominglab.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
  install(FILES ${HOMINGLAB_SOURCE_ROOT}/resources/icons/hominglab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
  install(FILES ${HOMINGLAB_SOURCE_ROOT}/resources/icons/hominglab-256.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps RENAME hominglab.png COMPONENT runtime)
endif()

include(Packaging)
