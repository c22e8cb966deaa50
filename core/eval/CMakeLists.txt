# Evaluation: landmark simulations, vector fields, metrics, statistics, experiments.
hominglab_add_library(hl_eval
  SOURCES statistics.cpp
  DEPS hl_homing hl_geometry hl_jobs Eigen3::Eigen)
