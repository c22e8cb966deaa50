# Features of views: extraction, matching, KLT tracking, the feature cache. Below homing:
# turning matches into homing input is core/pipeline's.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d flann video calib3d)
find_package(SQLite3 REQUIRED)
hominglab_add_library(hl_features
  SOURCES
    # extraction
    colour_moments.cpp
    column_segments.cpp
    extract.cpp
    extract_opencv.cpp
    feature_set.cpp
    # matching
    epipolar_ransac.cpp
    matcher.cpp
    nearest_whole.cpp
    # cache
    feature_blob.cpp
    feature_cache.cpp
    feature_option_tables.cpp
    # tracking
    klt_tracker.cpp
  DEPS hl_dataset hl_jobs opencv_core opencv_imgproc opencv_features2d
  PRIVATE_DEPS opencv_flann opencv_video opencv_calib3d SQLite::SQLite3)
# The matching kernel's loops need -O3's unrolling (at -O2 the portable one runs 7 times slower).
set_source_files_properties(nearest_whole.cpp PROPERTIES COMPILE_OPTIONS -O3 SKIP_UNITY_BUILD_INCLUSION ON)
