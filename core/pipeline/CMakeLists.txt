# From two snapshots to homing vectors: load the views, extract and match (core/features),
# turn kept matches into correspondences and homing input (core/homing), run the methods.
# The CLI, the GUI, the field and playback all go through here.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
hominglab_add_library(hl_pipeline
  SOURCES
    compare_pair.cpp
    correspondences.cpp
    match_drawing.cpp
    match_quality.cpp
    pair_matching.cpp
    test_views.cpp
  DEPS hl_features hl_homing hl_dataset hl_jobs opencv_core opencv_imgproc)
