attendant_test(test_perception_slammot
  SOURCES
    carmen_localisation_test.cpp
    carmen_log.cpp
    matching_prior_test.cpp
    slammot_test.cpp
    trajectory_error_test.cpp
  DEPENDS attendant_perception_slammot z
  LABELS backend)
attendant_test(test_perception_slammot_eval
  SOURCES
    carmen_log.cpp
    slammot_eval_test.cpp
  DEPENDS attendant_perception_slammot z
  LABELS evaluation)

# SLAMMOT's mapping stage in the pipeline (follow_short.yaml, 14 s; needs
# ../shared/data for the user's enrollment).
attendant_test(test_perception_slam_stage
  SOURCES slam_stage_test.cpp
  DEPENDS attendant_apps_common
  LABELS backend)
