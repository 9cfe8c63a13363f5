// Moving-object candidates: scan returns the static map does not explain.
// A return is unexplained when its endpoint falls in a cell the map knows to
// be free with high confidence and no occupied cell is near it (so wall
// returns blurred by pose error are not candidates). Candidates are whole
// scan segments (consecutive returns without a gap), all unexplained and no
// larger than a person or two: a segment that also has explained returns is
// a wall the map has partly lost (grazing beams free the cells of walls
// they pass close to), and withholding its returns from the map would make
// the hole permanent.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/perception/slammot/occupancy_grid.h"

namespace attendant::perception {

struct MovingObjectOptions {
  double free_log_odds = -1.2;  // endpoint cell log-odds at or below this counts as known free
  double clearance = 0.25;      // m; no occupied cell within this distance of the endpoint
  double segment_gap = 0.3;     // m; consecutive returns further apart start a new segment
  double max_size = 1.2;        // m; longer segments (first to last return) are static
};

struct MovingObjectCandidates {
  std::vector<Eigen::Vector2d> points;  // map frame, m
  std::vector<int> beams;               // beam index in the scan of each point, ascending
};

// Stateless; thread-safe for concurrent const use.
class MovingObjectDetector {
 public:
  explicit MovingObjectDetector(const MovingObjectOptions& options = {}) : options_(options) {}

  // points: returns in the base frame, in beam order, with their beam
  // indices; pose: the matched base pose in the map frame.
  MovingObjectCandidates detect(const OccupancyGrid& map,
                                const std::vector<Eigen::Vector2d>& points,
                                const std::vector<int>& beams, const Pose2D& pose) const;

  // True if a map-frame point is unexplained by the map.
  bool unexplained(const OccupancyGrid& map, const Eigen::Vector2d& point) const;

 private:
  MovingObjectOptions options_;
};

}  // namespace attendant::perception
