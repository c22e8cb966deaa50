# CPack: two Debian packages from the install components (cmake/Install.cmake), built by
# ./dev.sh package. hominglab's dependencies come from dpkg-shlibdeps (the shared libraries the
# programs link); hominglab-dev adds the development packages the CMake package finds.
set(CPACK_PACKAGE_NAME hominglab)
set(CPACK_PACKAGE_VENDOR HomingLab)
set(CPACK_PACKAGE_CONTACT "HomingLab developers <hominglab@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "visual homing workbench and batch tool")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)  # xz takes minutes on 2 cores for no gain that matters here
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME hominglab)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
if(TARGET hominglab_python)  # dpkg-shlibdeps cannot see what the module needs from Python
  find_package(Python 3 REQUIRED COMPONENTS Interpreter)
  math(EXPR hl_next_minor "${Python_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS
      "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}~), python3 (<< ${Python_VERSION_MAJOR}.${hl_next_minor}), python3-numpy")
endif()
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "Visual homing workbench (Qt6) and batch tool\n Homing vectors from home and current images with the methods of Fang & Lyons, Goedeme\n et al. and the bearing-only methods; vector fields, playback and the papers' experiments.")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME hominglab-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "hominglab (= ${PROJECT_VERSION}), libopencv-dev, libeigen3-dev, libyaml-cpp-dev, nlohmann-json3-dev, libtbb-dev, libsqlite3-dev, libpng-dev, libjpeg-dev")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION
    "HomingLab core libraries, headers and CMake package\n find_package(HomingLab) gives HomingLab::core and one target per module.")
include(CPack)
