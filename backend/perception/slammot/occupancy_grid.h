// A 2D log-odds occupancy grid (Moravec and Elfes; Thrun et al., Probabilistic
// Robotics ch. 9) in the map frame, growing on demand as scans reach outside it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/sensor_msgs.h"

namespace attendant::perception {

// Inverse sensor model and cell-state thresholds of the grid.
struct OccupancyGridOptions {
  double resolution = 0.05;       // m per cell
  double log_odds_hit = 0.85;     // added to the endpoint cell of a return
  double log_odds_miss = -0.4;    // added to every cell a beam passes through
  double log_odds_min = -2.0;     // clamp, so a cell can change its mind quickly
  double log_odds_max = 3.5;      // clamp
  double occupied_thresh = 0.65;  // probability above which a cell is occupied
  double free_thresh = 0.196;     // probability below which a cell is free
  double max_range = 30.0;        // m; longer readings are treated as no return
  double min_range = 0.05;        // m; shorter readings are treated as no return
};

enum class CellState : std::uint8_t { kUnknown, kFree, kOccupied };

// Visits the cells of the Bresenham line from (x0, y0) to (x1, y1), both ends
// included, in order; stops early when `visit` returns false.
void bresenhamLine(int x0, int y0, int x1, int y1, const std::function<bool(int, int)>& visit);

// The returns of a scan as points (m) in the frame the scan's sensor_pose is
// given in (the base frame), skipping no-return beams; `beams` (optional)
// receives the beam index of each point.
std::vector<Eigen::Vector2d> scanToPoints(const msg::LaserScan& scan, double min_range,
                                          double max_range, std::vector<int>* beams = nullptr);

// Log-odds grid. Cell (0, 0) is the lower-left one; its lower-left corner is
// origin(). Not thread-safe; a const grid may be read from several threads.
class OccupancyGrid {
 public:
  explicit OccupancyGrid(const OccupancyGridOptions& options = {});

  const OccupancyGridOptions& options() const { return options_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return options_.resolution; }
  Eigen::Vector2d origin() const { return origin_; }  // m, map frame
  bool empty() const { return width_ == 0; }

  // Grows the grid (keeping its contents) so that the box is inside it.
  void ensureContains(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
  // Resets to a fixed size, all cells unknown.
  void reset(const Eigen::Vector2d& origin, int width, int height);

  Eigen::Vector2i worldToCell(const Eigen::Vector2d& p) const;
  Eigen::Vector2d cellCenter(int ix, int iy) const;
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }

  // Log-odds of a cell; 0 (unknown) outside the grid.
  float logOdds(int ix, int iy) const;
  void setLogOdds(int ix, int iy, float value);
  double probability(int ix, int iy) const;
  CellState state(int ix, int iy) const;
  // Adds `delta` to a cell with clamping. The cell must be inside.
  void addLogOdds(int ix, int iy, double delta);

  // Integrates one scan taken at `robot_pose` (map frame). Beams whose index
  // is in `no_hit_beams` (sorted) free the cells before their endpoint but do
  // not mark it: what they hit is not part of the static map, the space the
  // beam crossed is free all the same.
  void integrateScan(const msg::LaserScan& scan, const Pose2D& robot_pose,
                     const std::vector<int>& no_hit_beams = {});
  // Integrates returns given as map-frame endpoints seen from `sensor` (map
  // frame); `free_only` endpoints only free the cells before them.
  void integratePoints(const Eigen::Vector2d& sensor, const std::vector<Eigen::Vector2d>& ends,
                       const std::vector<Eigen::Vector2d>& free_only = {});

  const std::vector<float>& cells() const { return cells_; }

 private:
  OccupancyGridOptions options_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  std::vector<float> cells_;  // row-major, row iy, log-odds
  double occupied_log_odds_;  // thresholds of options_ in log-odds
  double free_log_odds_;
};

}  // namespace attendant::perception
