#include "backend/sim/robot_body.h"

#include <algorithm>
#include <cmath>

namespace attendant::sim {
namespace {

constexpr double kGravity = 9.81;  // m/s^2

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

RobotBody::RobotBody(const RobotSpec& spec, const World& world)
    : spec_(spec),
      world_(world),
      pose_(spec.pose),
      chair_in_base_{spec.push_distance + 0.5 * kWheelchairLength, 0.0, 0.0} {
  chair_ = pose_.compose(chair_in_base_);
}

void RobotBody::releaseBar() {
  if (!holdingBar()) return;
  chair_ = pose_.compose(chair_in_base_);
  holding_bar_ = false;
}

void RobotBody::graspBar() {
  if (!hasWheelchair() || holding_bar_) return;
  chair_in_base_ = pose_.inverse().compose(chair_);
  holding_bar_ = true;
}

void RobotBody::command(double linear, double angular, double t) {
  commanded_linear_ = std::clamp(linear, -spec_.max_linear_speed, spec_.max_linear_speed);
  commanded_angular_ = std::clamp(angular, -spec_.max_angular_speed, spec_.max_angular_speed);
  command_time_ = t;
}

Pose2D RobotBody::wheelchairPose() const {
  return holding_bar_ ? pose_.compose(chair_in_base_) : chair_;
}

Pose2D RobotBody::barInBaseFrame() const {
  return pose_.inverse().compose(wheelchairPose()).compose({-kGripBarBehindSeat, 0.0, 0.0});
}

Pose2D RobotBody::nominalBarInBaseFrame() const {
  return {spec_.push_distance + 0.5 * kWheelchairLength - kGripBarBehindSeat, 0.0, 0.0};
}

Eigen::Vector3d RobotBody::gripBarPosition() const {
  const Eigen::Vector2d bar = wheelchairPose().transformPoint({-kGripBarBehindSeat, 0.0});
  return {bar.x(), bar.y(), kGripBarHeight};
}

std::vector<std::vector<Eigen::Vector2d>> RobotBody::footprintsAt(const Pose2D& pose) const {
  if (holdingBar()) {
    // The chair goes first; the humanoid walks in its wake.
    const Pose2D chair = pose.compose(chair_in_base_);
    return {rectangleCorners(chair.position(), chair.yaw, kWheelchairLength, kWheelchairWidth)};
  }
  // A round body as an octagon, enough for contact with walls and boxes.
  const double radius = hasWheelchair() ? kHumanoidRadius : kBaseRadius;
  std::vector<Eigen::Vector2d> octagon;
  for (int i = 0; i < 8; ++i) {
    const double a = pose.yaw + i * kPi / 4.0;
    octagon.push_back(pose.position() + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return {octagon};
}

std::string RobotBody::hitAt(const Pose2D& pose) const {
  for (const auto& outline : footprintsAt(pose)) {
    const int hit = world_.obstacleOverlapping(outline);
    if (hit >= 0) return world_.obstacleNames()[hit];
    if (hasWheelchair() && !holding_bar_ &&
        convexPolygonsOverlap(outline, rectangleCorners(chair_.position(), chair_.yaw,
                                                        kWheelchairLength, kWheelchairWidth))) {
      return "wheelchair";
    }
  }
  return {};
}

std::optional<ContactEvent> RobotBody::step(double t, double dt, double rolling_resistance,
                                            double slope) {
  const bool fresh = command_time_ >= 0.0 && t - command_time_ <= kCommandTimeout;
  const double target_linear = fresh ? commanded_linear_ : 0.0;
  const double target_angular = fresh ? commanded_angular_ : 0.0;
  const double previous_linear = linear_;
  const bool slowing = std::abs(target_linear) < std::abs(linear_) || target_linear * linear_ < 0.0;
  const double linear_rate =
      slowing ? spec_.max_linear_decel.value_or(spec_.max_linear_accel) : spec_.max_linear_accel;
  linear_ = approach(linear_, target_linear, linear_rate * dt);
  angular_ = approach(angular_, target_angular, spec_.max_angular_accel * dt);

  Pose2D next = pose_;
  next.yaw = normalizeAngle(pose_.yaw + angular_ * dt);
  const double heading = 0.5 * (pose_.yaw + next.yaw);
  next.x += linear_ * std::cos(heading) * dt;
  next.y += linear_ * std::sin(heading) * dt;

  std::optional<ContactEvent> contact;
  const std::string hit = (linear_ != 0.0 || angular_ != 0.0) ? hitAt(next) : std::string();
  if (!hit.empty()) {
    // Stops dead: the chair's momentum goes into the hands (force spike).
    if (!in_contact_) contact = ContactEvent{hit, previous_linear};
    in_contact_ = true;
    contact_obstacle_ = hit;
    accel_ = -previous_linear / dt;
    linear_ = 0.0;
    angular_ = 0.0;
  } else {
    in_contact_ = false;
    contact_obstacle_.clear();
    accel_ = (linear_ - previous_linear) / dt;
    pose_ = next;
  }

  push_force_ = 0.0;
  if (holdingBar()) {
    // Force along the heading that keeps the chair moving: rolling resistance
    // and the slope while moving, inertia while changing speed. A chair at
    // rest on level ground needs none.
    const double direction = linear_ > 1e-3 ? 1.0 : (linear_ < -1e-3 ? -1.0 : 0.0);
    const double mass = spec_.wheelchair_mass;
    push_force_ = mass * accel_ + direction * rolling_resistance * mass * kGravity +
                  mass * kGravity * std::sin(slope) * (direction != 0.0 ? 1.0 : 0.0);
  }
  return contact;
}

}  // namespace attendant::sim
