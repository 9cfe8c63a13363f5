# The operator console: the main window, the bridge to the backend and the
# message -> widget adapters (attendant_gui_lib), and the `attendant` executable.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)

qt5_add_resources(console_resources ${PROJECT_SOURCE_DIR}/resources/console/console.qrc)

add_library(attendant_gui_lib STATIC
  backend_bridge.cpp
  camera_overlay_feeder.cpp
  camera_projection.cpp
  command_catalog.cpp
  console_app.cpp
  console_controller.cpp
  console_options.cpp
  console_recorder.cpp
  dock_names.cpp
  dress_patch_adapter.cpp
  enrolled_users_controller.cpp
  enrollment_adapter.cpp
  escort_overlay_adapter.cpp
  frame_work_meter.cpp
  gait_top_adapter.cpp
  image_adapter.cpp
  main_window.cpp
  membership_adapter.cpp
  parameter_adapter.cpp
  remote_connection.cpp
  recognition_adapter.cpp
  scene_adapter.cpp
  scene_feeder.cpp
  screenshot_runner.cpp
  session_comparison_adapter.cpp
  session_review.cpp
  session_rerun.cpp
  simulation_controller.cpp
  skeleton_adapter.cpp
  status_adapters.cpp
  ${console_resources})
set_target_properties(attendant_gui_lib PROPERTIES AUTOMOC ON)
target_link_libraries(attendant_gui_lib PUBLIC attendant_widgets attendant_runtime Qt5::Widgets
                                        attendant_io_transport
                                        PRIVATE CLI11::CLI11 yaml-cpp)
set_source_files_properties(console_options.cpp PROPERTIES
  COMPILE_DEFINITIONS ATTENDANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(attendant main.cpp)
target_link_libraries(attendant PRIVATE attendant_gui_lib)
