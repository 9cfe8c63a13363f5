#include "backend/control/following/recent_obstacles.h"

#include <cmath>

namespace attendant::control {

std::vector<Eigen::Vector2d> scanReturnsInOdom(const Pose2D& robot, const msg::LaserScan& scan) {
  std::vector<Eigen::Vector2d> returns;
  if (scan.ranges.size() < 2) return returns;
  const Pose2D sensor = robot.compose(toPose2D(scan.sensor_pose));
  const double step =
      (scan.end_angle - scan.start_angle) / static_cast<double>(scan.ranges.size() - 1);
  returns.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(r > 0.0)) continue;
    const double a = scan.start_angle + step * static_cast<double>(i);
    returns.push_back(sensor.transformPoint({r * std::cos(a), r * std::sin(a)}));
  }
  return returns;
}

void RecentObstacles::add(Stamp stamp, const Pose2D& robot, const msg::LaserScan& scan) {
  for (const Eigen::Vector2d& p : scanReturnsInOdom(robot, scan)) {
    // 2^31 cells per axis: +-10^8 m at 0.1 m.
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / options_.cell_size));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / options_.cell_size));
    const std::int64_t key = (ix << 32) ^ (iy & 0xffffffffLL);
    auto [it, fresh] = cells_.try_emplace(key);
    if (fresh) it->second.first = stamp;
    it->second.last = stamp;
    it->second.point = p;
  }
  const Duration memory = Duration::seconds(options_.memory);
  for (auto it = cells_.begin(); it != cells_.end();) {
    it = stamp - it->second.last > memory ? cells_.erase(it) : std::next(it);
  }
}

std::vector<Eigen::Vector2d> RecentObstacles::points() const {
  std::vector<Eigen::Vector2d> out;
  const Duration persistence = Duration::seconds(options_.min_persistence);
  for (const auto& [key, cell] : cells_) {
    if (cell.last - cell.first >= persistence) out.push_back(cell.point);
  }
  return out;
}

}  // namespace attendant::control
