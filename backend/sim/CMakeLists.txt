# The simulated world and its sensors (the embedded default source).
# Sub-libraries: render (CPU RGB-D renderer), body (people: identities,
# gait, skeletons); attendant_sim composes them into the Simulator source.
add_subdirectory(render)
add_subdirectory(body)

attendant_module(attendant_sim
  SOURCES
    scenario_loader.cpp
    world.cpp
    person_motion.cpp
    robot_body.cpp
    arm_model.cpp
    attitude_model.cpp
    people_bodies.cpp
    face_texture.cpp
    scene_builder.cpp
    camera_rig.cpp
    enrollment_capture.cpp
    gesture_script_score.cpp
    simulator.cpp
  DEPENDS
    attendant_runtime_base attendant_sim_render attendant_sim_body)
