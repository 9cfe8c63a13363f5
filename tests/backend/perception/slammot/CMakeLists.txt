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
