# Homing methods of the three seed papers behind one interface (ALGORITHMS.md).
hominglab_add_library(hl_homing
  SOURCES
    alv.cpp
    argyros.cpp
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
    registry.cpp
    rhsv.cpp
    rigid.cpp
    rigid_fit.cpp
    synthetic.cpp
  DEPS hl_nav hl_geometry hl_dataset Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
