#include "backend/control/following/follow_metrics.h"

#include <algorithm>

#include "backend/core/geometry.h"

namespace attendant::control {

double FollowMetrics::accuracy() const {
  const int n = tp + fp + fn + tn;
  return n > 0 ? static_cast<double>(tp + tn) / n : 0.0;
}

double FollowMetrics::far() const {
  return fp + tn > 0 ? static_cast<double>(fp) / (fp + tn) : 0.0;
}

double FollowMetrics::frr() const {
  return fn + tp > 0 ? static_cast<double>(fn) / (fn + tp) : 0.0;
}

void FollowMetricsRecorder::onEvent(const msg::Event& event) {
  const double t = event.header.stamp.toSeconds();
  if (event.kind == "target_lost" || event.kind == "search_started" ||
      event.kind == "user_reacquired") {
    m_.retracking.push_back(event.kind);
  }
  if (event.kind == "target_lost") {
    ++m_.target_lost;
    m_.target_lost_times.push_back(t);
    lost_at_ = t;
  } else if (event.kind == "user_reacquired") {
    ++m_.reacquired;
    m_.reacquired_times.push_back(t);
    if (lost_at_ >= 0) m_.reacquire_time_max = std::max(m_.reacquire_time_max, t - lost_at_);
    lost_at_ = -1.0;
  }
}

void FollowMetricsRecorder::onCommandReply(const msg::CommandReply& reply) {
  if (reply.accepted) follow_requested_ = true;
}

void FollowMetricsRecorder::onFollowState(const msg::FollowState& state) {
  if (!truth_ || !odometry_ || !follow_requested_) return;
  const msg::GroundTruthPerson* user = nullptr;
  for (const auto& p : truth_->people) {
    if (p.is_user) user = &p;
  }
  if (user == nullptr) return;
  const double t = state.header.stamp.toSeconds();
  const Eigen::Vector2d robot = truth_->robot.translation().head<2>();
  const Eigen::Vector2d user_at = user->pose.translation().head<2>();
  const double d = (user_at - robot).norm();
  m_.user_distance_min = std::min(m_.user_distance_min, d);
  FollowSample sample{t,
                      static_cast<int>(state.state),
                      state.target_track_id,
                      d,
                      state.linear,
                      state.user_speed,
                      state.user_in_camera,
                      state.user_in_laser};
  sample.robot_x = robot.x();
  sample.robot_y = robot.y();
  sample.user_x = user_at.x();
  sample.user_y = user_at.y();
  // The followed track in the map frame: map <- base (truth) * base <- odom.
  const Pose2D map_from_odom = toPose2D(truth_->robot).compose(odometry_->pose.inverse());
  const Eigen::Vector2d target = map_from_odom.transformPoint({state.target_x, state.target_y});
  if (state.target_track_id != 0) {
    sample.target_x = target.x();
    sample.target_y = target.y();
  }
  sample.angular = state.angular;
  sample.safety_scale = state.safety_scale;
  const Eigen::Vector2d goal = map_from_odom.transformPoint({state.goal_x, state.goal_y});
  sample.goal_x = goal.x();
  sample.goal_y = goal.y();
  sample.search_phase = state.search_phase;
  m_.trace.push_back(sample);
  ++m_.samples;
  if (state.target_track_id != 0 && last_target_ != 0 && state.target_track_id != last_target_) {
    ++m_.user_id_switches;
  }
  if (state.target_track_id != 0) last_target_ = state.target_track_id;
  if (state.state != msg::FollowState::State::kFollowing) return;
  ++m_.following_samples;
  if (m_.first_following_time < 0) m_.first_following_time = t;
  distance_sum_ += d;
  if (d >= kFollowBandMin && d <= kFollowBandMax) ++in_band_;
  if (state.target_track_id == 0) return;
  const double to_user = (user_at - target).norm();
  double to_other = 1e9;
  for (const auto& p : truth_->people) {
    if (p.is_user) continue;
    to_other = std::min(to_other, (p.pose.translation().head<2>() - target).norm());
  }
  if (m_.reacquired > 0) {
    ++m_.after_reacquire_samples;
    if (to_user < kAtPersonRadius) ++m_.after_reacquire_on_user;
  }
  const bool now_wrong = to_user > kWrongPersonMinUserOffset && to_other < to_user;
  if (now_wrong) ++m_.wrong_person_samples;
  if (now_wrong && !wrong_) ++m_.wrong_person_events;
  wrong_ = now_wrong;
}

void FollowMetricsRecorder::onFusion(const msg::FusionResult& fusion) {
  if (!truth_) return;
  for (const auto& person : fusion.people) {
    bool is_user = false;
    bool known = false;
    for (const auto& p : truth_->people) {
      if (p.skeleton_body_id == person.body_id && person.body_id != 0) {
        is_user = p.is_user;
        known = true;
      }
    }
    if (!known) continue;
    if (person.rule_block == "none") {
      ++m_.undecided;
    } else if (person.accepted) {
      (is_user ? m_.tp : m_.fp) += 1;
    } else {
      (is_user ? m_.fn : m_.tn) += 1;
    }
  }
}

FollowMetrics FollowMetricsRecorder::result() const {
  FollowMetrics out = m_;
  if (out.following_samples > 0) {
    out.user_distance_mean = distance_sum_ / out.following_samples;
    out.time_in_band_frac = static_cast<double>(in_band_) / out.following_samples;
  }
  if (out.samples > 0) {
    out.following_frac = static_cast<double>(out.following_samples) / out.samples;
  }
  return out;
}

}  // namespace attendant::control
