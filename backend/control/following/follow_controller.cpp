#include "backend/control/following/follow_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace attendant::control {
namespace {

constexpr double kBaseFront = 0.25;     // m, base centre to its front edge
constexpr std::size_t kMaxTrail = 600;  // points (60 m at 0.1 m spacing)

double approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

FollowControllerOptions FollowControllerOptions::fromConfig(const Config& config) {
  FollowControllerOptions o;
  o.follow_distance = config.getDouble("following.controller.follow_distance");
  o.distance_gain = config.getDouble("following.controller.distance_gain");
  o.speed_feedforward = config.getDouble("following.controller.speed_feedforward");
  o.heading_gain = config.getDouble("following.controller.heading_gain");
  o.max_linear = config.getDouble("following.controller.max_linear");
  o.max_angular = config.getDouble("following.controller.max_angular");
  o.max_linear_accel = config.getDouble("following.controller.max_linear_accel");
  o.max_linear_decel = config.getDouble("following.controller.max_linear_decel");
  o.min_distance = config.getDouble("following.controller.min_distance");
  o.max_angular_accel = config.getDouble("following.controller.max_angular_accel");
  o.stop_distance = config.getDouble("following.controller.stop_distance");
  o.slow_distance = config.getDouble("following.controller.slow_distance");
  o.corridor_half_width = config.getDouble("following.controller.corridor_half_width");
  return o;
}

void FollowController::addUserPosition(const Eigen::Vector2d& position) {
  if (trail_.empty() || (position - trail_.back()).norm() >= options_.trail_spacing) {
    trail_.push_back(position);
    if (trail_.size() > kMaxTrail) trail_.pop_front();
  } else {
    trail_.back() = position;  // the user stands: only the newest position matters
  }
}

std::size_t FollowController::trimTrailToClearance(const Pose2D& robot, const msg::LaserScan* scan,
                                                   double clearance) {
  if (scan == nullptr || scan->ranges.size() < 2 || trail_.size() < 2) return 0;
  const Pose2D sensor = robot.compose(toPose2D(scan->sensor_pose));
  const double step =
      (scan->end_angle - scan->start_angle) / static_cast<double>(scan->ranges.size() - 1);
  std::vector<Eigen::Vector2d> returns;
  returns.reserve(scan->ranges.size());
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    const double r = scan->ranges[i];
    if (!(r > 0.0)) continue;
    const double a = scan->start_angle + step * static_cast<double>(i);
    returns.push_back(sensor.transformPoint({r * std::cos(a), r * std::sin(a)}));
  }
  const double clearance_sq = clearance * clearance;
  std::size_t dropped = 0;
  while (trail_.size() > 1) {
    const Eigen::Vector2d& end = trail_.back();
    const bool blocked = std::any_of(returns.begin(), returns.end(), [&](const Eigen::Vector2d& p) {
      return (p - end).squaredNorm() < clearance_sq;
    });
    if (!blocked) break;
    trail_.pop_back();
    ++dropped;
  }
  return dropped;
}

double FollowController::safetyScale(const msg::LaserScan* scan) const {
  if (scan == nullptr || scan->ranges.size() < 2) return 1.0;
  const Eigen::Vector3d origin = scan->sensor_pose.translation();
  const double yaw = yawOf(scan->sensor_pose);
  const double step =
      (scan->end_angle - scan->start_angle) / static_cast<double>(scan->ranges.size() - 1);
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    const double r = scan->ranges[i];
    if (!(r > 0.0)) continue;
    const double a = yaw + scan->start_angle + step * static_cast<double>(i);
    const double x = origin.x() + r * std::cos(a);
    const double y = origin.y() + r * std::sin(a);
    if (x > 0.0 && std::abs(y) <= options_.corridor_half_width) nearest = std::min(nearest, x);
  }
  const double free = nearest - kBaseFront;
  if (free <= options_.stop_distance) return 0.0;
  if (free >= options_.slow_distance) return 1.0;
  return (free - options_.stop_distance) / (options_.slow_distance - options_.stop_distance);
}

VelocityCommand FollowController::limit(VelocityCommand wanted, double dt) {
  wanted.linear = std::clamp(wanted.linear, 0.0, options_.max_linear);
  wanted.angular = std::clamp(wanted.angular, -options_.max_angular, options_.max_angular);
  const double linear_step =
      (wanted.linear >= last_.linear ? options_.max_linear_accel : options_.max_linear_decel) * dt;
  last_.linear = approach(last_.linear, wanted.linear, linear_step);
  last_.angular = approach(last_.angular, wanted.angular, options_.max_angular_accel * dt);
  return last_;
}

FollowOutput FollowController::track(const Pose2D& robot, double keep_distance, double user_speed,
                                     const msg::LaserScan* scan, double dt) {
  FollowOutput out;
  if (trail_.empty()) {
    out.command = stop(dt);
    return out;
  }
  const Eigen::Vector2d here = robot.position();
  // Resume the trail at its point nearest to the robot: when the user turns
  // back and walks past the robot, the trail's older part (out to where the
  // user turned, often at a desk or a wall) is behind that point and is not
  // driven; along an ordinary path the nearest point is next to the robot
  // and this drops only what the lookahead below would drop anyway.
  std::size_t nearest = 0;
  double nearest_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < trail_.size(); ++i) {
    const double d_sq = (trail_[i] - here).squaredNorm();
    if (d_sq < nearest_sq) {
      nearest_sq = d_sq;
      nearest = i;
    }
  }
  trail_.erase(trail_.begin(), trail_.begin() + static_cast<std::ptrdiff_t>(nearest));
  while (trail_.size() > 1 && (trail_.front() - here).norm() < options_.lookahead) {
    trail_.pop_front();
  }
  double path = (trail_.front() - here).norm();
  for (std::size_t i = 1; i < trail_.size(); ++i) path += (trail_[i] - trail_[i - 1]).norm();
  out.path_distance = path;
  // The distance kept is the straight-line one: after the user turned a
  // corner (or turned back) the path along the trail is longer than the
  // gap between the two, and closing the path distance would bring the
  // robot much nearer than follow_distance. The trail only gives the
  // direction to drive in.
  const double direct = (trail_.back() - here).norm();
  out.direct_distance = direct;
  // Closer than the distance to keep: stop, but keep facing the user so the
  // camera keeps them in view.
  const bool waiting = direct <= keep_distance;
  out.steer_point = waiting ? trail_.back() : trail_.front();
  const Eigen::Vector2d local = robot.inverse().transformPoint(out.steer_point);
  out.heading_error = local.norm() > 1e-6 ? std::atan2(local.y(), local.x()) : 0.0;
  VelocityCommand wanted;
  if (!waiting) {
    wanted.linear = options_.distance_gain * (direct - keep_distance) +
                    options_.speed_feedforward * std::max(0.0, user_speed);
    wanted.linear *= std::max(0.0, std::cos(out.heading_error));
    // Stopping distance: able to stand min_distance short of the user when
    // the user brakes as hard as the robot can (when driving to a goal,
    // keep_distance 0: to stand at it).
    const double u = std::max(0.0, user_speed);
    const double stand_off = std::min(options_.min_distance, keep_distance);
    const double margin = std::max(0.0, direct - stand_off);
    out.speed_cap = std::sqrt(u * u + 2.0 * options_.max_linear_decel * margin);
    wanted.linear = std::min(wanted.linear, out.speed_cap);
  }
  wanted.angular = options_.heading_gain * out.heading_error;
  out.safety_scale = safetyScale(scan);
  wanted.linear *= out.safety_scale;
  out.command = limit(wanted, dt);
  // The safety stop is not subject to the acceleration limit.
  if (out.safety_scale == 0.0) last_.linear = out.command.linear = 0.0;
  return out;
}

VelocityCommand FollowController::turn(double rate, double dt) { return limit({0.0, rate}, dt); }

VelocityCommand FollowController::stop(double dt) { return limit({0.0, 0.0}, dt); }

}  // namespace attendant::control
