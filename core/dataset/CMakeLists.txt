# calib3d: the stereo-pair importer computes depth with OpenCV's semi-global block matcher.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
# libpng and libjpeg directly for PNG and JPEG input: their errors then name the file
# (png_decode.h, jpeg_decode.h).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
hominglab_add_library(hl_dataset
  SOURCES
    consistency.cpp
    dataset.cpp
    image_io.cpp
    import_bielefeld.cpp
    import_bob.cpp
    import_camera_pose.cpp
    import_convert.cpp
    import_euroc.cpp
    import_imu.cpp
    import_omni.cpp
    import_opencv_yaml.cpp
    import_pan_stack.cpp
    import_pattern.cpp
    import_registry.cpp
    import_rgbd_poses.cpp
    import_side_yaml.cpp
    import_stereo.cpp
    import_text.cpp
    import_tum.cpp
    jpeg_decode.cpp
    load.cpp
    load_option_table.cpp
    native_csv.cpp
    native_reader.cpp
    native_writer.cpp
    native_yaml.cpp
    png_decode.cpp
    safe_path.cpp
    view.cpp
    view_cloud.cpp
    view_spec.cpp
  DEPS hl_util hl_geometry hl_jobs opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE_DEPS yaml-cpp opencv_calib3d PNG::PNG JPEG::JPEG)
