# core/eval: vector-field metrics, plots, outputs, playback requests and their files.
hominglab_add_test(eval_test
  SOURCES vector_field_test.cpp output_test.cpp playback_read_test.cpp playback_request_test.cpp
  DEPS hl_eval hl_homing nlohmann_json::nlohmann_json
  LABELS eval)

# Vector fields over the bundled grid samples: rows, AAE, return ratio, CSV round trip, plots.
hominglab_add_test(eval_field_test
  SOURCES grid_field_test.cpp field_report_test.cpp field_plot_test.cpp idf_map_test.cpp
  DEPS hl_eval hl_features nlohmann_json::nlohmann_json
  LABELS eval)
