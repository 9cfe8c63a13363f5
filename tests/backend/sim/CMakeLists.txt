add_subdirectory(render)
add_subdirectory(body)

attendant_test(test_sim
  SOURCES
    scenario_loader_test.cpp
    world_test.cpp
    person_motion_test.cpp
    robot_body_test.cpp
    arm_model_test.cpp
    simulator_test.cpp
    camera_rig_test.cpp
    face_texture_test.cpp
  DEPENDS attendant_sim attendant_runtime opencv_objdetect
  LABELS backend)
