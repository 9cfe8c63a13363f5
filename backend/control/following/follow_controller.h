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
// always brake to stand min_distance short of a user who brakes as hard:
// v <= sqrt(u^2 + 2 max_linear_decel (d - min_distance)), u the user's speed
// away from the robot, d the straight-line distance. A laser check of the corridor ahead slows down
// and stops before walls and people, whatever the command.
#pragma once

#include <deque>
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "backend/core/config/config.h"
#include "backend/core/geometry.h"
#include "backend/msgs/sensor_msgs.h"

namespace attendant::control {

struct FollowControllerOptions {
  double follow_distance = 1.8;      // m
  double distance_gain = 1.0;        // 1/s
  double speed_feedforward = 0.9;    // 1
  double heading_gain = 2.0;         // 1/s
  double max_linear = 1.1;           // m/s
  double max_angular = 1.4;          // rad/s
  double max_linear_accel = 0.9;     // m/s^2
  double max_linear_decel = 2.0;     // m/s^2, braking (the safety stop is not bound by it)
  double min_distance = 1.5;         // m, the stopping-distance cap keeps the robot this far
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
  Eigen::Vector2d steer_point = Eigen::Vector2d::Zero();  // odom
  double safety_scale = 1.0;
  double speed_cap = std::numeric_limits<double>::infinity();  // m/s, stopping-distance cap
};

// Not thread-safe.
class FollowController {
 public:
  explicit FollowController(FollowControllerOptions options = {}) : options_(options) {}

  // A new position of the user (odom).
  void addUserPosition(const Eigen::Vector2d& position);
  void clearTrail() { trail_.clear(); }
  bool hasTrail() const { return !trail_.empty(); }
  const Eigen::Vector2d& lastTrailPoint() const { return trail_.back(); }
  // Drops trail points from the newest end while a laser return (`scan`,
  // taken at `robot`, odom) is within `clearance` of them (m), keeping at
  // least one: a track that slid onto a wall end or a door jamb as the user
  // went out of sight leaves positions in or at the wall that the base
  // cannot reach. Returns how many were dropped.
  std::size_t trimTrailToClearance(const Pose2D& robot, const msg::LaserScan* scan,
                                   double clearance);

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

  FollowControllerOptions options_;
  std::deque<Eigen::Vector2d> trail_;
  VelocityCommand last_;
};

}  // namespace attendant::control
