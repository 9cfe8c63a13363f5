attendant_module(attendant_control_escort
  SOURCES
    escort_state_machine.cpp
    escort_state_graph.cpp
    escort_stage.cpp
  DEPENDS
    attendant_runtime_base)
