# Every homing method against ground truth on synthetic correspondences.
hominglab_add_test(homing_test
  SOURCES types_test.cpp synthetic_test.cpp perfect_data_test.cpp hsv_test.cpp rhsv_test.cpp bearing_only_paper_test.cpp
          goedeme_test.cpp ekf_test.cpp ekf_update_test.cpp predsearch_test.cpp degenerate_test.cpp determinism_test.cpp preset_test.cpp rigid_test.cpp preset_fields_test.cpp
  DEPS hl_homing
  LABELS homing)
