#include "backend/perception/slammot/scan_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace attendant::perception {

// The prior as the matcher uses it: mean and inverse variances.
struct ScanMatcher::Prior {
  Pose2D pose;
  PriorSigma sigma;
  double info_xy = 0.0;   // 1 / sigma.xy^2
  double info_yaw = 0.0;  // 1 / sigma.yaw^2

  // Negative log-density (up to a constant) of an offset from the mean.
  double penalty(double dx, double dy, double dyaw) const {
    return 0.5 * (info_xy * (dx * dx + dy * dy) + info_yaw * dyaw * dyaw);
  }
};

namespace {

struct Candidate {
  double bound;
  int yaw_index;
  int dx;  // cells, lower-left of the translation block
  int dy;
};

// Smallest |v| over the integers v in [lo, hi].
int closestToZero(int lo, int hi) { return lo > 0 ? lo : (hi < 0 ? -hi : 0); }

}  // namespace

std::vector<Eigen::Vector2d> ScanMatcher::thin(const std::vector<Eigen::Vector2d>& points,
                                               double spacing) {
  std::vector<Eigen::Vector2d> kept;
  kept.reserve(points.size());
  for (const auto& p : points) {
    if (kept.empty() || (p - kept.back()).squaredNorm() >= spacing * spacing) kept.push_back(p);
  }
  return kept;
}

double ScanMatcher::score(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& points,
                          const Pose2D& pose) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : points) sum += field.interpolate(pose.transformPoint(p), nullptr);
  return sum / static_cast<double>(points.size());
}

MatchResult ScanMatcher::match(const LikelihoodField& field,
                               const std::vector<Eigen::Vector2d>& points, const Pose2D& prior) {
  const double k = std::max(1e-6, options_.window_sigmas);
  return match(field, points, prior, {options_.linear_window / k, options_.angular_window / k});
}

MatchResult ScanMatcher::match(const LikelihoodField& field,
                               const std::vector<Eigen::Vector2d>& points, const Pose2D& prior,
                               const PriorSigma& sigma) {
  MatchResult result;
  result.pose = prior;
  const std::vector<Eigen::Vector2d> pts = thin(points, options_.point_spacing);
  if (field.empty() || pts.size() < 3) return result;
  Prior p{prior, sigma, 1.0 / std::pow(std::max(1e-6, sigma.xy), 2),
          1.0 / std::pow(std::max(1e-6, sigma.yaw), 2)};
  Pose2D pose = prior;
  if (options_.use_correlative) pose = correlativeSearch(field, pts, p, &result);
  double best = cost(field, pts, p, pose);
  if (options_.use_gauss_newton) {
    const Pose2D refined = gaussNewton(field, pts, p, pose);
    const double c = cost(field, pts, p, refined);
    if (c < best) {
      pose = refined;
      best = c;
    }
  }
  // Sanity check: a match the prior itself beats (an optimum of the rounded
  // grid objective, or a refinement that slid away) is not taken.
  if (cost(field, pts, p, prior) < best) {
    pose = prior;
    result.prior_kept = true;
  }
  result.pose = pose;
  result.score = score(field, pts, pose);
  result.accepted = result.score >= options_.min_score;
  return result;
}

double ScanMatcher::cost(const LikelihoodField& field, const std::vector<Eigen::Vector2d>& pts,
                         const Prior& prior, const Pose2D& pose) const {
  const double inv_two_var = 1.0 / (2.0 * field.sigma() * field.sigma());
  double sum = 0.0;
  for (const auto& q : pts) {
    const double d = field.distance(pose.transformPoint(q), nullptr);
    sum += 1.0 - std::exp(-d * d * inv_two_var);
  }
  return options_.point_weight * sum + prior.penalty(pose.x - prior.pose.x, pose.y - prior.pose.y,
                                                     angleDifference(pose.yaw, prior.pose.yaw));
}

SearchWindow ScanMatcher::window(const PriorSigma& sigma, double resolution) const {
  // A few prior sigmas: wide enough for the odometry's error, no wider, so
  // that a similar place further off (the next door along a corridor) cannot
  // win; at least one grid step.
  const double step = std::max(1e-4, options_.angular_step);
  return {std::clamp(options_.window_sigmas * sigma.xy, resolution,
                     std::max(resolution, options_.linear_window)),
          std::clamp(options_.window_sigmas * sigma.yaw, step,
                     std::max(step, options_.angular_window))};
}

Pose2D ScanMatcher::correlativeSearch(const LikelihoodField& field,
                                      const std::vector<Eigen::Vector2d>& pts, const Prior& prior,
                                      MatchResult* result) {
  const double res = field.resolution();
  const int block = field.block();
  const double step = std::max(1e-4, options_.angular_step);
  const SearchWindow half = window(prior.sigma, res);
  const int wc = static_cast<int>(std::ceil(half.linear / res - 1e-9));
  const int wa = static_cast<int>(std::ceil(half.angular / step - 1e-9));
  const int n_yaw = 2 * wa + 1;
  const std::size_t n = pts.size();
  const double w = options_.point_weight;
  const Pose2D& mean = prior.pose;
  // Cell of each point at each candidate yaw with zero translation offset.
  projected_.resize(static_cast<std::size_t>(n_yaw) * n);
  for (int a = 0; a < n_yaw; ++a) {
    const Pose2D pose{mean.x, mean.y, mean.yaw + (a - wa) * step};
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d c = field.toCell(pose.transformPoint(pts[i]));
      projected_[a * n + i] = {static_cast<int>(std::lround(c.x())),
                               static_cast<int>(std::lround(c.y()))};
    }
  }
  // Upper bounds of every translation block at every yaw: the max-pooled
  // score minus the smallest prior penalty inside the block.
  std::vector<Candidate> candidates;
  for (int a = 0; a < n_yaw; ++a) {
    const Eigen::Vector2i* cells = &projected_[a * n];
    const double dyaw = (a - wa) * step;
    for (int dy = -wc; dy <= wc; dy += block) {
      for (int dx = -wc; dx <= wc; dx += block) {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
          sum += field.blockMax(cells[i].x() + dx, cells[i].y() + dy);
        const int nx = closestToZero(dx, std::min(dx + block - 1, wc));
        const int ny = closestToZero(dy, std::min(dy + block - 1, wc));
        candidates.push_back({w * sum - prior.penalty(nx * res, ny * res, dyaw), a, dx, dy});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& l, const Candidate& r) { return l.bound > r.bound; });
  double best = -1e300;
  Pose2D best_pose = mean;
  int evaluated = 0;
  for (const Candidate& c : candidates) {
    if (c.bound <= best) break;
    const Eigen::Vector2i* cells = &projected_[c.yaw_index * n];
    const double dyaw = (c.yaw_index - wa) * step;
    for (int dy = c.dy; dy < c.dy + block && dy <= wc; ++dy) {
      for (int dx = c.dx; dx < c.dx + block && dx <= wc; ++dx) {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) sum += field.at(cells[i].x() + dx, cells[i].y() + dy);
        const double tx = dx * res;
        const double ty = dy * res;
        const double s = w * sum - prior.penalty(tx, ty, dyaw);
        ++evaluated;
        if (s > best) {
          best = s;
          best_pose = {mean.x + tx, mean.y + ty, normalizeAngle(mean.yaw + dyaw)};
        }
      }
    }
  }
  result->correlative_score = best;
  result->candidates_evaluated = evaluated;
  return best_pose;
}

Pose2D ScanMatcher::gaussNewton(const LikelihoodField& field,
                                const std::vector<Eigen::Vector2d>& pts, const Prior& prior,
                                const Pose2D& start) const {
  // IRLS on the distance d_i of each point to the map: the Welsch kernel
  // 1 - exp(-d^2 / 2 sigma^2) (the field) weights a point by its field value,
  // so far-off points (unmapped or moving objects) stop counting; the prior
  // adds its information, which keeps the pose from sliding along a corridor.
  const double var = field.sigma() * field.sigma();
  const double w = options_.point_weight;
  Pose2D pose = start;
  double current = cost(field, pts, prior, pose);
  for (int it = 0; it < options_.gauss_newton_iterations; ++it) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double cs = std::cos(pose.yaw);
    const double sn = std::sin(pose.yaw);
    for (const auto& q : pts) {
      Eigen::Vector2d grad;
      const double d = field.distance(pose.transformPoint(q), &grad);
      const double weight = w * std::exp(-d * d / (2.0 * var)) / var;
      const Eigen::Vector3d j(
          grad.x(), grad.y(),
          grad.x() * (-sn * q.x() - cs * q.y()) + grad.y() * (cs * q.x() - sn * q.y()));
      h += weight * j * j.transpose();
      g += weight * d * j;
    }
    h.diagonal() += Eigen::Vector3d(prior.info_xy, prior.info_xy, prior.info_yaw);
    g += Eigen::Vector3d(prior.info_xy * (pose.x - prior.pose.x),
                         prior.info_xy * (pose.y - prior.pose.y),
                         prior.info_yaw * angleDifference(pose.yaw, prior.pose.yaw));
    const Eigen::Vector3d delta = -h.ldlt().solve(g);
    if (!delta.allFinite()) break;
    // Keep steps within a cell or two: the field is only locally quadratic;
    // halve them while they do not lower the cost.
    double scale =
        std::min(1.0, 2.0 * field.resolution() / std::max(1e-12, delta.head<2>().norm()));
    scale = std::min(scale, 0.05 / std::max(1e-12, std::abs(delta.z())));
    bool improved = false;
    for (int halving = 0; halving < 4 && !improved; ++halving) {
      const Pose2D next{pose.x + scale * delta.x(), pose.y + scale * delta.y(),
                        normalizeAngle(pose.yaw + scale * delta.z())};
      const double next_cost = cost(field, pts, prior, next);
      improved = next_cost < current;
      if (improved) {
        pose = next;
        current = next_cost;
      } else {
        scale *= 0.5;
      }
    }
    if (!improved) break;
    if (scale * delta.head<2>().norm() < 1e-4 && scale * std::abs(delta.z()) < 1e-5) break;
  }
  return pose;
}

}  // namespace attendant::perception
