// Converters between native messages and their protobuf schema, and the
// ProtoOf trait that names each native message's schema type.
#pragma once

#include <google/protobuf/timestamp.pb.h>

#include "attendant/diagnostics.pb.h"
#include "attendant/perception.pb.h"
#include "attendant/sensors.pb.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/msgs/sensor_msgs.h"
#include "foxglove/LaserScan.pb.h"
#include "foxglove/RawImage.pb.h"

namespace attendant::msg {

template <typename Native>
struct ProtoOf;  // specialised below for every native message

// Declares a native message's schema type and its two converters; every
// *_convert.h uses it for its own messages.
#define ATTENDANT_PROTO_OF(NATIVE, PROTO)     \
  template <>                                 \
  struct ProtoOf<NATIVE> {                    \
    using type = PROTO;                       \
  };                                          \
  void toProto(const NATIVE& in, PROTO* out); \
  NATIVE fromProto(const PROTO& in)

ATTENDANT_PROTO_OF(RawImage, ::foxglove::RawImage);
ATTENDANT_PROTO_OF(LaserScan, ::foxglove::LaserScan);
ATTENDANT_PROTO_OF(Imu, ::attendant::Imu);
ATTENDANT_PROTO_OF(HandForce, ::attendant::HandForce);
ATTENDANT_PROTO_OF(Odometry, ::attendant::Odometry);
ATTENDANT_PROTO_OF(BaseVelocity, ::attendant::BaseVelocity);
ATTENDANT_PROTO_OF(Skeletons, ::attendant::Skeletons);
ATTENDANT_PROTO_OF(GroundTruth, ::attendant::GroundTruth);
ATTENDANT_PROTO_OF(Command, ::attendant::Command);
ATTENDANT_PROTO_OF(CommandReply, ::attendant::CommandReply);
ATTENDANT_PROTO_OF(BehaviorState, ::attendant::BehaviorState);
ATTENDANT_PROTO_OF(Speech, ::attendant::Speech);
ATTENDANT_PROTO_OF(Event, ::attendant::Event);
ATTENDANT_PROTO_OF(Diagnostics, ::attendant::Diagnostics);
ATTENDANT_PROTO_OF(AttitudeMonitor, ::attendant::AttitudeMonitor);

void toProto(Stamp in, ::google::protobuf::Timestamp* out);
Stamp fromProto(const ::google::protobuf::Timestamp& in);
void toProto(const Eigen::Vector3d& in, ::foxglove::Vector3* out);
Eigen::Vector3d fromProto(const ::foxglove::Vector3& in);
void toProto(const Eigen::Isometry3d& in, ::foxglove::Pose* out);
Eigen::Isometry3d fromProto(const ::foxglove::Pose& in);

}  // namespace attendant::msg
