# Evaluation tests (owned by core/eval's author).
hominglab_add_test(eval_test
  SOURCES statistics_test.cpp vector_field_test.cpp bon_simulation_test.cpp output_test.cpp
  DEPS hl_eval hl_homing
  LABELS eval)

# Seed 002's findings over many simulations, and thread-count independence.
hominglab_add_test(eval_bon_fields_test
  SOURCES bon_fields_test.cpp
  DEPS hl_eval
  LABELS eval)

# hominglab-cli experiment (the command lives in hl_cli).
hominglab_add_test(eval_cli_test
  SOURCES experiment_cli_test.cpp
  DEPS hl_cli hl_eval nlohmann_json::nlohmann_json
  LABELS eval)
