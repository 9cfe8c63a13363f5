#include "backend/perception/slammot/moving_object_detector.h"

#include <cmath>

namespace attendant::perception {

bool MovingObjectDetector::unexplained(const OccupancyGrid& map,
                                       const Eigen::Vector2d& point) const {
  const Eigen::Vector2i c = map.worldToCell(point);
  if (!map.inside(c.x(), c.y())) return false;
  if (map.logOdds(c.x(), c.y()) > options_.free_log_odds) return false;
  const int r = static_cast<int>(std::ceil(options_.clearance / map.resolution()));
  const int r2 = r * r;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy > r2) continue;
      if (map.state(c.x() + dx, c.y() + dy) == CellState::kOccupied) return false;
    }
  }
  return true;
}

MovingObjectCandidates MovingObjectDetector::detect(const OccupancyGrid& map,
                                                    const std::vector<Eigen::Vector2d>& points,
                                                    const std::vector<int>& beams,
                                                    const Pose2D& pose) const {
  MovingObjectCandidates out;
  const std::size_t n = points.size();
  std::vector<Eigen::Vector2d> world(n);
  for (std::size_t i = 0; i < n; ++i) world[i] = pose.transformPoint(points[i]);
  auto beam = [&](std::size_t i) { return i < beams.size() ? beams[i] : static_cast<int>(i); };
  const double gap2 = options_.segment_gap * options_.segment_gap;
  for (std::size_t first = 0; first < n;) {
    // The segment [first, end): neighbouring beams (a no-return beam between
    // them allowed) whose endpoints are close.
    std::size_t end = first + 1;
    while (end < n && beam(end) - beam(end - 1) <= 2 &&
           (world[end] - world[end - 1]).squaredNorm() <= gap2) {
      ++end;
    }
    bool moving = (world[end - 1] - world[first]).norm() <= options_.max_size;
    for (std::size_t i = first; moving && i < end; ++i) moving = unexplained(map, world[i]);
    for (std::size_t i = first; moving && i < end; ++i) {
      out.points.push_back(world[i]);
      out.beams.push_back(beam(i));
    }
    first = end;
  }
  return out;
}

}  // namespace attendant::perception
