hominglab_add_test(sim_test
  SOURCES world_test.cpp projection_test.cpp render_geometry_test.cpp render_test.cpp sensors_test.cpp
  DEPS hl_sim opencv_features2d
  LABELS sim)
