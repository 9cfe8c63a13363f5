# Reusable Qt5 widgets of the console: plain data in, signals out. They know
# nothing of the backend, so they can be tested and reused on their own.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
# The 3D scene view (scene3d_view.cpp and its geometry, scene3d_mesh.cpp, are
# the only files including VTK).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources GUISupportQt
             InteractionStyle RenderingCore RenderingOpenGL2)

add_library(attendant_widgets STATIC
  attitude_monitor_view.cpp
  behavior_view.cpp
  camera_view.cpp
  command_pad.cpp
  depth_colormap.cpp
  diagnostics_bar.cpp
  enrolled_users_panel.cpp
  enrollment_panel.cpp
  event_filter_proxy.cpp
  event_log_model.cpp
  event_log_view.cpp
  gait_top_view.cpp
  gait_view.cpp
  membership_panel.cpp
  parameter_panel.cpp
  parameter_validation.cpp
  recognition_view.cpp
  scene3d_mesh.cpp
  scene3d_view.cpp
  score_distribution_view.cpp
  session_comparison_view.cpp
  simulation_controls.cpp
  state_diagram.cpp
  time_series_plot.cpp
  timeline_widget.cpp)
set_target_properties(attendant_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(attendant_widgets PUBLIC attendant_compile_options Qt5::Widgets
                                        PRIVATE ${VTK_LIBRARIES})
# VTK's object factories (OpenGL2 rendering, interaction styles) register
# through autoinit, compiled into the library's VTK users (scene3d_*).
vtk_module_autoinit(TARGETS attendant_widgets MODULES ${VTK_LIBRARIES})
