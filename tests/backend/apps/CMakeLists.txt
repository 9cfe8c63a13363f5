attendant_test(test_apps
  SOURCES
    backend_cli_test.cpp
    escort_stop_metrics_test.cpp
    tracking_summary_test.cpp
  DEPENDS attendant_apps_common nlohmann_json::nlohmann_json
  LABELS backend)
target_compile_definitions(test_apps PRIVATE
  ATTENDANT_BACKEND_BIN="$<TARGET_FILE:attendant-backend>")
add_dependencies(test_apps attendant-backend)

attendant_test(test_users_cli
  SOURCES
    users_cli_test.cpp
  DEPENDS attendant_recognition_enrollment
  LABELS backend)
target_compile_definitions(test_users_cli PRIVATE
  ATTENDANT_USERS_BIN="$<TARGET_FILE:attendant-users>")
add_dependencies(test_users_cli attendant-users)

# The CLI smoke test: a short headless run on the default scenario.
add_test(NAME cli_smoke_default_scenario
         COMMAND attendant-backend --scenario ${PROJECT_SOURCE_DIR}/sessions/scenarios/default.yaml
                 --duration 5 --summary-json ${CMAKE_CURRENT_BINARY_DIR}/smoke_summary.json)
set_tests_properties(cli_smoke_default_scenario PROPERTIES LABELS backend)

# One saved frame (colour and depth) per shipped scenario, to look at:
# build/tests/backend/apps/frames/NAME_tSECONDS_{color,depth}.png.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/frames)
foreach(scenario default follow_lobby follow_crowded follow_corner shopping_trip
                 wheelchair_human_led wheelchair_pick_and_hand)
  add_test(NAME sim_frames_${scenario}
           COMMAND attendant-sim-frames --scenario ${PROJECT_SOURCE_DIR}/sessions/scenarios/${scenario}.yaml
                   --out ${CMAKE_CURRENT_BINARY_DIR}/frames --at 3)
  set_tests_properties(sim_frames_${scenario} PROPERTIES LABELS sim_frames)
endforeach()

# attendant-eval legs / slam on the shared laser data: short runs and bad
# input (backend), the whole-data targets (evaluation).
attendant_test(test_laser_eval_cli
  SOURCES laser_eval_cli_test.cpp
  DEPENDS attendant_perception_slammot nlohmann_json::nlohmann_json
  LABELS backend)
attendant_test(test_laser_eval_full
  SOURCES laser_eval_full_test.cpp
  DEPENDS attendant_perception_slammot nlohmann_json::nlohmann_json
  LABELS evaluation)
foreach(laser_test test_laser_eval_cli test_laser_eval_full)
  target_compile_definitions(${laser_test} PRIVATE
    ATTENDANT_EVAL_BIN="$<TARGET_FILE:attendant-eval>")
  add_dependencies(${laser_test} attendant-eval)
endforeach()
