# Two targets: the interfaces every module plugs into (bus, mailboxes,
# Source, Stage, command queue, scheduler), which sources and stages link,
# and the runtime proper (pipeline, Backend facade), which links the modules.
attendant_module(attendant_runtime_base
  SOURCES
    bus.cpp
    latency_stats.cpp
    rate_scheduler.cpp
    command_queue.cpp
    odometry_history.cpp
  DEPENDS
    attendant_msgs)

attendant_module(attendant_runtime
  SOURCES
    pipeline.cpp
    command_audit_stage.cpp
    backend.cpp
    enrolled_users.cpp
  DEPENDS
    attendant_runtime_base attendant_sim attendant_perception_attitude attendant_perception_escort
    attendant_control_gait
    attendant_control_escort attendant_io_session
    attendant_perception_people_stage attendant_perception_slammot_stage attendant_recognition_stage attendant_control_following)
