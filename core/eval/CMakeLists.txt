# Evaluation: statistics, landmark simulations and vector fields, SVG figures, and the papers'
# experiments behind a registry (experiments.h).
hominglab_add_library(hl_eval
  SOURCES
    bon_fields.cpp
    bon_fields_experiment.cpp
    bon_fields_report.cpp
    bon_simulation.cpp
    bon_sweeps.cpp
    experiment_output.cpp
    experiments.cpp
    implied_target.cpp
    number_format.cpp
    plots.cpp
    statistics.cpp
    svg.cpp
    vector_field.cpp
  DEPS hl_homing hl_dataset hl_geometry hl_jobs Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
