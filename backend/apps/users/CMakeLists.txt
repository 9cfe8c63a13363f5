# attendant-users: the users of an enrollment store, from the command line.
attendant_module(attendant_users_cli
  SOURCES
    users_cli.cpp
  DEPENDS
    attendant_recognition_enrollment attendant_sim CLI11::CLI11)

add_executable(attendant-users attendant_users_main.cpp)
target_link_libraries(attendant-users PRIVATE attendant_users_cli)
