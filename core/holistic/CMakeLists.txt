# Whole-image (appearance-based) homing: panoramas compared pixel by pixel instead of by
# point correspondences (docs/algorithms.md section 7). Only OpenCV core and imgproc, no
# features.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
hominglab_add_library(hl_holistic
  SOURCES
    did.cpp
    image_difference.cpp
    mfdid.cpp
    perfect_memory.cpp
    min_warping.cpp
    panorama.cpp
    warping.cpp
  DEPS hl_geometry hl_dataset hl_jobs opencv_core opencv_imgproc)

# MinWarping's search loop (directions x compass x columns x shifts) needs -O3 to be vectorised.
set_source_files_properties(min_warping.cpp PROPERTIES COMPILE_OPTIONS -O3 SKIP_UNITY_BUILD_INCLUSION ON)
