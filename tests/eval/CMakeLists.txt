# Evaluation tests (owned by core/eval's author).
hominglab_add_test(eval_test
  SOURCES statistics_test.cpp vector_field_test.cpp bearing_only_simulation_test.cpp output_test.cpp playback_read_test.cpp
    playback_request_test.cpp
  DEPS hl_eval hl_homing nlohmann_json::nlohmann_json
  LABELS eval)

# Schroeter & Newman's findings over many simulations, and thread-count independence.
hominglab_add_test(eval_bearing_only_fields_test
  SOURCES bearing_only_fields_test.cpp
  DEPS hl_eval
  LABELS eval)

# hominglab-cli experiment (the command lives in hl_cli).
hominglab_add_test(eval_cli_test
  SOURCES experiment_cli_test.cpp
  DEPS hl_testing_cli hl_eval nlohmann_json::nlohmann_json
  LABELS eval)

# Journals (resume after a kill) and unit-based experiments: resume, shards, merge.
hominglab_add_test(eval_journal_test
  SOURCES journal_test.cpp experiment_units_test.cpp
  DEPS hl_eval nlohmann_json::nlohmann_json
  LABELS eval)

# Vector fields over the bundled grid samples: rows, AAE, return ratio, CSV round trip, plots.
hominglab_add_test(eval_field_test
  SOURCES grid_field_test.cpp field_report_test.cpp
  DEPS hl_eval hl_features nlohmann_json::nlohmann_json
  LABELS eval)

# rhsv-tilt, rhsv-clutter and omni-structure at small size: structure and loose orderings.
hominglab_add_test(eval_playback_experiments_test
  SOURCES playback_experiments_test.cpp
  DEPS hl_eval nlohmann_json::nlohmann_json
  LABELS eval
  TIMEOUT 1200)
