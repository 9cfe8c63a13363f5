#include "backend/runtime/odometry_history.h"

namespace attendant {

void OdometryHistory::add(std::shared_ptr<const msg::Odometry> sample) {
  samples_.push_back(std::move(sample));
  if (samples_.size() > capacity_) samples_.pop_front();
}

std::optional<Pose2D> OdometryHistory::latestNotAfter(Stamp stamp) const {
  std::shared_ptr<const msg::Odometry> best;
  for (const auto& sample : samples_) {
    if (sample->header.stamp <= stamp) best = sample;
  }
  if (!best && !samples_.empty()) best = samples_.front();
  if (!best) return std::nullopt;
  return best->pose;
}

std::optional<Pose2D> OdometryHistory::at(Stamp stamp) const {
  std::shared_ptr<const msg::Odometry> before;
  std::shared_ptr<const msg::Odometry> after;
  for (const auto& sample : samples_) {
    if (sample->header.stamp <= stamp) {
      before = sample;
    } else if (!after) {
      after = sample;
    }
  }
  if (!before) {
    if (samples_.empty()) return std::nullopt;
    return samples_.front()->pose;
  }
  const double since = (stamp - before->header.stamp).toSeconds();
  if (after) {
    const double span = (after->header.stamp - before->header.stamp).toSeconds();
    const double w = span > 0.0 ? since / span : 0.0;
    const Pose2D step = before->pose.inverse().compose(after->pose);
    return before->pose.compose({w * step.x, w * step.y, w * normalizeAngle(step.yaw)});
  }
  return before->pose.compose(
      {before->linear_velocity * since, 0.0, before->angular_velocity * since});
}

}  // namespace attendant
