#include "backend/perception/slammot/trajectory_error.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace attendant::perception {
namespace {

struct RigidTransform2D {
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();

  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return rotation * p + translation; }
};

// The rotation and translation minimising the summed squared distance of
// the first n estimated positions to the true ones (Umeyama 1991, no scale).
RigidTransform2D alignPositions(const std::vector<Pose2D>& estimate,
                                const std::vector<Pose2D>& truth, std::size_t n) {
  RigidTransform2D out;
  if (n == 0) return out;
  Eigen::Vector2d mean_estimate = Eigen::Vector2d::Zero();
  Eigen::Vector2d mean_truth = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mean_estimate += estimate[i].position();
    mean_truth += truth[i].position();
  }
  mean_estimate /= static_cast<double>(n);
  mean_truth /= static_cast<double>(n);
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    covariance +=
        (truth[i].position() - mean_truth) * (estimate[i].position() - mean_estimate).transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d reflection_guard = Eigen::Matrix2d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) reflection_guard(1, 1) = -1;
  out.rotation = svd.matrixU() * reflection_guard * svd.matrixV().transpose();
  out.translation = mean_truth - out.rotation * mean_estimate;
  return out;
}

struct PositionErrors {
  double rmse = 0.0;
  double max = 0.0;
};

PositionErrors positionErrors(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth,
                              std::size_t n, const RigidTransform2D& alignment) {
  PositionErrors out;
  if (n == 0) return out;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (alignment.apply(estimate[i].position()) - truth[i].position()).norm();
    sum += d * d;
    out.max = std::max(out.max, d);
  }
  out.rmse = std::sqrt(sum / static_cast<double>(n));
  return out;
}

}  // namespace

TrajectoryErrors compareTrajectories(const std::vector<Pose2D>& estimate,
                                     const std::vector<Pose2D>& truth) {
  TrajectoryErrors out;
  const std::size_t n = std::min(estimate.size(), truth.size());
  out.poses = n;
  const PositionErrors aligned =
      positionErrors(estimate, truth, n, alignPositions(estimate, truth, n));
  out.ate_rmse = aligned.rmse;
  out.ate_max = aligned.max;
  out.ate_unaligned_rmse = positionErrors(estimate, truth, n, RigidTransform2D()).rmse;
  if (n < 2) return out;
  double trans_sum = 0.0;
  double rot_sum = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Pose2D true_step = truth[i].inverse().compose(truth[i + 1]);
    const Pose2D estimated_step = estimate[i].inverse().compose(estimate[i + 1]);
    const Pose2D error = true_step.inverse().compose(estimated_step);
    trans_sum += error.x * error.x + error.y * error.y;
    const double yaw = normalizeAngle(error.yaw);
    rot_sum += yaw * yaw;
  }
  const double steps = static_cast<double>(n - 1);
  out.rpe_trans_rmse = std::sqrt(trans_sum / steps);
  out.rpe_rot_rmse = std::sqrt(rot_sum / steps);
  return out;
}

double absoluteTrajectoryError(const std::vector<Pose2D>& estimate,
                               const std::vector<Pose2D>& truth, bool aligned) {
  const std::size_t n = std::min(estimate.size(), truth.size());
  const RigidTransform2D alignment =
      aligned ? alignPositions(estimate, truth, n) : RigidTransform2D();
  return positionErrors(estimate, truth, n, alignment).rmse;
}

}  // namespace attendant::perception
