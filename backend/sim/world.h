// The static world in the plane: walls and boxes as outlines for ray casts
// and collision tests, floor regions for terrain.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "backend/sim/scenario.h"

namespace attendant::sim {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  int obstacle = -1;  // index into World::obstacleNames()
};

struct Circle {
  Eigen::Vector2d center;
  double radius = 0.0;
};

// Immutable after construction; safe to share between threads.
class World {
 public:
  explicit World(const Scenario& scenario);

  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<std::string>& obstacleNames() const { return obstacle_names_; }
  // The floor region under a point (the last listed region wins where they
  // overlap); nullptr on plain even floor.
  const FloorRegion* floorAt(const Eigen::Vector2d& point) const;
  // The obstacle a convex polygon (world frame, counter-clockwise) overlaps,
  // or -1. Used for the wheelchair and the robot footprint.
  int obstacleOverlapping(const std::vector<Eigen::Vector2d>& polygon) const;
  // Distance from `point` to the nearest obstacle outline.
  double clearance(const Eigen::Vector2d& point) const;

 private:
  void addOutline(const std::vector<Eigen::Vector2d>& corners, const std::string& name);

  std::vector<Segment> segments_;
  std::vector<std::vector<Eigen::Vector2d>> outlines_;  // per obstacle, closed polygon
  std::vector<std::string> obstacle_names_;
  std::vector<FloorRegion> floor_;
};

// Distance along a unit ray from `origin` to the first segment or circle hit,
// or `max_range` if nothing is hit closer.
double castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
               const std::vector<Segment>& segments, const std::vector<Circle>& circles,
               double max_range);

// Whether two convex polygons (counter-clockwise corners) overlap.
bool convexPolygonsOverlap(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b);

// The four corners, counter-clockwise, of a rectangle of `length` x `width`
// centred at `center` with heading `yaw`.
std::vector<Eigen::Vector2d> rectangleCorners(const Eigen::Vector2d& center, double yaw,
                                              double length, double width);

}  // namespace attendant::sim
