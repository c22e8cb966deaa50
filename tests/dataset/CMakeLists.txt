find_package(ZLIB REQUIRED)  # png_decode_test writes PNGs that OpenCV cannot (palettes, grey + alpha)
hominglab_add_test(dataset_test
  SOURCES image_io_test.cpp native_format_test.cpp bad_input_test.cpp view_spec_test.cpp view_cloud_test.cpp
          image_decode_test.cpp dataset_fixtures.cpp
  DEPS hl_dataset opencv_imgcodecs ZLIB::ZLIB)

# Importers: recordings in each layout are written by the tests (the simulator renders the
# ones whose content matters); the real samples come from ../shared/datasets.
hominglab_add_test(import_test
  SOURCES import_bad_input_test.cpp import_bad_input_sequences_test.cpp import_bielefeld_test.cpp
          import_bob_test.cpp import_convert_test.cpp import_omni_test.cpp import_pan_stack_test.cpp
          import_parsers_test.cpp import_rgbd_test.cpp import_stereo_test.cpp import_fixtures.cpp
          import_bad_input_util.cpp
  DEPS hl_dataset hl_sim hl_testing_cli opencv_imgcodecs)
