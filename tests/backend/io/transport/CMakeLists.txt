attendant_test(test_io_transport
  SOURCES
    curve_certificate_test.cpp
    remote_server_test.cpp
    dead_man_test.cpp
    telemetry_queue_test.cpp
    remote_source_test.cpp
  DEPENDS attendant_io_transport
  LABELS backend)
