# The workbench. Everything but main() is in hl_gui_app so tests can drive the real window.
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent)

hominglab_add_library(hl_gui_app
  INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    command_line.cpp
    dataset_drop.cpp
    dataset_options.cpp
    help_dialog.cpp
    job_runner.cpp
    load_jobs.cpp
    main_window.cpp
    main_window_menus.cpp
    main_window_docks.cpp
    panel_router.cpp
    playback_dialog.cpp
    recent_datasets.cpp
    saved_run.cpp
    screenshot.cpp
    workbench.cpp
    workbench_jobs.cpp
  DEPS hl_widgets hl_view3d hl_dataset hl_features hl_homing hl_eval hl_playback hl_sim Qt6::Widgets Qt6::Concurrent
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
set_target_properties(hl_gui_app PROPERTIES AUTOMOC ON)

add_executable(hominglab main.cpp ${HOMINGLAB_SOURCE_ROOT}/resources/hominglab.qrc)
set_target_properties(hominglab PROPERTIES AUTORCC ON)
target_link_libraries(hominglab PRIVATE hl_gui_app)
hominglab_warnings(hominglab)
