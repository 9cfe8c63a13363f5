// Converters of the SLAM messages (slam_msgs.h <-> proto/attendant/slam.proto
// and foxglove.Grid) and their ProtoOf entries.
#pragma once

#include "attendant/slam.pb.h"
#include "backend/msgs/convert.h"
#include "backend/msgs/slam_msgs.h"
#include "foxglove/Grid.pb.h"

namespace attendant::msg {

ATTENDANT_PROTO_OF(MapPose, ::attendant::MapPose);
ATTENDANT_PROTO_OF(OccupancyMap, ::foxglove::Grid);

}  // namespace attendant::msg
