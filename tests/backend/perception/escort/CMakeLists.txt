attendant_test(test_perception_escort
  SOURCES
    escort_sim_scene.cpp
    bar_particle_filter_test.cpp
    face_particle_filter_test.cpp
    gesture_recognizer_test.cpp
    visual_obstacle_detector_test.cpp
    floor_object_detector_test.cpp
    escort_options_test.cpp
    escort_perception_stage_test.cpp
  DEPENDS attendant_perception_escort attendant_sim
  LABELS backend)
