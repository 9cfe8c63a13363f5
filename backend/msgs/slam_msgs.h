// Native messages of SLAMMOT's mapping part. Converters in slam_convert.h;
// MapPose's schema in proto/attendant/slam.proto, OccupancyMap is published
// as foxglove.Grid (one INT8 field "occupancy").
#pragma once

#include <cstdint>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/header.h"

namespace attendant::msg {

struct MapPose {
  Header header;    // frame_id "map"; stamp of the scan
  Pose2D pose;      // base in the map
  Pose2D odometry;  // base in odom at the scan's time
  bool matched = false;
  double match_score = 0.0;  // 1
  std::uint32_t scans = 0;
  bool localising = false;
};

// An occupancy grid in the ROS map convention: row-major from the origin
// cell, x along columns; -1 unknown, 0 free .. 100 occupied.
struct OccupancyMap {
  Header header;             // frame_id "map"
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // m, map frame, the corner of cell (0, 0)
  double origin_y = 0.0;     // m
  std::uint32_t width = 0;   // cells
  std::uint32_t height = 0;  // cells
  std::vector<std::int8_t> cells;
};

}  // namespace attendant::msg
