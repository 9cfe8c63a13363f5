#include "backend/sim/person_motion.h"

#include <algorithm>
#include <cmath>

namespace attendant::sim {

PersonMotion::PersonMotion(const PersonSpec& spec, Pose2D start, StrideModel stride)
    : spec_(spec), stride_(std::move(stride)), pose_(start) {
  activity_.sitting = spec.role == PersonRole::kWheelchairUser;
}

void PersonMotion::startNextStepIfDue(double t) {
  if (active_ || next_step_ >= spec_.script.size()) return;
  const ScriptStep& next = spec_.script[next_step_];
  if (next.at >= 0.0 && t < next.at) return;
  current_ = next;
  ++next_step_;
  active_ = true;
  step_started_ = t;
  const bool seated = spec_.role == PersonRole::kWheelchairUser;
  activity_.looking_back = current_.action == ActionType::kLookBack;
  activity_.raising_hand = current_.action == ActionType::kRaiseHand;
  activity_.pointing = current_.action == ActionType::kPoint;
  activity_.point_direction = current_.direction;
  if (current_.action == ActionType::kSit) activity_.sitting = true;
  if (current_.action == ActionType::kWalkTo || current_.action == ActionType::kStop) {
    activity_.sitting = seated;
  }
}

void PersonMotion::advanceActive(double t, double dt) {
  const double elapsed = t - step_started_;
  switch (current_.action) {
    case ActionType::kWalkTo: {
      if (activity_.sitting) {  // seated people cannot walk: the step ends at once
        active_ = false;
        break;
      }
      const Eigen::Vector2d to_target = current_.target - pose_.position();
      const double distance = to_target.norm();
      if (distance < kArrivalRadius) {
        active_ = false;
        break;
      }
      const double wanted_yaw = std::atan2(to_target.y(), to_target.x());
      const double turn =
          std::clamp(angleDifference(wanted_yaw, pose_.yaw), -kMaxTurnRate * dt, kMaxTurnRate * dt);
      pose_.yaw = normalizeAngle(pose_.yaw + turn);
      // Slow down while facing away from the target, as people do when turning.
      const double alignment = std::max(0.0, std::cos(angleDifference(wanted_yaw, pose_.yaw)));
      double wanted = current_.speed * alignment;
      // Brake so as to stand at the target (v^2 = 2 a d, d to the arrival
      // radius), unless the script walks on from it.
      if (!walksOn()) {
        wanted = std::min(wanted,
                          std::sqrt(2.0 * spec_.accel * std::max(0.0, distance - kArrivalRadius)));
      }
      speed_ += std::clamp(wanted - speed_, -spec_.accel * dt, spec_.accel * dt);
      const double speed = std::min(speed_, distance / dt);
      pose_.x += speed * std::cos(pose_.yaw) * dt;
      pose_.y += speed * std::sin(pose_.yaw) * dt;
      activity_.walking = true;
      activity_.speed = speed;
      return;
    }
    case ActionType::kTurn: {
      const double remaining = angleDifference(current_.yaw, pose_.yaw);
      const double turn = std::clamp(remaining, -kMaxTurnRate * dt, kMaxTurnRate * dt);
      pose_.yaw = normalizeAngle(pose_.yaw + turn);
      if (std::abs(remaining - turn) < 1e-3) active_ = false;
      break;
    }
    case ActionType::kStop:
    case ActionType::kSit:
      active_ = false;
      break;
    case ActionType::kLookBack:
    case ActionType::kPoint:
    case ActionType::kRaiseHand:
    case ActionType::kWait:
      if (elapsed >= current_.duration) {
        active_ = false;
        activity_.looking_back = false;
        activity_.raising_hand = false;
        activity_.pointing = false;
      }
      break;
  }
  activity_.walking = false;
  activity_.speed = 0.0;
  if (!active_ && walksOn()) return;  // arrived, walking on: keep the speed
  speed_ = 0.0;
}

bool PersonMotion::walksOn() const {
  if (next_step_ >= spec_.script.size()) return false;
  const ScriptStep& next = spec_.script[next_step_];
  return next.action == ActionType::kWalkTo && next.at < 0.0;
}

void PersonMotion::step(double t, double dt) {
  startNextStepIfDue(t);
  if (active_) {
    advanceActive(t, dt);
    // Arrived at a waypoint the script walks on from: the next walk takes
    // this step (the arriving step did not move), so there is no pause.
    if (!active_ && walksOn()) {
      startNextStepIfDue(t);
      advanceActive(t, dt);
    }
  } else {
    activity_.walking = false;
    activity_.speed = 0.0;
    speed_ = 0.0;
  }
  // Turning on the way with the target behind walks at speed 0, where the
  // stride is 0 too: the phase stays (0/0 would make it NaN for good, and
  // with it every joint, so the person would vanish from laser and camera).
  const double stride = activity_.walking && activity_.speed > 0.0 ? stride_(activity_.speed) : 0.0;
  if (stride > 0.0) {
    activity_.gait_phase = std::fmod(activity_.gait_phase + activity_.speed * dt / stride, 1.0);
  }
}

}  // namespace attendant::sim
