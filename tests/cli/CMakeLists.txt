hominglab_add_test(cli_test SOURCES cli_test.cpp ../dataset/dataset_fixtures.cpp DEPS hl_testing_cli hl_dataset)
hominglab_add_test(cli_conventions_test SOURCES conventions_test.cpp DEPS hl_testing_cli nlohmann_json::nlohmann_json)
target_include_directories(cli_test PRIVATE ${HOMINGLAB_SOURCE_ROOT}/tests/dataset)

# The bundled samples must be exactly what datasets/regenerate.sh produces.
add_test(NAME samples_regenerate_bytes_match
  COMMAND bash ${HOMINGLAB_SOURCE_ROOT}/tests/cli/check_samples.sh $<TARGET_FILE:hominglab-cli> ${HOMINGLAB_SOURCE_ROOT})
set_tests_properties(samples_regenerate_bytes_match PROPERTIES TIMEOUT 1200 LABELS slow)

# Exit codes of the real executable: SIGINT, SIGTERM, SIGHUP, SIGQUIT during simulate give 128 + the
# signal and leave nothing; kill -9 debris is removed by the next run.
add_test(NAME cli_interrupt_leaves_nothing
  COMMAND bash ${HOMINGLAB_SOURCE_ROOT}/tests/cli/check_interrupt.sh $<TARGET_FILE:hominglab-cli>)
set_tests_properties(cli_interrupt_leaves_nothing PROPERTIES TIMEOUT 300)

# field's peak memory and plots follow the snapshots, not the grid size a dataset declares.
add_test(NAME cli_memory_follows_snapshots
  COMMAND /usr/bin/python3 ${HOMINGLAB_SOURCE_ROOT}/tests/cli/check_memory_scaling.py $<TARGET_FILE:hominglab-cli>
          ${HOMINGLAB_SOURCE_ROOT})
set_tests_properties(cli_memory_follows_snapshots PROPERTIES TIMEOUT 300)

# kill -9 during extract leaves a valid cache; the resumed run's features equal a cache-less run's.
add_test(NAME cli_extract_kill_resumes
  COMMAND bash ${HOMINGLAB_SOURCE_ROOT}/tests/cli/check_extract_kill.sh $<TARGET_FILE:hominglab-cli> ${HOMINGLAB_SOURCE_ROOT})
set_tests_properties(cli_extract_kill_resumes PROPERTIES TIMEOUT 300)

# match, home and the feature-quality sweep on the bundled sample and rendered pairs.
hominglab_add_test(cli_homing_test SOURCES homing_commands_test.cpp DEPS hl_testing_cli nlohmann_json::nlohmann_json)

# field, playback and merge on the bundled samples and small synthetic worlds.
hominglab_add_test(cli_field_test SOURCES field_command_test.cpp DEPS hl_testing_cli nlohmann_json::nlohmann_json)
hominglab_add_test(cli_playback_test SOURCES playback_command_test.cpp DEPS hl_testing_cli nlohmann_json::nlohmann_json)
hominglab_add_test(cli_route_test SOURCES route_command_test.cpp DEPS hl_testing_cli nlohmann_json::nlohmann_json)
hominglab_add_test(cli_merge_test SOURCES merge_command_test.cpp DEPS hl_testing_cli nlohmann_json::nlohmann_json)

# kill -9 during an experiment: the rerun resumes from the journal and gives the same table.
add_test(NAME cli_experiment_kill_resumes
  COMMAND bash ${HOMINGLAB_SOURCE_ROOT}/tests/cli/check_experiment_kill.sh $<TARGET_FILE:hominglab-cli>)
set_tests_properties(cli_experiment_kill_resumes PROPERTIES TIMEOUT 300)

# The option tables: every field has a row and survives YAML, JSON and command-line round trips.
hominglab_add_test(cli_option_tables_test SOURCES option_tables_test.cpp DEPS hl_testing_cli CLI11::CLI11)
target_include_directories(cli_option_tables_test PRIVATE ${HOMINGLAB_SOURCE_ROOT}/app/cli)

# Outputs never lose data: inside the dataset, convert over its source, stale partial folders,
# folders and pipes as file outputs (util_test has the path rules themselves).
hominglab_add_test(cli_output_safety_test SOURCES output_safety_test.cpp DEPS hl_testing_cli)
