# Reusable Qt6 widgets over the core. Each one concept, usable on its own; included as
# "widgets/<file>.h". The VTK 3D view is its own target (hl_view3d) so that only what
# shows 3D pays for VTK.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets Svg)

hominglab_add_library(hl_widgets
  INCLUDE_ROOT ${HOMINGLAB_SOURCE_ROOT}
  SOURCES
    correspondence_view.cpp
    correspondence_view_input.cpp
    cvmat_qimage.cpp
    dataset_panel.cpp
    depth_legend.cpp
    depth_view.cpp
    elided_label.cpp
    display_format.cpp
    false_colour.cpp
    image_difference_panel.cpp
    image_view.cpp
    map_legend.cpp
    map_painter.cpp
    map_symbols.cpp
    map_view.cpp
    match_category.cpp
    option_table_form.cpp
    options_form.cpp
    options_panel.cpp
    playback_controls.cpp
    playback_panel.cpp
    results_model.cpp
    results_table.cpp
    sensor_panel.cpp
    snapshot_list.cpp
    snapshot_list_model.cpp
    snapshot_view.cpp
    step_plots.cpp
    view_export.cpp
    view_panel.cpp
  DEPS hl_dataset hl_geometry hl_features hl_homing hl_nav hl_playback hl_eval Qt6::Widgets Qt6::Svg
       opencv_core opencv_imgproc)
set_target_properties(hl_widgets PROPERTIES AUTOMOC ON)

# The 3D view: VTK rendering into a Qt6 QOpenGLWidget (docs/architecture.md "VTK inside Qt6").
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingCore InteractionStyle CommonCore CommonDataModel
             FiltersSources RenderingAnnotation)
hominglab_add_library(hl_view3d
  INCLUDE_ROOT ${HOMINGLAB_SOURCE_ROOT}
  SOURCES
    view3d.cpp
    vtk_gl_area.cpp
    vtk_scene.cpp
  DEPS hl_widgets hl_dataset hl_geometry Qt6::Widgets Qt6::OpenGLWidgets ${VTK_LIBRARIES})
set_target_properties(hl_view3d PROPERTIES AUTOMOC ON)
# Its Layers struct holds anonymous-namespace types: fine in a .cpp, -Wsubobject-linkage in a unity batch.
set_source_files_properties(vtk_scene.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
vtk_module_autoinit(TARGETS hl_view3d MODULES ${VTK_LIBRARIES})
