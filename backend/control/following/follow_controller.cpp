#include "backend/control/following/follow_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace attendant::control {
namespace {

constexpr double kBaseFront = 0.25;     // m, base centre to its front edge
constexpr std::size_t kMaxTrail = 600;  // points (60 m at 0.1 m spacing)
constexpr std::size_t kMaxPassed = 50;  // trail points kept behind the robot (5 m)
// m: a gap between laser returns at most this wide across the user's
// heading is a door or a passage between obstacles (wide doors are 1.8-2
// m; corridors and open space are wider).
constexpr double kMaxOpeningWidth = 2.0;
// m: a point lies in a gap when it is this close to the segment between
// the gap's two sides.
constexpr double kOpeningBand = 0.15;
// m: the probe looking for a gap ahead stops at a return this close.
constexpr double kProbeHit = 0.1;

double approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

bool anyWithin(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& at,
               double radius) {
  const double radius_sq = radius * radius;
  return std::any_of(points.begin(), points.end(),
                     [&](const Eigen::Vector2d& p) { return (p - at).squaredNorm() < radius_sq; });
}

}  // namespace

FollowControllerOptions FollowControllerOptions::fromConfig(const Config& config) {
  FollowControllerOptions o;
  o.follow_distance = config.getDouble("following.controller.follow_distance");
  o.standing_distance = config.getDouble("following.controller.standing_distance");
  o.walking_speed = config.getDouble("following.controller.walking_speed");
  o.distance_gain = config.getDouble("following.controller.distance_gain");
  o.speed_feedforward = config.getDouble("following.controller.speed_feedforward");
  o.heading_gain = config.getDouble("following.controller.heading_gain");
  o.max_linear = config.getDouble("following.controller.max_linear");
  o.max_angular = config.getDouble("following.controller.max_angular");
  o.max_linear_accel = config.getDouble("following.controller.max_linear_accel");
  o.max_linear_decel = config.getDouble("following.controller.max_linear_decel");
  o.min_distance = config.getDouble("following.controller.min_distance");
  o.user_decel = config.getDouble("following.controller.user_decel");
  o.reaction_time = config.getDouble("following.controller.reaction_time");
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

std::size_t FollowController::trimTrailToClearance(const std::vector<Eigen::Vector2d>& obstacles,
                                                   double clearance) {
  std::size_t dropped = 0;
  while (trail_.size() > 1 && anyWithin(obstacles, trail_.back(), clearance)) {
    trail_.pop_back();
    ++dropped;
  }
  return dropped;
}

void FollowController::pass(const Eigen::Vector2d& point) {
  passed_.push_back(point);
  if (passed_.size() > kMaxPassed) passed_.pop_front();
}

std::optional<Eigen::Vector2d> FollowController::trailHeading(double span) const {
  if (trail_.empty()) return std::nullopt;
  const Eigen::Vector2d& end = trail_.back();
  // Back along the trail, then on into the part the robot has driven past.
  const std::size_t n = passed_.size() + trail_.size();
  for (std::size_t k = n - 1; k-- > 0;) {
    const Eigen::Vector2d& p = k >= passed_.size() ? trail_[k - passed_.size()] : passed_[k];
    const Eigen::Vector2d along = end - p;
    if (along.norm() >= span) return along.normalized();
  }
  return std::nullopt;
}

std::optional<TrailOpening> FollowController::extendTrailThroughOpening(
    const std::vector<Eigen::Vector2d>& returns, double lookahead, double span, double clearance,
    double beyond) {
  const std::optional<Eigen::Vector2d> heading = trailHeading(span);
  if (!heading || lookahead <= 0.0 || trail_.empty()) return std::nullopt;
  const Eigen::Vector2d h = *heading;
  const Eigen::Vector2d left(-h.y(), h.x());
  // The gap `at` lies in, if any: the nearest return on either side of the
  // line along the heading, at most kMaxOpeningWidth and at least room for
  // the base (2 clearance) apart, with `at` on the segment between them.
  auto gapAt = [&](const Eigen::Vector2d& at) -> std::optional<TrailOpening> {
    const Eigen::Vector2d* on_left = nullptr;
    const Eigen::Vector2d* on_right = nullptr;
    for (const Eigen::Vector2d& r : returns) {
      const Eigen::Vector2d*& side = (r - at).dot(left) > 0.0 ? on_left : on_right;
      if (side == nullptr || (r - at).squaredNorm() < (*side - at).squaredNorm()) side = &r;
    }
    if (on_left == nullptr || on_right == nullptr) return std::nullopt;
    const Eigen::Vector2d across = *on_left - *on_right;
    const double width = across.norm();
    if (width > kMaxOpeningWidth || width < 2.0 * clearance) return std::nullopt;
    const double t = std::clamp((at - *on_right).dot(across) / (width * width), 0.0, 1.0);
    if ((*on_right + t * across - at).norm() > kOpeningBand) return std::nullopt;
    TrailOpening gap;
    gap.middle = 0.5 * (*on_left + *on_right);
    // Across the segment, the way the user was heading.
    gap.through = Eigen::Vector2d(across.y(), -across.x()) / width;
    if (gap.through.dot(h) < 0.0) gap.through = -gap.through;
    return gap;
  };
  const Eigen::Vector2d from = trail_.back();
  if (gapAt(from)) return std::nullopt;  // already in it
  // Probe ahead along the heading (the probe may pass closer to a jamb than
  // the base could; it stops where it runs into a wall).
  const double step = std::max(0.01, options_.trail_spacing);
  std::optional<TrailOpening> gap;
  for (double walked = step; walked <= lookahead + 1e-9 && !gap; walked += step) {
    const Eigen::Vector2d probe = from + walked * h;
    if (anyWithin(returns, probe, kProbeHit)) break;
    gap = gapAt(probe);
  }
  if (!gap) return std::nullopt;
  // Straight to the gap's middle and through it, every point clear of the
  // returns; no extension at all if the way to the gap is not clear.
  std::vector<Eigen::Vector2d> way;
  const auto appendClear = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 1; i <= steps; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
      if (anyWithin(returns, p, clearance)) return false;
      way.push_back(p);
    }
    return true;
  };
  if (!appendClear(from, gap->middle)) return std::nullopt;
  appendClear(gap->middle, gap->middle + beyond * gap->through);  // as far as it is clear
  for (const Eigen::Vector2d& p : way) trail_.push_back(p);
  while (trail_.size() > kMaxTrail) trail_.pop_front();
  return gap;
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
    out.goal = robot.position();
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
  for (std::size_t i = 0; i < nearest; ++i) pass(trail_[i]);
  trail_.erase(trail_.begin(), trail_.begin() + static_cast<std::ptrdiff_t>(nearest));
  while (trail_.size() > 1 && (trail_.front() - here).norm() < options_.lookahead) {
    pass(trail_.front());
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
  out.goal = behindTrailEnd(here, keep_distance);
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
    out.speed_cap = stoppingSpeedCap(margin, u);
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

double FollowController::keepDistance(double user_speed) const {
  const double share = std::clamp(user_speed / options_.walking_speed, 0.0, 1.0);
  return options_.standing_distance +
         share * (options_.follow_distance - options_.standing_distance);
}

Eigen::Vector2d FollowController::behindTrailEnd(const Eigen::Vector2d& here,
                                                 double distance) const {
  double left = std::max(0.0, distance);
  // From the end back along the trail, then the last leg from its front to the robot.
  for (std::size_t k = trail_.size(); k-- > 0;) {
    const Eigen::Vector2d& to = trail_[k];
    const Eigen::Vector2d& from = k > 0 ? trail_[k - 1] : here;
    const double length = (to - from).norm();
    if (length >= left) return length > 0.0 ? to + (from - to) * (left / length) : to;
    left -= length;
  }
  return here;
}

double FollowController::stoppingSpeedCap(double margin, double user_speed) const {
  // v t + v^2 / (2 a) <= margin + u^2 / (2 b): the robot (braking at a
  // after reacting for t) stops within the gap plus the user's own braking
  // distance (at b); solved for v.
  const double a = options_.max_linear_decel;
  const double t = options_.reaction_time;
  const double room = margin + user_speed * user_speed / (2.0 * options_.user_decel);
  return a * (std::sqrt(t * t + 2.0 * room / a) - t);
}

VelocityCommand FollowController::turn(double rate, double dt) { return limit({0.0, rate}, dt); }

VelocityCommand FollowController::stop(double dt) { return limit({0.0, 0.0}, dt); }

}  // namespace attendant::control
