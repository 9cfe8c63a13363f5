#include "backend/perception/slammot/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace attendant::perception {
namespace {

double logOddsOf(double p) { return std::log(p / (1.0 - p)); }

}  // namespace

void bresenhamLine(int x0, int y0, int x1, int y1, const std::function<bool(int, int)>& visit) {
  const int dx = std::abs(x1 - x0);
  const int dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  int x = x0;
  int y = y0;
  while (true) {
    if (!visit(x, y)) return;
    if (x == x1 && y == y1) return;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
}

std::vector<Eigen::Vector2d> scanToPoints(const msg::LaserScan& scan, double min_range,
                                          double max_range, std::vector<int>* beams) {
  std::vector<Eigen::Vector2d> points;
  if (beams) beams->clear();
  const std::size_t n = scan.ranges.size();
  if (n == 0) return points;
  const double step = n > 1 ? (scan.end_angle - scan.start_angle) / static_cast<double>(n - 1) : 0;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (!(r >= min_range && r <= max_range)) continue;
    const double a = scan.start_angle + step * static_cast<double>(i);
    const Eigen::Vector3d p =
        scan.sensor_pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0);
    points.emplace_back(p.x(), p.y());
    if (beams) beams->push_back(static_cast<int>(i));
  }
  return points;
}

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options)
    : options_(options),
      occupied_log_odds_(logOddsOf(options.occupied_thresh)),
      free_log_odds_(logOddsOf(options.free_thresh)) {}

void OccupancyGrid::reset(const Eigen::Vector2d& origin, int width, int height) {
  origin_ = origin;
  width_ = std::max(0, width);
  height_ = std::max(0, height);
  cells_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
}

void OccupancyGrid::ensureContains(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double res = options_.resolution;
  // Grow in chunks so a robot driving along an edge does not reallocate every scan.
  const double margin = 5.0;
  if (empty()) {
    const Eigen::Vector2d o = ((lo.array() - margin) / res).floor() * res;
    const Eigen::Vector2d e = ((hi.array() + margin) / res).ceil() * res;
    reset(o, static_cast<int>(std::lround((e.x() - o.x()) / res)),
          static_cast<int>(std::lround((e.y() - o.y()) / res)));
    return;
  }
  const Eigen::Vector2i c_lo = worldToCell(lo);
  const Eigen::Vector2i c_hi = worldToCell(hi);
  if (inside(c_lo.x(), c_lo.y()) && inside(c_hi.x(), c_hi.y())) return;
  const int grow = static_cast<int>(std::ceil(margin / res));
  const int add_left = c_lo.x() < 0 ? -c_lo.x() + grow : 0;
  const int add_bottom = c_lo.y() < 0 ? -c_lo.y() + grow : 0;
  const int add_right = c_hi.x() >= width_ ? c_hi.x() - width_ + 1 + grow : 0;
  const int add_top = c_hi.y() >= height_ ? c_hi.y() - height_ + 1 + grow : 0;
  const int w = width_ + add_left + add_right;
  const int h = height_ + add_bottom + add_top;
  std::vector<float> grown(static_cast<std::size_t>(w) * h, 0.0f);
  for (int iy = 0; iy < height_; ++iy) {
    std::copy_n(cells_.begin() + static_cast<std::ptrdiff_t>(iy) * width_, width_,
                grown.begin() + static_cast<std::ptrdiff_t>(iy + add_bottom) * w + add_left);
  }
  cells_.swap(grown);
  origin_ -= Eigen::Vector2d(add_left * res, add_bottom * res);
  width_ = w;
  height_ = h;
}

Eigen::Vector2i OccupancyGrid::worldToCell(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / options_.resolution)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / options_.resolution))};
}

Eigen::Vector2d OccupancyGrid::cellCenter(int ix, int iy) const {
  return origin_ + options_.resolution * Eigen::Vector2d(ix + 0.5, iy + 0.5);
}

float OccupancyGrid::logOdds(int ix, int iy) const {
  if (!inside(ix, iy)) return 0.0f;
  return cells_[static_cast<std::size_t>(iy) * width_ + ix];
}

void OccupancyGrid::setLogOdds(int ix, int iy, float value) {
  if (inside(ix, iy)) cells_[static_cast<std::size_t>(iy) * width_ + ix] = value;
}

double OccupancyGrid::probability(int ix, int iy) const {
  return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(logOdds(ix, iy))));
}

CellState OccupancyGrid::state(int ix, int iy) const {
  const double l = logOdds(ix, iy);
  if (l > occupied_log_odds_) return CellState::kOccupied;
  if (l < free_log_odds_) return CellState::kFree;
  return CellState::kUnknown;
}

void OccupancyGrid::addLogOdds(int ix, int iy, double delta) {
  float& c = cells_[static_cast<std::size_t>(iy) * width_ + ix];
  c = static_cast<float>(
      std::clamp(static_cast<double>(c) + delta, options_.log_odds_min, options_.log_odds_max));
}

void OccupancyGrid::integratePoints(const Eigen::Vector2d& sensor,
                                    const std::vector<Eigen::Vector2d>& ends,
                                    const std::vector<Eigen::Vector2d>& free_only) {
  if (ends.empty() && free_only.empty()) return;
  Eigen::Vector2d lo = sensor;
  Eigen::Vector2d hi = sensor;
  for (const auto* list : {&ends, &free_only}) {
    for (const auto& e : *list) {
      lo = lo.cwiseMin(e);
      hi = hi.cwiseMax(e);
    }
  }
  ensureContains(lo, hi);
  const Eigen::Vector2i s = worldToCell(sensor);
  for (const auto* list : {&ends, &free_only}) {
    for (const auto& e : *list) {
      const Eigen::Vector2i c = worldToCell(e);
      // Free along the ray up to, not including, the endpoint cell.
      bresenhamLine(s.x(), s.y(), c.x(), c.y(), [&](int x, int y) {
        if (x == c.x() && y == c.y()) return false;
        addLogOdds(x, y, options_.log_odds_miss);
        return true;
      });
    }
  }
  // Hits after all misses so a wall grazed by neighbouring beams stays occupied.
  for (const auto& e : ends) {
    const Eigen::Vector2i c = worldToCell(e);
    addLogOdds(c.x(), c.y(), options_.log_odds_hit);
  }
}

void OccupancyGrid::integrateScan(const msg::LaserScan& scan, const Pose2D& robot_pose,
                                  const std::vector<int>& no_hit_beams) {
  std::vector<int> beams;
  const std::vector<Eigen::Vector2d> local =
      scanToPoints(scan, options_.min_range, options_.max_range, &beams);
  std::vector<Eigen::Vector2d> ends;
  std::vector<Eigen::Vector2d> free_only;
  ends.reserve(local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    const bool hit = !std::binary_search(no_hit_beams.begin(), no_hit_beams.end(), beams[i]);
    (hit ? ends : free_only).push_back(robot_pose.transformPoint(local[i]));
  }
  const Eigen::Vector3d t = scan.sensor_pose.translation();
  integratePoints(robot_pose.transformPoint(Eigen::Vector2d(t.x(), t.y())), ends, free_only);
}

}  // namespace attendant::perception
