#include "backend/control/escort/escort_stage.h"

#include "backend/msgs/manipulation_topics.h"

namespace attendant::control {
namespace {

// A pointing gesture older than this says nothing about the current command.
constexpr double kPointingMaxAgeS = 1.5;

bool isPointing(msg::GestureKind kind) {
  return kind == msg::GestureKind::kGoForward || kind == msg::GestureKind::kTurnLeft ||
         kind == msg::GestureKind::kTurnRight;
}

}  // namespace

EscortOptions EscortOptions::fromConfig(const Config& config) {
  EscortOptions options;
  options.push_speed = config.getDouble("behavior.escort.push_speed");
  options.turn_rate = config.getDouble("behavior.escort.turn_rate");
  return options;
}

Status EscortStage::connect(StageContext& context) {
  bus_ = &context.bus();
  options_ = EscortOptions::fromConfig(context.config());
  fetch_options_ = FetchOptions::fromConfig(context.config());
  fetch_ = FetchTask(fetch_options_);
  // Commands must never be lost: a deep mailbox, drained every update.
  commands_ = context.input(topics::kCommand, 256);
  imu_ = context.input(topics::kImu, 1);
  attitude_ = context.input(topics::kAttitude, 64);
  obstacle_ = context.input(topics::kObstacle, 1);
  face_ = context.input(topics::kFace, 1);
  odometry_in_ = context.input(topics::kOdometry, 1);
  gesture_in_ = context.input(topics::kGesture, 1);
  objects_in_ = context.input(topics::kObjects, 1);
  bar_in_ = context.input(topics::kWheelchair, 1);
  arm_in_ = context.input(topics::kArmState, 1);
  return Status::ok();
}

void EscortStage::announce(Stamp now, const Transition& transition) {
  since_ = now;
  msg::Speech speech;
  speech.header.stamp = now;
  speech.text = transition.speech;
  bus_->publish(topics::kSpeech, std::move(speech));
  publishState(now);
}

void EscortStage::handle(Stamp now, const Transition& transition) {
  announce(now, transition);
  if (transition.from == EscortState::kWaitingForFace && transition.to == EscortState::kWaiting) {
    bus_->publish(topics::kArmCommand, fetch_.handOver(now));
  }
}

void EscortStage::publishState(Stamp now) {
  msg::BehaviorState state;
  state.header.stamp = now;
  state.behavior = "escort";
  state.state = escortStateName(machine_.state());
  state.reason = machine_.reason();
  state.since = since_;
  for (auto kind : machine_.allowedCommands()) {
    state.allowed_commands.push_back(msg::commandKindName(kind));
  }
  bus_->publish(topics::kBehaviorState, std::move(state));
  state_published_ = true;
}

PointedRay EscortStage::pointedRay(msg::CommandKind kind) const {
  PointedRay ray;
  if (pointing_ && (latest_sensor_ - pointing_->header.stamp).toSeconds() <= kPointingMaxAgeS) {
    const Eigen::Vector2d along = (pointing_->hand - pointing_->shoulder).head<2>();
    if (along.norm() > 0.05) {
      ray.origin = pointing_->hand.head<2>();
      ray.direction = along.normalized();
      return ray;
    }
  }
  // From the seat centre, in the pad's direction.
  ray.origin = fetch_options_.bar_nominal.position() + Eigen::Vector2d(0.4, 0.0);
  ray.direction = kind == ::attendant::Command_Kind_TURN_LEFT    ? Eigen::Vector2d(0.0, 1.0)
                  : kind == ::attendant::Command_Kind_TURN_RIGHT ? Eigen::Vector2d(0.0, -1.0)
                                                                 : Eigen::Vector2d(1.0, 0.0);
  return ray;
}

void EscortStage::update(Stamp now) {
  if (auto imu = imu_->takeLatest()) latest_sensor_ = imu->header.stamp;
  if (auto odometry = odometry_in_->takeLatest()) odometry_ = odometry->pose;
  if (auto gesture = gesture_in_->takeLatest(); gesture && isPointing(gesture->kind)) {
    pointing_ = std::move(gesture);
  }
  if (auto arm = arm_in_->takeLatest()) arm_ = std::move(arm);
  if (!state_published_) publishState(now);
  for (const auto& command : commands_->drain()) {
    const EscortState before = machine_.state();
    const auto outcome = machine_.handleCommand(command->kind);
    bus_->publish(topics::kCommandReply,
                  msg::CommandReply{command->id, outcome.accepted, outcome.reason,
                                    escortStateName(machine_.state())});
    if (!outcome.transition) continue;
    if (before == EscortState::kWaitingForPointing &&
        machine_.state() == EscortState::kWalkingToObject) {
      fetch_.begin(pointedRay(command->kind), odometry_.value_or(Pose2D{}));
    }
    handle(now, *outcome.transition);
  }
  for (const auto& attitude : attitude_->drain()) {
    if (attitude->outlier) pending_events_.push_back(EscortEvent::kCollision);
  }
  if (auto obstacle = obstacle_->takeLatest()) obstacle_stop_ = obstacle->stop;
  if (auto face = face_->takeLatest()) looking_back_ = face->looking_back;
  // Level-triggered: the machine ignores them where they do not apply, and a
  // resume towards an obstacle that is still there stops again at once.
  if (obstacle_stop_) pending_events_.push_back(EscortEvent::kObstacleAhead);
  if (looking_back_) pending_events_.push_back(EscortEvent::kFaceFound);

  // The fetch task walks and drives the arms while the robot is away.
  const auto objects = objects_in_->takeLatest();
  const auto bar = bar_in_->takeLatest();
  const FetchTask::Output fetch =
      fetch_.update({now, machine_.state(), odometry_, arm_.get(), objects.get(), bar.get()});
  if (fetch.arm) bus_->publish(topics::kArmCommand, *fetch.arm);
  if (fetch.event) pending_events_.push_back(*fetch.event);

  for (EscortEvent event : pending_events_) {
    if (auto transition = machine_.handleEvent(event)) handle(now, *transition);
  }
  pending_events_.clear();
  auto motion = machine_.motion(options_.push_speed, options_.turn_rate);
  if (machine_.state() == EscortState::kWalkingToObject ||
      machine_.state() == EscortState::kReturning) {
    motion = {fetch.linear, fetch.angular};
  }
  msg::BaseVelocity velocity;
  velocity.header.stamp = latest_sensor_;
  velocity.linear = motion.linear;
  velocity.angular = motion.angular;
  bus_->publish(topics::kCmdVel, std::move(velocity));
}

}  // namespace attendant::control
