# Console tests (label gui): adapters, the controller on a deterministic
# embedded backend, and the `attendant` executable itself.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)

attendant_test(test_console
  SOURCES
    console_e2e_test.cpp
    console_remote_test.cpp
    enrolled_users_test.cpp
    escort_overlay_test.cpp
    frame_work_meter_test.cpp
    gait_top_adapter_test.cpp
    gait_view_e2e_test.cpp
    parameter_adapter_test.cpp
    raise_dock_test.cpp
    scene_adapter_test.cpp
    scene_feeder_test.cpp
    session_review_test.cpp
    session_rerun_test.cpp
    simulation_controller_test.cpp
    skeleton_overlay_test.cpp
  DEPENDS attendant_gui_lib attendant_qt_test_app Qt5::Test
  LABELS gui)
target_compile_definitions(test_console PRIVATE
  ATTENDANT_SCREENSHOT_DIR="${PROJECT_BINARY_DIR}/screenshots")

attendant_test(test_console_app
  SOURCES console_app_test.cpp
  DEPENDS attendant_qt_test_app Qt5::Widgets
  LABELS gui)
add_dependencies(test_console_app attendant)
target_compile_definitions(test_console_app PRIVATE
  ATTENDANT_CONSOLE_EXE="$<TARGET_FILE:attendant>"
  ATTENDANT_SCREENSHOT_DIR="${PROJECT_BINARY_DIR}/screenshots")

# Picking the person to enroll by clicking the camera view or the 3D scene:
# its own binary, since VTK needs the X server (xvfb-run) and its surface
# format before the QApplication exists.
attendant_test(test_console_pick
  SOURCES enrollment_pick_e2e_test.cpp
  DEPENDS attendant_gui_lib attendant_qt_test_app Qt5::Test
  LABELS gui)
