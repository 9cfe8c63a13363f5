// A smoothed map for scan matching: a Gaussian of the Euclidean distance to the
// nearest occupied cell (Thrun's likelihood field), with a max-pooled copy that
// bounds it over blocks of translations (Olson 2009, multi-resolution
// correlative matching), and the distance itself for Gauss-Newton refinement
// (its gradient keeps its size near a wall, where the Gaussian's flattens).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "backend/perception/slammot/occupancy_grid.h"

namespace attendant::perception {

// Built from an OccupancyGrid over a box of it; immutable afterwards, so a
// const field may be shared between threads.
class LikelihoodField {
 public:
  LikelihoodField() = default;

  // sigma (m): width of the Gaussian; block: side (cells) of the max-pooled
  // level. Cells are those of `grid` inside [lo, hi] (map frame, m).
  void build(const OccupancyGrid& grid, double sigma, int block, const Eigen::Vector2d& lo,
             const Eigen::Vector2d& hi);
  void build(const OccupancyGrid& grid, double sigma, int block);

  bool empty() const { return width_ == 0; }
  double resolution() const { return resolution_; }
  int block() const { return block_; }
  // Continuous cell coordinates of a map-frame point (cell centres at integers).
  Eigen::Vector2d toCell(const Eigen::Vector2d& p) const {
    return (p - origin_) / resolution_ - Eigen::Vector2d(0.5, 0.5);
  }
  // Field value of a cell, 0 outside.
  float at(int ix, int iy) const {
    return (ix >= 0 && iy >= 0 && ix < width_ && iy < height_)
               ? fine_[static_cast<std::size_t>(iy) * width_ + ix]
               : 0.0f;
  }
  // max over at(ix + a, iy + b), 0 <= a, b < block.
  float blockMax(int ix, int iy) const {
    return (ix >= 0 && iy >= 0 && ix < width_ && iy < height_)
               ? coarse_[static_cast<std::size_t>(iy) * width_ + ix]
               : 0.0f;
  }
  // Bilinear interpolation at a map-frame point and its gradient (per metre).
  double interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const;
  // Distance (m) to the nearest occupied cell centre, bilinearly interpolated,
  // and its gradient; capped at 4 sigma (where the field is 0), also outside.
  double distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const;
  double sigma() const { return sigma_; }

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // lower-left corner of cell (0, 0)
  double resolution_ = 0.05;
  int width_ = 0;
  int height_ = 0;
  int block_ = 1;
  double sigma_ = 0.1;
  float max_distance_ = 0.4f;  // m, 4 sigma
  std::vector<float> fine_;
  std::vector<float> distance_;
  std::vector<float> coarse_;
};

}  // namespace attendant::perception
