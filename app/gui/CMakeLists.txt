# The workbench. Everything but main() is in hl_gui_app so tests can drive the real window.
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent)

hominglab_add_library(hl_gui_app
  INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    command_line.cpp
    dataset_drop.cpp
    load_jobs.cpp
    main_window.cpp
    recent_datasets.cpp
    screenshot.cpp
  DEPS hl_widgets hl_dataset Qt6::Widgets Qt6::Concurrent)
set_target_properties(hl_gui_app PROPERTIES AUTOMOC ON)

add_executable(hominglab main.cpp ${HOMINGLAB_SOURCE_ROOT}/resources/hominglab.qrc)
set_target_properties(hominglab PROPERTIES AUTORCC ON)
target_link_libraries(hominglab PRIVATE hl_gui_app)
hominglab_warnings(hominglab)
