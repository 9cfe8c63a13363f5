#include "backend/perception/slammot/likelihood_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace attendant::perception {
namespace {

// Exact 1D squared distance transform (Felzenszwalb and Huttenlocher 2012):
// d[q] = min_p (q - p)^2 + f[p], via the lower envelope of parabolas. f must be
// finite (cells without an obstacle carry a large value).
void distanceTransform1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const int p = v[k];
    d[q] = double(q - p) * (q - p) + f[p];
  }
}

}  // namespace

void LikelihoodField::build(const OccupancyGrid& grid, double sigma, int block) {
  build(grid, sigma, block, grid.origin(),
        grid.origin() + grid.resolution() * Eigen::Vector2d(grid.width(), grid.height()));
}

void LikelihoodField::build(const OccupancyGrid& grid, double sigma, int block,
                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  resolution_ = grid.resolution();
  block_ = std::max(1, block);
  sigma_ = sigma;
  max_distance_ = static_cast<float>(4.0 * sigma);
  const Eigen::Vector2i c_lo = grid.worldToCell(lo).cwiseMax(Eigen::Vector2i(0, 0));
  const Eigen::Vector2i c_hi =
      grid.worldToCell(hi).cwiseMin(Eigen::Vector2i(grid.width() - 1, grid.height() - 1));
  width_ = std::max(0, c_hi.x() - c_lo.x() + 1);
  height_ = std::max(0, c_hi.y() - c_lo.y() + 1);
  if (grid.empty() || width_ == 0 || height_ == 0) {
    width_ = height_ = 0;
    fine_.clear();
    coarse_.clear();
    distance_.clear();
    return;
  }
  origin_ = grid.origin() + resolution_ * c_lo.cast<double>();
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  // Larger than any squared distance inside the box: "no obstacle".
  const double far = 4.0 * (double(width_) * width_ + double(height_) * height_) + 1.0;
  std::vector<double> dist(n, far);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      if (grid.state(ix + c_lo.x(), iy + c_lo.y()) == CellState::kOccupied) {
        dist[static_cast<std::size_t>(iy) * width_ + ix] = 0.0;
      }
    }
  }
  const int longest = std::max(width_, height_);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  // Columns, then rows: the 2D squared EDT is separable.
  f.resize(height_);
  d.resize(height_);
  for (int ix = 0; ix < width_; ++ix) {
    for (int iy = 0; iy < height_; ++iy) f[iy] = dist[static_cast<std::size_t>(iy) * width_ + ix];
    distanceTransform1d(f, d, v, z);
    for (int iy = 0; iy < height_; ++iy) dist[static_cast<std::size_t>(iy) * width_ + ix] = d[iy];
  }
  f.resize(width_);
  d.resize(width_);
  for (int iy = 0; iy < height_; ++iy) {
    std::copy_n(dist.begin() + static_cast<std::ptrdiff_t>(iy) * width_, width_, f.begin());
    distanceTransform1d(f, d, v, z);
    std::copy_n(d.begin(), width_, dist.begin() + static_cast<std::ptrdiff_t>(iy) * width_);
  }
  fine_.resize(n);
  // Squared distances are whole numbers of cells^2: tabulate the Gaussian up
  // to 4 sigma (beyond, it is below 4e-4 and taken as 0).
  const double scale = resolution_ * resolution_ / (2.0 * sigma * sigma);
  const int cutoff = static_cast<int>(std::ceil(std::pow(4.0 * sigma / resolution_, 2)));
  std::vector<float> table(static_cast<std::size_t>(cutoff) + 1);
  for (int d2 = 0; d2 <= cutoff; ++d2) table[d2] = static_cast<float>(std::exp(-d2 * scale));
  distance_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d2 = dist[i];
    fine_[i] = d2 > cutoff ? 0.0f : table[static_cast<std::size_t>(std::lround(d2))];
    distance_[i] = d2 > cutoff
                       ? max_distance_
                       : std::min(max_distance_, static_cast<float>(std::sqrt(d2) * resolution_));
  }
  // Max over the block anchored at the lower-left: rows, then columns.
  std::vector<float> rows(n);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      float m = 0.0f;
      for (int a = 0; a < block_ && ix + a < width_; ++a) {
        m = std::max(m, fine_[static_cast<std::size_t>(iy) * width_ + ix + a]);
      }
      rows[static_cast<std::size_t>(iy) * width_ + ix] = m;
    }
  }
  coarse_.resize(n);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      float m = 0.0f;
      for (int b = 0; b < block_ && iy + b < height_; ++b) {
        m = std::max(m, rows[static_cast<std::size_t>(iy + b) * width_ + ix]);
      }
      coarse_[static_cast<std::size_t>(iy) * width_ + ix] = m;
    }
  }
}

namespace {

// Bilinear interpolation of `value(ix, iy)` at continuous cell coordinates c,
// with the gradient per cell.
template <typename Value>
double bilinear(const Eigen::Vector2d& c, const Value& value, Eigen::Vector2d* gradient) {
  const int x0 = static_cast<int>(std::floor(c.x()));
  const int y0 = static_cast<int>(std::floor(c.y()));
  const double fx = c.x() - x0;
  const double fy = c.y() - y0;
  const double v00 = value(x0, y0), v10 = value(x0 + 1, y0), v01 = value(x0, y0 + 1),
               v11 = value(x0 + 1, y0 + 1);
  if (gradient) {
    gradient->x() = (v10 - v00) * (1 - fy) + (v11 - v01) * fy;
    gradient->y() = (v01 - v00) * (1 - fx) + (v11 - v10) * fx;
  }
  return (v00 * (1 - fx) + v10 * fx) * (1 - fy) + (v01 * (1 - fx) + v11 * fx) * fy;
}

}  // namespace

double LikelihoodField::distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  auto value = [this](int ix, int iy) {
    return (ix >= 0 && iy >= 0 && ix < width_ && iy < height_)
               ? distance_[static_cast<std::size_t>(iy) * width_ + ix]
               : max_distance_;
  };
  const double d = bilinear(toCell(p), value, gradient);
  if (gradient) *gradient /= resolution_;
  return d;
}

double LikelihoodField::interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  const double v = bilinear(
      toCell(p), [this](int ix, int iy) { return at(ix, iy); }, gradient);
  if (gradient) *gradient /= resolution_;
  return v;
}

}  // namespace attendant::perception
