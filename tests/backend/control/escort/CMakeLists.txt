attendant_test(test_control_escort
  SOURCES
    escort_state_machine_test.cpp
    escort_state_graph_test.cpp
    escort_stage_test.cpp
    goal_navigator_test.cpp
    fetch_task_test.cpp
  DEPENDS attendant_control_escort attendant_runtime
  LABELS backend)

# The whole escort pipeline on short simulated scenarios (camera frames rendered: a few seconds each).
attendant_test(test_escort_outcome
  SOURCES
    escort_run.cpp
    escort_outcome_test.cpp
  DEPENDS attendant_runtime
  LABELS backend)

# The shipped wheelchair scenarios end to end (one to two minutes of rendering each):
# in the Release CI pass (label scenario), not under the sanitizers.
attendant_test(test_escort_scenarios
  SOURCES
    escort_run.cpp
    escort_scenario_test.cpp
  DEPENDS attendant_runtime
  LABELS scenario)
