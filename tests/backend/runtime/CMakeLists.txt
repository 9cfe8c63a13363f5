attendant_test(test_runtime
  SOURCES
    bus_test.cpp
    mailbox_test.cpp
    rate_scheduler_test.cpp
    latency_stats_test.cpp
    pipeline_test.cpp
    backend_test.cpp
    backend_restart_test.cpp
    odometry_history_test.cpp
  DEPENDS attendant_runtime
  LABELS backend)
