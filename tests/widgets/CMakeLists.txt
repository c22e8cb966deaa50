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
set_tests_properties(gui_opens_shared_datasets PROPERTIES TIMEOUT 300 LABELS gui ENVIRONMENT QT_QPA_PLATFORM=offscreen)
