# attendant-eval: offline evaluation of the recognition modalities and the
# fuzzy fusion (thesis 4.3.1), JSON on stdout with --json.
add_executable(attendant-eval
  attendant_eval_main.cpp
  eval_app.cpp
  eval_json.cpp
  recognition_scenario_eval.cpp
  recognition_report_output.cpp)
target_link_libraries(attendant-eval PRIVATE attendant_recognition attendant_runtime CLI11::CLI11
                                             nlohmann_json::nlohmann_json)
# The laser subcommands legs and slam (laser_eval_commands.h).
target_sources(attendant-eval PRIVATE laser_eval_commands.cpp legs_evaluation.cpp
                                      slam_evaluation.cpp eval_paths.cpp)
target_link_libraries(attendant-eval PRIVATE attendant_perception_people
                                             attendant_perception_slammot attendant_io_importers)
