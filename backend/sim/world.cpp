#include "backend/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace attendant::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Segment& s) {
  const Eigen::Vector2d ab = s.b - s.a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - s.a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (s.a + t * ab - p).norm();
}

}  // namespace

// Separating axis test.
bool convexPolygonsOverlap(const std::vector<Eigen::Vector2d>& a,
                           const std::vector<Eigen::Vector2d>& b) {
  for (const auto* polygon : {&a, &b}) {
    for (std::size_t i = 0; i < polygon->size(); ++i) {
      const Eigen::Vector2d edge = (*polygon)[(i + 1) % polygon->size()] - (*polygon)[i];
      const Eigen::Vector2d axis(-edge.y(), edge.x());
      double min_a = std::numeric_limits<double>::max(), max_a = -min_a;
      double min_b = min_a, max_b = -min_a;
      for (const auto& p : a) {
        min_a = std::min(min_a, p.dot(axis));
        max_a = std::max(max_a, p.dot(axis));
      }
      for (const auto& p : b) {
        min_b = std::min(min_b, p.dot(axis));
        max_b = std::max(max_b, p.dot(axis));
      }
      if (max_a < min_b || max_b < min_a) return false;
    }
  }
  return true;
}

std::vector<Eigen::Vector2d> rectangleCorners(const Eigen::Vector2d& center, double yaw,
                                              double length, double width) {
  const Eigen::Vector2d forward(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const Eigen::Vector2d hl = 0.5 * length * forward;
  const Eigen::Vector2d hw = 0.5 * width * left;
  return {center - hl - hw, center + hl - hw, center + hl + hw, center - hl + hw};
}

World::World(const Scenario& scenario) : floor_(scenario.floor) {
  for (std::size_t i = 0; i < scenario.walls.size(); ++i) {
    const Wall& wall = scenario.walls[i];
    const Eigen::Vector2d along = wall.to - wall.from;
    const double length = along.norm();
    if (length <= 0.0) continue;
    const double yaw = std::atan2(along.y(), along.x());
    // Walls are extended by half their thickness so corners close.
    addOutline(
        rectangleCorners(0.5 * (wall.from + wall.to), yaw, length + wall.thickness, wall.thickness),
        "wall_" + std::to_string(i + 1));
  }
  for (const BoxObstacle& box : scenario.boxes) {
    addOutline(rectangleCorners(box.center, box.yaw, box.size.x(), box.size.y()), box.name);
  }
}

void World::addOutline(const std::vector<Eigen::Vector2d>& corners, const std::string& name) {
  const int index = static_cast<int>(obstacle_names_.size());
  obstacle_names_.push_back(name);
  outlines_.push_back(corners);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    segments_.push_back({corners[i], corners[(i + 1) % corners.size()], index});
  }
}

const FloorRegion* World::floorAt(const Eigen::Vector2d& point) const {
  for (auto it = floor_.rbegin(); it != floor_.rend(); ++it) {
    if ((point.array() >= it->min.array()).all() && (point.array() <= it->max.array()).all()) {
      return &*it;
    }
  }
  return nullptr;
}

int World::obstacleOverlapping(const std::vector<Eigen::Vector2d>& polygon) const {
  for (std::size_t i = 0; i < outlines_.size(); ++i) {
    if (convexPolygonsOverlap(polygon, outlines_[i])) return static_cast<int>(i);
  }
  return -1;
}

double World::clearance(const Eigen::Vector2d& point) const {
  double best = std::numeric_limits<double>::max();
  for (const Segment& segment : segments_)
    best = std::min(best, pointSegmentDistance(point, segment));
  return best;
}

double castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
               const std::vector<Segment>& segments, const std::vector<Circle>& circles,
               double max_range) {
  double best = max_range;
  for (const Segment& s : segments) {
    // origin + t d = a + u (b - a)
    const Eigen::Vector2d e = s.b - s.a;
    const double denominator = cross(direction, e);
    if (std::abs(denominator) < 1e-12) continue;
    const Eigen::Vector2d w = s.a - origin;
    const double t = cross(w, e) / denominator;
    const double u = cross(w, direction) / denominator;
    if (t > 0.0 && t < best && u >= 0.0 && u <= 1.0) best = t;
  }
  for (const Circle& c : circles) {
    const Eigen::Vector2d m = origin - c.center;
    const double b = m.dot(direction);
    const double cc = m.squaredNorm() - c.radius * c.radius;
    const double discriminant = b * b - cc;
    if (discriminant < 0.0) continue;
    const double t = -b - std::sqrt(discriminant);  // the near intersection
    if (t > 0.0 && t < best) best = t;
  }
  return best;
}

}  // namespace attendant::sim
