# The CLI's commands are a library so tests can call them; the executable is main.cpp only.
hominglab_add_library(hl_cli INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    bench_command.cpp
    bench_field.cpp
    commands.cpp
    completion.cpp
    convert_command.cpp
    experiment_command.cpp
    extract_command.cpp
    feature_flags.cpp
    feature_quality.cpp
    field_command.cpp
    home_command.cpp
    home_report.cpp
    info_command.cpp
    manual_pages.cpp
    match_command.cpp
    merge_command.cpp
    methods_command.cpp
    option_flags.cpp
    options_command.cpp
    parse.cpp
    playback_command.cpp
    route_command.cpp
    progress.cpp
    simulate_command.cpp
    snapshot_lookup.cpp
  DEPS hl_dataset hl_sim hl_features hl_homing hl_playback hl_eval hl_experiments CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(hominglab-cli main.cpp)
target_link_libraries(hominglab-cli PRIVATE hl_cli)
hominglab_warnings(hominglab-cli)

# The manual pages and the bash completion, written by the program from its own command table
# (hominglab-cli man, hominglab-cli completion) after each build of it; installed by
# cmake/Install.cmake.
set(HL_CLI_DOCS ${CMAKE_BINARY_DIR}/share)
add_custom_command(
  OUTPUT ${HL_CLI_DOCS}/man/man1/hominglab-cli.1.gz ${HL_CLI_DOCS}/bash-completion/completions/hominglab-cli
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:hominglab-cli> -DOUT=${HL_CLI_DOCS}
          -P ${HOMINGLAB_SOURCE_ROOT}/cmake/generate_cli_docs.cmake
  DEPENDS hominglab-cli ${HOMINGLAB_SOURCE_ROOT}/cmake/generate_cli_docs.cmake
  COMMENT "Manual pages and bash completion of hominglab-cli")
add_custom_target(hominglab-cli-docs ALL DEPENDS ${HL_CLI_DOCS}/man/man1/hominglab-cli.1.gz)
