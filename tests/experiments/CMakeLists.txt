# core/experiments: the registry, unit-based runs (resume, shards, merge), the landmark
# simulation of the bearing-only paper.
hominglab_add_test(experiments_test
  SOURCES registry_test.cpp experiment_units_test.cpp bearing_only_simulation_test.cpp holistic_sweep_test.cpp
  DEPS hl_experiments nlohmann_json::nlohmann_json
  LABELS experiments)

# Schroeter & Newman's findings over many simulations, and thread-count independence.
hominglab_add_test(experiments_bearing_only_fields_test
  SOURCES bearing_only_fields_test.cpp
  DEPS hl_experiments
  LABELS experiments)

# hominglab-cli experiment (the command lives in hl_cli).
hominglab_add_test(experiments_cli_test
  SOURCES experiment_cli_test.cpp
  DEPS hl_testing_cli hl_experiments nlohmann_json::nlohmann_json
  LABELS experiments)

# rhsv-tilt, rhsv-clutter and omni-structure at small size: structure and loose orderings.
hominglab_add_test(experiments_playback_test
  SOURCES playback_experiments_test.cpp
  DEPS hl_experiments nlohmann_json::nlohmann_json
  LABELS experiments
  TIMEOUT 1200)
