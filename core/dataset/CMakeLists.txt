hominglab_add_library(hl_dataset
  SOURCES
    csv.cpp
    dataset.cpp
    image_io.cpp
    load.cpp
    native_csv.cpp
    native_reader.cpp
    native_writer.cpp
    native_yaml.cpp
    safe_path.cpp
    view.cpp
    view_spec.cpp
    yaml_util.cpp
  DEPS hl_geometry hl_jobs opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE_DEPS yaml-cpp)
