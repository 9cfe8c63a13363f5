find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)

add_library(attendant_qt_test_app STATIC qt_test_app.cpp)
target_link_libraries(attendant_qt_test_app PUBLIC attendant_compile_options Qt5::Widgets)

attendant_test(test_widgets
  SOURCES
    camera_view_test.cpp
    command_pad_test.cpp
    depth_colormap_test.cpp
    enrolled_users_panel_test.cpp
    enrollment_panel_test.cpp
    event_log_view_test.cpp
    gait_top_view_test.cpp
    parameter_panel_test.cpp
    time_series_plot_test.cpp
    behavior_view_test.cpp
    membership_panel_test.cpp
    recognition_view_test.cpp
    score_distribution_view_test.cpp
    session_comparison_view_test.cpp
    simulation_controls_test.cpp
    timeline_widget_test.cpp
  DEPENDS attendant_widgets attendant_qt_test_app Qt5::Test
  LABELS gui)
target_compile_definitions(test_widgets PRIVATE
  ATTENDANT_SCREENSHOT_DIR="${PROJECT_BINARY_DIR}/screenshots")

# The VTK scene view: its own binary, since it needs the X server (xvfb-run)
# and VTK's surface format before the QApplication exists.
attendant_test(test_scene3d
  SOURCES scene3d_view_test.cpp
  DEPENDS attendant_widgets attendant_qt_test_app
  LABELS gui)
target_compile_definitions(test_scene3d PRIVATE
  ATTENDANT_SCREENSHOT_DIR="${PROJECT_BINARY_DIR}/screenshots")
