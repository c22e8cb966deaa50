find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
# Evaluation: metrics and vector fields over grid databases (FieldRun: journal, shards,
# resume), playback requests, outputs and their reader, SVG plots. The papers' experiments
# are in core/experiments.
hominglab_add_library(hl_eval
  SOURCES
    catchment.cpp
    experiment_output.cpp
    field_image.cpp
    field_option_tables.cpp
    field_report.cpp
    field_run.cpp
    grid_field.cpp
    idf_map.cpp
    implied_target.cpp
    playback_output.cpp
    playback_read.cpp
    playback_request.cpp
    plots.cpp
    result_json.cpp
    route_output.cpp
    route_world.cpp
    route_recall.cpp
    vector_field.cpp
  DEPS hl_playback hl_pipeline hl_features hl_homing hl_dataset hl_geometry hl_jobs hl_util Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
