#include "backend/sim/arm_model.h"

#include <cmath>
#include <cstdio>

namespace attendant::sim {
namespace {

std::string centimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f cm", 100.0 * metres);
  return text;
}

}  // namespace

ArmModel::ArmModel(const std::vector<PickableObject>& objects, ArmLimits limits) : limits_(limits) {
  for (const PickableObject& object : objects) {
    objects_.push_back({object.position, ObjectPlacement::Holder::kWorld});
    names_.push_back(object.name);
  }
}

void ArmModel::command(const msg::ArmCommand& command, double t) {
  if (running_) {
    last_id_ = command.id;
    fail(std::string("refused: still doing ") + msg::armActionName(running_->action));
    return;
  }
  double duration = 0.0;
  switch (command.action) {
    case msg::ArmAction::kReleaseBar:
      duration = limits_.release_s;
      break;
    case msg::ArmAction::kGraspBar:
      duration = limits_.grasp_s;
      break;
    case msg::ArmAction::kPick:
      duration = limits_.pick_s;
      break;
    case msg::ArmAction::kHandOver:
      duration = limits_.hand_over_s;
      break;
    case msg::ArmAction::kNone:
      last_id_ = command.id;
      fail("refused: no action given");
      return;
  }
  running_ = command;
  done_at_ = t + duration;
}

void ArmModel::step(double t, RobotBody& robot) {
  if (running_ && t >= done_at_ - 1e-9) finish(robot);
}

void ArmModel::finish(RobotBody& robot) {
  const msg::ArmCommand command = *running_;
  running_.reset();
  last_id_ = command.id;
  switch (command.action) {
    case msg::ArmAction::kReleaseBar:
      if (!robot.holdingBar()) {
        fail("not holding the bar");
      } else {
        robot.releaseBar();
        succeed("let go of the bar");
      }
      break;
    case msg::ArmAction::kGraspBar:
      graspBar(command, robot);
      break;
    case msg::ArmAction::kPick:
      pick(command, robot);
      break;
    case msg::ArmAction::kHandOver:
      handOver(robot);
      break;
    case msg::ArmAction::kNone:
      break;
  }
}

bool ArmModel::succeed(std::string result) {
  last_succeeded_ = true;
  last_result_ = std::move(result);
  return true;
}

bool ArmModel::fail(std::string result) {
  last_succeeded_ = false;
  last_result_ = std::move(result);
  return false;
}

bool ArmModel::graspBar(const msg::ArmCommand& command, RobotBody& robot) {
  if (!robot.hasWheelchair()) return fail("no wheelchair to grasp");
  if (robot.holdingBar()) return fail("already holding the bar");
  const Pose2D truth = robot.barInBaseFrame();
  const Pose2D nominal = robot.nominalBarInBaseFrame();
  const double reach = (truth.position() - nominal.position()).norm();
  const double reach_yaw = std::abs(normalizeAngle(truth.yaw - nominal.yaw));
  if (reach > limits_.bar_reach || reach_yaw > limits_.bar_reach_yaw) {
    return fail("the bar is out of reach (" + centimetres(reach) + " from the holding position)");
  }
  const double miss = (command.bar.position() - truth.position()).norm();
  const double miss_yaw = std::abs(normalizeAngle(command.bar.yaw - truth.yaw));
  if (miss > limits_.grasp_position_tolerance || miss_yaw > limits_.grasp_yaw_tolerance) {
    return fail("missed the bar by " + centimetres(miss));
  }
  robot.graspBar();
  return succeed("holding the bar");
}

bool ArmModel::pick(const msg::ArmCommand& command, const RobotBody& robot) {
  if (holdingAnything()) return fail("the hand is not free");
  const Eigen::Vector2d target = robot.pose().transformPoint(command.target.head<2>());
  int best = -1;
  double best_distance = limits_.pick_tolerance;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].holder != ObjectPlacement::Holder::kWorld) continue;
    const double distance = (objects_[i].position.head<2>() - target).norm();
    if (distance <= best_distance) {
      best = static_cast<int>(i);
      best_distance = distance;
    }
  }
  if (best < 0) return fail("closed on nothing: no object at the commanded point");
  const Eigen::Vector2d local =
      robot.pose().inverse().transformPoint(objects_[best].position.head<2>());
  const double range = local.norm();
  const double bearing = std::atan2(local.y(), local.x());
  if (range < limits_.pick_reach_min || range > limits_.pick_reach_max ||
      std::abs(bearing) > limits_.pick_reach_bearing) {
    return fail("the object is out of reach (" + centimetres(range) + " away)");
  }
  objects_[best].holder = ObjectPlacement::Holder::kRobot;
  return succeed("holding " + names_[best]);
}

bool ArmModel::handOver(const RobotBody& robot) {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].holder != ObjectPlacement::Holder::kRobot) continue;
    // The user can only take it while the robot stands at the chair.
    if (!robot.holdingBar()) return fail("the user is out of reach");
    objects_[i].holder = ObjectPlacement::Holder::kUser;
    return succeed("handed " + names_[i] + " over");
  }
  return fail("nothing to hand over");
}

bool ArmModel::holdingAnything() const {
  for (const ObjectPlacement& object : objects_) {
    if (object.holder == ObjectPlacement::Holder::kRobot) return true;
  }
  return false;
}

msg::ArmState ArmModel::state(const RobotBody& robot) const {
  msg::ArmState state;
  state.holding_bar = robot.holdingBar();
  state.holding_object = holdingAnything();
  state.busy = running_.has_value();
  state.last_command_id = last_id_;
  state.last_succeeded = last_succeeded_;
  state.last_result = last_result_;
  return state;
}

}  // namespace attendant::sim
