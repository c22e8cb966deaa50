# The CLI's commands are a library so tests can call them; the executable is main.cpp only.
hominglab_add_library(hl_cli INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    bench_command.cpp
    bench_field.cpp
    commands.cpp
    convert_command.cpp
    experiment_command.cpp
    extract_command.cpp
    feature_flags.cpp
    feature_quality.cpp
    field_command.cpp
    home_command.cpp
    home_report.cpp
    info_command.cpp
    match_command.cpp
    merge_command.cpp
    methods_command.cpp
    option_flags.cpp
    options_command.cpp
    parse.cpp
    playback_command.cpp
    simulate_command.cpp
    snapshot_lookup.cpp
  DEPS hl_dataset hl_sim hl_features hl_homing hl_playback hl_eval hl_experiments CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(hominglab-cli main.cpp)
target_link_libraries(hominglab-cli PRIVATE hl_cli)
hominglab_warnings(hominglab-cli)
