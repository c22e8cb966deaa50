# Widget and main-window tests on the offscreen platform (no display needed).
find_package(Qt6 REQUIRED COMPONENTS Test)
hominglab_add_test(widgets_test
  SOURCES
    qt_environment.cpp
    sample_dataset.cpp
    cvmat_qimage_test.cpp
    image_view_test.cpp
    sensor_panel_test.cpp
    snapshot_list_test.cpp
    snapshot_view_test.cpp
    gui_helpers_test.cpp
    main_window_test.cpp
  DEPS hl_widgets hl_gui_app hl_dataset Qt6::Test
  LABELS gui
  ENV QT_QPA_PLATFORM=offscreen)

# Match inspection: the correspondence view and the results table.
hominglab_add_test(widgets_matches_test
  SOURCES qt_environment.cpp sample_dataset.cpp correspondence_view_test.cpp results_table_test.cpp
  DEPS hl_widgets hl_dataset hl_features hl_homing Qt6::Test
  LABELS gui
  ENV QT_QPA_PLATFORM=offscreen)

# The map view: positions, vectors, fields, trajectories, exports.
hominglab_add_test(widgets_map_test
  SOURCES qt_environment.cpp sample_dataset.cpp map_view_test.cpp map_legend_test.cpp
  DEPS hl_widgets hl_dataset hl_eval hl_playback Qt6::Test
  LABELS gui
  ENV QT_QPA_PLATFORM=offscreen)

# The options editor and the playback controls.
hominglab_add_test(widgets_options_test
  SOURCES qt_environment.cpp options_panel_test.cpp playback_controls_test.cpp
  DEPS hl_widgets hl_homing hl_playback Qt6::Test
  LABELS gui
  ENV QT_QPA_PLATFORM=offscreen)

# The VTK 3D view needs an OpenGL context: a virtual X display with Mesa's llvmpipe.
hominglab_add_test(widgets_view3d_test
  SOURCES view3d_test.cpp sample_dataset.cpp
  DEPS hl_view3d hl_widgets hl_dataset hl_features Qt6::Test
  LABELS gui
  ENV HOMINGLAB_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots
  XVFB)
if(HOMINGLAB_SANITIZE)
  # Under a real X display libdbus leaks at exit blocks whose allocating library is already
  # unloaded ("<unknown module>"), so no suppression can name them; this program alone runs
  # without leak detection (ASan and UBSan still check it). The offscreen GUI programs keep it.
  set_tests_properties(widgets_view3d_test PROPERTIES ENVIRONMENT
    "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT};HOMINGLAB_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# The workbench end to end through the real main window (panel screenshots in screenshots/).
hominglab_add_test(gui_workbench_test
  SOURCES qt_environment.cpp workbench_test.cpp workbench_state_test.cpp workbench_layout_test.cpp workbench_idf_test.cpp
  DEPS hl_gui_app hl_widgets hl_dataset hl_features hl_eval hl_homing Qt6::Test nlohmann_json::nlohmann_json
  LABELS gui
  ENV QT_QPA_PLATFORM=offscreen HOMINGLAB_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots
  TIMEOUT 900)
# Its event-loop latency probe measures the GUI thread beside the field's own workers, not
# beside other test programs competing for the same two cores.
set_tests_properties(gui_workbench_test PROPERTIES RUN_SERIAL TRUE)
# The default layout checked again with device pixels doubled (a HiDPI screen at 2x scaling).
add_test(NAME gui_workbench_layout_2x COMMAND gui_workbench_test --gtest_filter=WindowSizes/*)
set_tests_properties(gui_workbench_layout_2x PROPERTIES TIMEOUT 300 LABELS gui ENVIRONMENT
  "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT};QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2")

# The executable end to end (its own process, so it runs the real main()).
if(TARGET hominglab-cli)
  add_test(NAME gui_screenshot_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_smoke.sh $<TARGET_FILE:hominglab-cli>
                   $<TARGET_FILE:hominglab>)
  set_tests_properties(gui_screenshot_smoke PROPERTIES TIMEOUT 300 LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()

# The GUI on the real recordings of ../shared/datasets.
add_test(NAME gui_opens_shared_datasets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shared_datasets_smoke.sh $<TARGET_FILE:hominglab> ${HOMINGLAB_SOURCE_ROOT})
set_tests_properties(gui_opens_shared_datasets PROPERTIES TIMEOUT 300 LABELS gui SKIP_RETURN_CODE 77
                     ENVIRONMENT QT_QPA_PLATFORM=offscreen)
