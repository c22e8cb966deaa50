find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
# Evaluation: statistics, landmark simulations, vector fields over grid databases, playback
# outputs, SVG figures, and the papers' experiments behind a registry (experiments.h).
hominglab_add_library(hl_eval
  SOURCES
    bearing_only_fields.cpp
    bearing_only_fields_experiment.cpp
    bearing_only_fields_report.cpp
    bearing_only_fields_units.cpp
    bearing_only_simulation.cpp
    bearing_only_sweeps.cpp
    closed_loop_report.cpp
    closed_loop_trials.cpp
    experiment_output.cpp
    experiment_units.cpp
    experiments.cpp
    field_image.cpp
    field_report.cpp
    field_run.cpp
    grid_field.cpp
    implied_target.cpp
    journal.cpp

    omni_structure_experiment.cpp
    playback_output.cpp
    playback_request.cpp
    result_json.cpp
    playback_read.cpp
    plots.cpp
    rhsv_experiments.cpp
    statistics.cpp
    svg.cpp
    vector_field.cpp
  DEPS hl_playback hl_pipeline hl_features hl_homing hl_dataset hl_geometry hl_jobs Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
