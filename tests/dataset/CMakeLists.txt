hominglab_add_test(dataset_test
  SOURCES csv_test.cpp image_io_test.cpp native_format_test.cpp bad_input_test.cpp view_spec_test.cpp
          dataset_fixtures.cpp
  DEPS hl_dataset opencv_imgcodecs)
