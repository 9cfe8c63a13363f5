#include "backend/control/escort/goal_navigator.h"

#include <algorithm>
#include <cmath>

namespace attendant::control {

double GoalNavigator::turnRate(double error) const {
  const double rate =
      std::clamp(limits_.angular_gain * error, -limits_.max_angular, limits_.max_angular);
  // Below the smallest rate the gait can turn, turn at that rate.
  return std::abs(rate) < limits_.min_angular ? std::copysign(limits_.min_angular, error) : rate;
}

GoalNavigator::Command GoalNavigator::update(const Pose2D& pose, const NavigationGoal& goal) {
  Command out;
  const Eigen::Vector2d local = pose.inverse().transformPoint(goal.pose.position());
  const double distance = local.norm();
  // Once there, small drifts while turning do not restart the approach.
  if (distance <= limits_.position_tolerance ||
      (at_position_ && distance <= 3.0 * limits_.position_tolerance)) {
    at_position_ = true;
    const double error = normalizeAngle(goal.pose.yaw - pose.yaw);
    if (!goal.final_heading || std::abs(error) <= limits_.heading_tolerance) {
      out.arrived = true;
      return out;
    }
    out.angular = turnRate(error);
    return out;
  }
  at_position_ = false;
  // Backing up points the robot's rear at the goal.
  const double direction = goal.backward ? -1.0 : 1.0;
  const double bearing = std::atan2(direction * local.y(), direction * local.x());
  if (std::abs(bearing) > limits_.walk_heading_window) {
    out.angular = turnRate(bearing);
    return out;
  }
  const double speed =
      std::clamp(limits_.linear_gain * distance, limits_.min_linear, limits_.max_linear);
  // Slower while the heading is still off, so the path does not bow out.
  out.linear = direction * speed * std::cos(bearing);
  out.angular =
      std::clamp(limits_.angular_gain * bearing, -limits_.max_angular, limits_.max_angular);
  return out;
}

}  // namespace attendant::control
