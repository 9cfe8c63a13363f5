attendant_module(attendant_apps_common
  SOURCES
    run_summary.cpp
    escort_summary.cpp
    slam_summary.cpp
    tracking_summary.cpp
    escort_stop_metrics.cpp
    backend_app.cpp
  DEPENDS
    attendant_runtime attendant_perception_people attendant_sim attendant_io_transport attendant_io_session CLI11::CLI11
    nlohmann_json::nlohmann_json)
target_compile_definitions(attendant_apps_common PRIVATE ATTENDANT_VERSION="${PROJECT_VERSION}")

add_executable(attendant-backend attendant_backend_main.cpp)
target_link_libraries(attendant-backend PRIVATE attendant_apps_common)

# Every tool next to attendant-backend, where the README says they are.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_subdirectory(eval)
add_subdirectory(session)
add_subdirectory(users)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(attendant-sim-frames sim_frames_app.cpp)
target_link_libraries(attendant-sim-frames PRIVATE attendant_sim CLI11::CLI11 opencv_imgcodecs
                                                   opencv_imgproc)
