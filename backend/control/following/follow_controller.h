// The follow controller (thesis 4.3.2, DESIGN.md 6): keeps the robot
// follow_distance behind the user along the user's own path.
//
// The user's positions (odom frame) are kept as a trail; the robot steers
// to the first trail point at least `lookahead` ahead of it (pure pursuit on
// the user's path), so it turns corners where the user turned them instead
// of cutting across. Forward speed is impedance-like: proportional to how
// much farther than follow_distance the user is (straight-line), plus a
// share of the user's own speed, zero when closer (stop and wait), reduced
// when the target is off to the side, and limited in speed, acceleration
// and braking. While following, the speed is also capped so the robot can
// always brake to stand min_distance short of a user who brakes: after
// reacting for reaction_time and braking at max_linear_decel, the robot
// must stop within d - min_distance plus the user's braking distance
// u^2 / (2 user_decel), u the user's speed away from the robot, d the
// straight-line distance; so the faster she walks the farther back the
// robot follows when it brakes softer than she does. A laser check of the
// corridor ahead slows down and stops before walls and people, whatever
// the command.
#pragma once

#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "backend/core/config/config.h"
#include "backend/core/geometry.h"
#include "backend/msgs/sensor_msgs.h"

namespace attendant::control {

struct FollowControllerOptions {
  double follow_distance = 1.8;  // m, kept while the user walks at walking_speed or faster
  // m, kept while the user stands; between the two it grows linearly with
  // her speed away from the robot (see keepDistance).
  double standing_distance = 1.8;
  double walking_speed = 1.0;        // m/s
  double distance_gain = 1.0;        // 1/s
  double speed_feedforward = 1.0;    // 1
  double heading_gain = 2.0;         // 1/s
  double max_linear = 1.1;           // m/s
  double max_angular = 1.4;          // rad/s
  double max_linear_accel = 0.9;     // m/s^2
  double max_linear_decel = 2.0;     // m/s^2, braking (the safety stop is not bound by it)
  double min_distance = 1.5;         // m, the stopping-distance cap keeps the robot this far
  double user_decel = 1.5;           // m/s^2, how hard the user may brake (stopping-distance cap)
  double reaction_time = 0.3;        // s, from the user braking to the robot braking
  double max_angular_accel = 2.5;    // rad/s^2
  double stop_distance = 0.45;       // m
  double slow_distance = 1.0;        // m
  double corridor_half_width = 0.3;  // m
  double lookahead = 0.8;            // m, pure-pursuit lookahead on the trail
  double trail_spacing = 0.1;        // m between trail points

  static FollowControllerOptions fromConfig(const Config& config);
};

struct VelocityCommand {
  double linear = 0.0;   // m/s
  double angular = 0.0;  // rad/s
};

struct FollowOutput {
  VelocityCommand command;
  double path_distance = 0.0;    // m, robot to the user (or goal) along the trail
  double direct_distance = 0.0;  // m, robot to the user (or goal) in a straight line
  double heading_error = 0.0;    // rad, bearing of the steering point, base frame
  // odom: the pure-pursuit point steered at (lookahead along the trail, the
  // user herself while waiting).
  Eigen::Vector2d steer_point = Eigen::Vector2d::Zero();
  // odom: where the robot is trying to get to, keep_distance behind the
  // trail's end measured along the trail (the robot itself when the trail
  // from it is shorter): following, the place behind the user; driving to a
  // goal (keep_distance 0), the goal. Only reported: the command does not
  // use it.
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double safety_scale = 1.0;
  double speed_cap = std::numeric_limits<double>::infinity();  // m/s, stopping-distance cap
};

// A door or gap between obstacles (odom).
struct TrailOpening {
  Eigen::Vector2d middle = Eigen::Vector2d::Zero();    // m
  Eigen::Vector2d through = Eigen::Vector2d::UnitX();  // unit, across the gap, the user's way
};

// Not thread-safe.
class FollowController {
 public:
  explicit FollowController(FollowControllerOptions options = {}) : options_(options) {}

  // A new position of the user (odom).
  void addUserPosition(const Eigen::Vector2d& position);
  void clearTrail() {
    trail_.clear();
    passed_.clear();
  }
  bool hasTrail() const { return !trail_.empty(); }
  const Eigen::Vector2d& lastTrailPoint() const { return trail_.back(); }
  // Drops trail points from the newest end while one of `obstacles` (laser
  // returns, odom) is within `clearance` of them (m), keeping at least one:
  // a track that slid onto a wall end or a door jamb as the user went out
  // of sight leaves positions in or at the wall that the base cannot
  // reach. Returns how many were dropped.
  std::size_t trimTrailToClearance(const std::vector<Eigen::Vector2d>& obstacles, double clearance);
  // The direction the user walked in at the trail's end: from the newest
  // of her positions at least `span` (m) before the end (also from the part
  // of the trail the robot has driven past), to the end (unit, odom);
  // nullopt when there is no such position.
  std::optional<Eigen::Vector2d> trailHeading(double span) const;
  // When the user was walking towards a door as she was lost (within
  // `lookahead` (m) ahead of the trail's end along trailHeading(span), the
  // `obstacles` (laser returns, odom) leave a gap across her way at most 2
  // m wide that the trail's end is not in yet), prolongs the trail straight
  // to the gap's middle and on through it by `beyond` (m), as far as every
  // point keeps `clearance` (m) from the obstacles, and returns the gap;
  // else (also when the way to the gap is not clear) leaves the trail and
  // returns nullopt.
  std::optional<TrailOpening> extendTrailThroughOpening(
      const std::vector<Eigen::Vector2d>& obstacles, double lookahead, double span,
      double clearance, double beyond);

  // The distance to keep behind a user walking away at `user_speed` (m/s):
  // standing_distance when she stands, follow_distance from walking_speed
  // on. Waiting closer than follow_distance gives the slower robot (it
  // reacts after the tracker's lag and accelerates at about half her rate)
  // the room to fall back into when she sets off, instead of ending up
  // farther back than the band.
  double keepDistance(double user_speed) const;
  // Follows the trail to its end. `keep_distance` = follow_distance when
  // following the user, ~0 when driving to a goal. `user_speed` along the
  // path (m/s). `scan` for the safety check (may be null).
  FollowOutput track(const Pose2D& robot, double keep_distance, double user_speed,
                     const msg::LaserScan* scan, double dt);
  // Turning on the spot (searching), with the same limits.
  VelocityCommand turn(double rate, double dt);
  // Brakes to a stop within the acceleration limits.
  VelocityCommand stop(double dt);

  // Free distance ahead in the corridor (m, from the base front) and the
  // resulting speed scale in [0, 1].
  double safetyScale(const msg::LaserScan* scan) const;

  const VelocityCommand& last() const { return last_; }
  void setOptions(const FollowControllerOptions& options) { options_ = options; }
  const FollowControllerOptions& options() const { return options_; }

 private:
  VelocityCommand limit(VelocityCommand wanted, double dt);
  // The highest speed (m/s) at which the robot still stops `margin` (m) on
  // from here, the user ahead walking away at `user_speed` (m/s) and then
  // braking (see the class comment).
  double stoppingSpeedCap(double margin, double user_speed) const;
  // Keeps a trail point the robot has driven past (for trailHeading).
  void pass(const Eigen::Vector2d& point);
  // The point `distance` (m) back from the trail's end along the trail and
  // on to `here` (the robot); `here` when the whole way is shorter.
  Eigen::Vector2d behindTrailEnd(const Eigen::Vector2d& here, double distance) const;

  FollowControllerOptions options_;
  std::deque<Eigen::Vector2d> trail_;
  std::deque<Eigen::Vector2d> passed_;  // the newest trail points behind the robot, oldest first
  VelocityCommand last_;
};

}  // namespace attendant::control
