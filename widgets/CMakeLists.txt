# Reusable Qt6 widgets over the core. Each one concept, usable on its own; included as
# "widgets/<file>.h". The VTK 3D view (see ARCHITECTURE.md "VTK inside Qt6") joins later.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets)

hominglab_add_library(hl_widgets
  INCLUDE_ROOT ${HOMINGLAB_SOURCE_ROOT}
  SOURCES
    cvmat_qimage.cpp
    depth_legend.cpp
    depth_view.cpp
    display_format.cpp
    false_colour.cpp
    image_view.cpp
    sensor_panel.cpp
    snapshot_list.cpp
    snapshot_list_model.cpp
    snapshot_view.cpp
    view_panel.cpp
  DEPS hl_dataset hl_geometry Qt6::Widgets opencv_core opencv_imgproc)
set_target_properties(hl_widgets PROPERTIES AUTOMOC ON)
