# Header-only: frames, angles, tilt rotations, poses.
add_library(hl_geometry INTERFACE)
target_include_directories(hl_geometry INTERFACE ${HOMINGLAB_SOURCE_ROOT}/core)
target_link_libraries(hl_geometry INTERFACE Eigen3::Eigen)
