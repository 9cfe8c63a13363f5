#include "backend/apps/slam_summary.h"

#include <algorithm>
#include <cmath>

#include "backend/msgs/slam_topics.h"

namespace attendant {

void SlamSummary::subscribe(Backend& backend, std::vector<Subscription>* subscriptions) {
  subscriptions->push_back(backend.subscribe(
      topics::kGroundTruth, [this](const std::shared_ptr<const msg::GroundTruth>& truth) {
        onTruth(truth->header.stamp, toPose2D(truth->robot));
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kMapPose,
      [this](const std::shared_ptr<const msg::MapPose>& pose) { onMapPose(*pose); }));
}

void SlamSummary::onTruth(Stamp stamp, const Pose2D& robot) {
  std::lock_guard<std::mutex> lock(mutex_);
  truths_.push_back({stamp, robot});
  if (truths_.size() > kTruthHistory) truths_.pop_front();
  pairWaiting();
}

void SlamSummary::onMapPose(const msg::MapPose& pose) {
  std::lock_guard<std::mutex> lock(mutex_);
  waiting_.push_back(pose);
  pairWaiting();
}

void SlamSummary::pairWaiting() {
  // The bus does not order topics: a scan's pose may come before or after
  // the truth samples either side of its stamp. A pose waits until the one
  // after it is in.
  std::vector<msg::MapPose> still_waiting;
  for (const msg::MapPose& pose : waiting_) {
    const Stamp t = pose.header.stamp;
    if (truths_.empty() || t < truths_.front().stamp) continue;  // too old: dropped
    if (t > truths_.back().stamp) {
      still_waiting.push_back(pose);
      continue;
    }
    const auto after = std::find_if(truths_.begin(), truths_.end(),
                                    [t](const StampedPose& s) { return s.stamp >= t; });
    const StampedPose& b = *after;
    const StampedPose& a = after == truths_.begin() ? b : *(after - 1);
    const double span = (b.stamp - a.stamp).toSeconds();
    const double w = span > 0.0 ? (t - a.stamp).toSeconds() / span : 0.0;
    const Pose2D step = a.pose.inverse().compose(b.pose);
    add(pose, a.pose.compose({w * step.x, w * step.y, w * step.yaw}));
  }
  waiting_ = std::move(still_waiting);
}

void SlamSummary::add(const msg::MapPose& estimate, const Pose2D& truth) {
  if (!map_from_world_) {
    map_from_world_ = estimate.pose.compose(truth.inverse());
    odom_from_world_ = estimate.odometry.compose(truth.inverse());
  }
  const double e =
      (estimate.pose.position() - map_from_world_->transformPoint(truth.position())).norm();
  const double o =
      (estimate.odometry.position() - odom_from_world_.transformPoint(truth.position())).norm();
  ++sums_.poses;
  sums_.matched += estimate.matched ? 1 : 0;
  sums_.ate_rmse_m += e * e;
  sums_.odometry_ate_rmse_m += o * o;
  sums_.ate_max_m = std::max(sums_.ate_max_m, e);
}

SlamErrors SlamSummary::errors() const {
  std::lock_guard<std::mutex> lock(mutex_);
  SlamErrors out = sums_;
  if (out.poses == 0) return out;
  const double n = static_cast<double>(out.poses);
  out.ate_rmse_m = std::sqrt(sums_.ate_rmse_m / n);
  out.odometry_ate_rmse_m = std::sqrt(sums_.odometry_ate_rmse_m / n);
  return out;
}

void SlamSummary::addTo(nlohmann::json* metrics) const {
  const SlamErrors e = errors();
  if (e.poses == 0) return;
  auto& m = *metrics;
  m["slam_ate_rmse_m"] = e.ate_rmse_m;
  m["slam_ate_max_m"] = e.ate_max_m;
  m["slam_odometry_ate_rmse_m"] = e.odometry_ate_rmse_m;
  m["slam_matched_scans_count"] = static_cast<double>(e.matched);
}

}  // namespace attendant
