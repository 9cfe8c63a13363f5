// The topics of SLAMMOT's mapping part, kept out of topics.h so that only
// the modules that use them include their messages. They are in the topic
// registry like every other topic.
#pragma once

#include "backend/msgs/slam_msgs.h"
#include "backend/msgs/topics.h"

namespace attendant::topics {

inline constexpr Topic<msg::MapPose> kMapPose{"/slam/pose"};
inline constexpr Topic<msg::OccupancyMap> kMap{"/slam/map"};

}  // namespace attendant::topics
