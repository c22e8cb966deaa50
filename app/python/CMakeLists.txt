# The Python module `hominglab` (pybind11 from Debian, against /usr/bin/python3), installed
# with the rest into lib/python3/dist-packages (Debian's place for Python modules).
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)
pybind11_add_module(hominglab_python MODULE NO_EXTRAS
  module.cpp arrays.cpp bind_dataset.cpp bind_homing.cpp bind_playback.cpp options.cpp)
set_target_properties(hominglab_python PROPERTIES OUTPUT_NAME hominglab)
target_include_directories(hominglab_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hominglab_python PRIVATE hl_core)
hominglab_warnings(hominglab_python)
# Debian's python3 reads /usr/lib/python3/dist-packages; under /usr/local it reads
# lib/python3.X/dist-packages, so set this when installing there.
set(HOMINGLAB_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "where the module is installed, under the prefix")
install(TARGETS hominglab_python LIBRARY DESTINATION ${HOMINGLAB_PYTHON_INSTALL_DIR} COMPONENT runtime)
