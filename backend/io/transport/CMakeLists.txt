# Remote operation over ZeroMQ: CURVE certificates, ZAP authentication,
# telemetry publisher, request server with the dead-man motion lease, client.
find_package(cppzmq REQUIRED)
find_package(Threads REQUIRED)

attendant_module(attendant_io_transport
  SOURCES
    endpoint.cpp
    curve_certificate.cpp
    zap_handler.cpp
    lease_book.cpp
    remote_lease_stage.cpp
    telemetry_queue.cpp
    telemetry_publisher.cpp
    remote_server.cpp
    remote_client.cpp
    remote_operation.cpp
    remote_source.cpp
  DEPENDS
    attendant_runtime cppzmq Threads::Threads)
