attendant_test(test_control_following
  SOURCES
    follow_state_machine_test.cpp
    follow_state_graph_test.cpp
    follow_controller_test.cpp
    search_goal_test.cpp
  DEPENDS attendant_control_following
  LABELS backend)

# The CI slice of the whole pipeline: 14 s of follow_short.yaml (camera at
# 15 Hz), about 5-10 s in Release; needs ../shared/data (skips without).
attendant_test(test_following_short
  SOURCES
    follow_run.cpp
    following_short_test.cpp
  DEPENDS attendant_runtime
  LABELS backend)

# Whole-pipeline runs of the following scenarios (simulator, recognition,
# people tracking, behaviour); they need ../shared/data. 40-60 s of
# simulated time with the camera rendered at 30 Hz take 7-12 s each in
# Release: in the Release pass of CI, not under the sanitizers.
attendant_test(test_following_scenarios
  SOURCES
    follow_run.cpp
    following_scenario_test.cpp
  DEPENDS attendant_runtime
  LABELS evaluation)
