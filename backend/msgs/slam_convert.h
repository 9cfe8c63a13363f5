// Converters of the SLAM messages (slam_msgs.h <-> proto/attendant/slam.proto
// and foxglove.Grid) and their ProtoOf entries.
#pragma once

#include "attendant/slam.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/slam_msgs.h"
#include "foxglove/Grid.pb.h"

namespace attendant::msg {

#define ATTENDANT_SLAM_PROTO_OF(NATIVE, PROTO) \
  template <>                                  \
  struct ProtoOf<NATIVE> {                     \
    using type = PROTO;                        \
  };                                           \
  void toProto(const NATIVE& in, PROTO* out);  \
  NATIVE fromProto(const PROTO& in)

ATTENDANT_SLAM_PROTO_OF(MapPose, ::attendant::MapPose);
ATTENDANT_SLAM_PROTO_OF(OccupancyMap, ::foxglove::Grid);

#undef ATTENDANT_SLAM_PROTO_OF

}  // namespace attendant::msg
