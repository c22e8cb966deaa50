# Header-only: frames, angles, tilt rotations, poses.
add_library(hl_geometry INTERFACE)
target_include_directories(hl_geometry INTERFACE $<BUILD_INTERFACE:${HOMINGLAB_SOURCE_ROOT}/core>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hominglab>)
target_link_libraries(hl_geometry INTERFACE Eigen3::Eigen)
