// What the laser saw stay put over the last few seconds (odom): walls,
// door jambs, furniture; not people walking. The search for a lost user
// needs the door jambs the robot has turned away from, which the newest
// scan (180 degrees ahead) no longer shows.
//
// Returns are binned into cells of cell_size; a cell counts as an obstacle
// once returns fell into it in scans at least min_persistence apart (a
// walking person's foot stays planted for about half a second a step:
// shorter persistences leave obstacles all along the user's path, where
// the search must go), and is forgotten when no return fell into it for
// memory seconds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/core/time.h"
#include "backend/msgs/sensor_msgs.h"

namespace attendant::control {

struct RecentObstaclesOptions {
  double cell_size = 0.1;        // m
  double min_persistence = 1.0;  // s
  double memory = 5.0;           // s
};

// The returns of `scan`, taken with the base at `robot` (odom), in odom.
std::vector<Eigen::Vector2d> scanReturnsInOdom(const Pose2D& robot, const msg::LaserScan& scan);

// Not thread-safe.
class RecentObstacles {
 public:
  explicit RecentObstacles(RecentObstaclesOptions options = {}) : options_(options) {}

  // A scan taken at `stamp` with the base at `robot` (odom); stamps must not
  // decrease.
  void add(Stamp stamp, const Pose2D& robot, const msg::LaserScan& scan);
  // One point per obstacle cell (the newest return in it), odom.
  std::vector<Eigen::Vector2d> points() const;
  void clear() { cells_.clear(); }

 private:
  struct Cell {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Stamp first;
    Stamp last;
  };
  RecentObstaclesOptions options_;
  std::unordered_map<std::int64_t, Cell> cells_;
};

}  // namespace attendant::control
