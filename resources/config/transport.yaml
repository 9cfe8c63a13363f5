# Tunables of remote operation (backend/io/transport): same format as default.yaml.
#
# A remote console connects over ZeroMQ: telemetry on a PUB socket, requests on
# a ROUTER socket, both CURVE-encrypted when keys are given. Motion commands
# need the motion lease, kept alive by heartbeats (dead-man).

transport:
  lease_timeout:
    type: double
    default: 0.3
    unit: s
    min: 0.05
    max: 5.0
    doc: Simulated time without a heartbeat after which the lease lapses and the robot stops.
    live: false
  reply_timeout:
    type: double
    default: 2.0
    unit: s
    min: 0.05
    max: 30.0
    doc: Wall time a command request waits for the behaviour's reply before an error reply.
    live: false
  queue_capacity:
    type: int
    default: 256
    unit: "1"
    min: 8
    max: 65536
    doc: Light telemetry messages waiting for the publisher thread before the oldest is dropped.
    live: false
  send_hwm:
    type: int
    default: 200
    unit: "1"
    min: 1
    max: 100000
    doc: ZeroMQ send high-water mark per subscriber; beyond it messages to that subscriber drop.
    live: false
  max_message_size:
    type: int
    default: 65536
    unit: B
    min: 1024
    max: 67108864
    doc: Largest request frame accepted on the command socket; larger ones close the peer.
    live: false
  heartbeat_period:
    type: double
    default: 0.1
    unit: s
    min: 0.01
    max: 1.0
    doc: "Remote console: wall time between heartbeats that keep its motion lease (well below lease_timeout)."
    live: false
  link_timeout:
    type: double
    default: 1.0
    unit: s
    min: 0.1
    max: 30.0
    doc: "Remote console: wall time without telemetry after which the link counts as lost (views freeze, commands off)."
    live: false
  connect_timeout:
    type: double
    default: 3.0
    unit: s
    min: 0.1
    max: 60.0
    doc: "Remote console: wall time to wait for the backend's answer to the first request (describe) when connecting."
    live: false
