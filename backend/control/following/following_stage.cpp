#include "backend/control/following/following_stage.h"

#include <cmath>

namespace attendant::control {
namespace {

// Safety scale (1) below which the search's drive counts as blocked.
constexpr double kBlockedSafetyScale = 0.1;
// m of trail over which the user's heading is measured when she is lost: a
// stride or two, so the track's sway from leg to leg averages out.
constexpr double kTrailHeadingSpan = 0.5;

}  // namespace

FollowingOptions FollowingOptions::fromConfig(const Config& config) {
  FollowingOptions o;
  o.controller = FollowControllerOptions::fromConfig(config);
  o.identity = UserIdentityOptions::fromConfig(config);
  o.search.lost_pause = config.getDouble("following.search.lost_pause");
  o.search.turn_angle = config.getDouble("following.search.turn_angle");
  o.search.wait = config.getDouble("following.search.wait");
  o.search.drive_timeout = config.getDouble("following.search.drive_timeout");
  o.search.blocked_timeout = config.getDouble("following.search.blocked_timeout");
  o.goal_tolerance = config.getDouble("following.search.goal_tolerance");
  o.search_turn_rate = config.getDouble("following.search.turn_rate");
  o.goal_clearance = config.getDouble("following.search.goal_clearance");
  o.opening_lookahead = config.getDouble("following.search.opening_lookahead");
  return o;
}

void FollowingStage::applyConfig(const Config& config) {
  options_ = FollowingOptions::fromConfig(config);
  machine_.setOptions(options_.search);
  controller_.setOptions(options_.controller);
  identity_.setOptions(options_.identity);
}

Status FollowingStage::connect(StageContext& context) {
  bus_ = &context.bus();
  applyConfig(context.config());
  // Commands must never be lost: a deep mailbox, drained every update.
  commands_ = context.input(topics::kCommand, 256);
  people_ = context.input(topics::kPeople, 32);
  fusion_ = context.input(topics::kRecognitionFusion, 32);
  odometry_ = context.input(topics::kOdometry, 4);
  scan_ = context.input(topics::kLaserScan, 4);
  return Status::ok();
}

FollowInputs FollowingStage::inputs(Stamp now) const {
  FollowInputs in;
  in.t = now.toSeconds();
  in.user_bound = identity_.userTrack() != 0;
  in.has_last_seen = last_seen_.has_value();
  if (last_seen_ && has_odometry_) {
    in.goal_reached = (robot_.position() - *last_seen_).norm() <= options_.goal_tolerance;
  }
  in.turned = turned_;
  in.drive_blocked = drive_blocked_;
  return in;
}

void FollowingStage::publishBehaviorState(Stamp now) {
  msg::BehaviorState state;
  state.header.stamp = now;
  state.behavior = "following";
  state.state = msg::followStateName(machine_.state());
  state.reason = machine_.reason();
  state.since = since_;
  for (auto kind : machine_.allowedCommands(inputs(now))) {
    state.allowed_commands.push_back(msg::commandKindName(kind));
  }
  bus_->publish(topics::kBehaviorState, std::move(state));
  state_published_ = true;
}

void FollowingStage::onEnter(const FollowTransition& transition) {
  if (transition.to == FollowStateKind::kSearching) {
    turned_ = 0.0;
    drive_blocked_ = false;
    // Drive to the newest position seen that the base fits at, not into the
    // wall end a sliding track left behind. If she was walking into a door
    // there, on into the doorway: the drive ends goal_tolerance short of
    // its goal, and short of the door its jambs hide the room she went into.
    turn_hint_ = 0;
    if (controller_.hasTrail() && has_odometry_) {
      std::vector<Eigen::Vector2d> obstacles = obstacles_.points();
      if (latest_scan_) {
        const auto newest = scanReturnsInOdom(robot_, *latest_scan_);
        obstacles.insert(obstacles.end(), newest.begin(), newest.end());
      }
      controller_.trimTrailToClearance(obstacles, options_.goal_clearance);
      const auto door = controller_.extendTrailThroughOpening(
          obstacles, options_.opening_lookahead, kTrailHeadingSpan, options_.goal_clearance,
          options_.goal_tolerance);
      if (door) {
        // She is in the part of the room the robot could not see from here
        // through the door: behind the wall on the robot's side of it.
        const Eigen::Vector2d from_door = robot_.position() - door->middle;
        const double side = door->through.x() * from_door.y() - door->through.y() * from_door.x();
        turn_hint_ = side >= 0.0 ? 1 : -1;
      }
      last_seen_ = controller_.lastTrailPoint();
    }
    last_phase_ = SearchPhase::kDrive;
  }
}

void FollowingStage::announce(Stamp now, const FollowTransition& transition) {
  since_ = now;
  onEnter(transition);
  if (!transition.speech.empty()) {
    msg::Speech speech;
    speech.header.stamp = now;
    speech.text = transition.speech;
    bus_->publish(topics::kSpeech, std::move(speech));
  }
  msg::Event event;
  event.header.stamp = now;
  event.kind = transition.event;
  event.detail = std::string(msg::followStateName(transition.from)) + " -> " +
                 msg::followStateName(transition.to) + ": " + transition.reason;
  event.source = "following";
  bus_->publish(topics::kEvents, std::move(event));
  publishBehaviorState(now);
}

void FollowingStage::update(Stamp now) {
  const double dt = last_update_ ? std::max(0.0, (now - *last_update_).toSeconds()) : 0.0;
  last_update_ = now;
  if (auto odometry = odometry_->takeLatest()) {
    robot_ = odometry->pose;
    has_odometry_ = true;
  }
  bool perceived = false;
  if (auto scan = scan_->takeLatest()) {
    latest_scan_ = scan;
    latest_sensor_ = scan->header.stamp;
    perceived = true;
    if (has_odometry_) obstacles_.add(scan->header.stamp, robot_, *scan);
  }
  // People and fusion arrive in stamp order within each topic; tracks first
  // so a fusion result's track ids refer to live tracks.
  for (const auto& tracks : people_->drain()) identity_.onTracks(*tracks);
  for (const auto& fusion : fusion_->drain()) identity_.onFusion(*fusion);
  const msg::TrackedPerson* user = identity_.user();
  double user_speed = 0.0;
  if (user != nullptr) {
    const Eigen::Vector2d position(user->x, user->y);
    // A coasting track is a prediction: straight on, also where the user
    // turned a corner. Only observed positions go into the trail and the
    // last position seen, so a search drives to where the user really was.
    if (!user->coasting) {
      controller_.addUserPosition(position);
      last_seen_ = position;
    }
    const Eigen::Vector2d away = position - robot_.position();
    if (away.norm() > 1e-6) user_speed = Eigen::Vector2d(user->vx, user->vy).dot(away.normalized());
  }
  if (identity_.userTrack() != bound_track_) {
    msg::Event event;
    event.header.stamp = now;
    event.kind = "recognition";
    event.detail = identity_.userTrack() != 0
                       ? "user bound to track " + std::to_string(identity_.userTrack())
                       : "user id released from track " + std::to_string(bound_track_);
    event.source = "following";
    bus_->publish(topics::kEvents, std::move(event));
    bound_track_ = identity_.userTrack();
  }

  if (!state_published_) publishBehaviorState(now);
  for (const auto& command : commands_->drain()) {
    // The recognition stage answers these (exactly one reply per command).
    if (msg::isEnrollmentCommand(command->kind)) continue;
    const auto outcome = machine_.handleCommand(command->kind, inputs(now));
    bus_->publish(topics::kCommandReply,
                  msg::CommandReply{command->id, outcome.accepted, outcome.reason,
                                    msg::followStateName(machine_.state())});
    if (outcome.transition) announce(now, *outcome.transition);
  }
  if (auto transition = machine_.update(inputs(now))) announce(now, *transition);
  if (machine_.searchPhase() != last_phase_) {
    if (machine_.searchPhase() == SearchPhase::kTurn) {
      turned_ = 0.0;
      // Turn first towards the part of the room behind a door that the robot
      // could not see (searching in a doorway); else towards the side of the
      // trail's end (where the user went).
      const Eigen::Vector2d target =
          controller_.hasTrail() ? controller_.lastTrailPoint() : robot_.position();
      const Eigen::Vector2d local = robot_.inverse().transformPoint(target);
      turn_direction_ =
          turn_hint_ != 0 ? static_cast<double>(turn_hint_) : (local.y() >= 0.0 ? 1.0 : -1.0);
    }
    last_phase_ = machine_.searchPhase();
  }

  msg::FollowState state;
  state.header = {now, frames::kOdom};
  state.state = machine_.state();
  state.target_track_id = identity_.userTrack();
  state.user_speed = user_speed;
  state.user_in_camera = user != nullptr && user->skeleton_body_id != 0;
  state.user_in_laser = user != nullptr && !user->coasting;
  state.search_phase = searchPhaseName(machine_.searchPhase());
  VelocityCommand command;
  switch (machine_.state()) {
    case FollowStateKind::kFollowing: {
      const FollowOutput out = controller_.track(robot_, controller_.keepDistance(user_speed),
                                                 user_speed, latest_scan_.get(), dt);
      command = out.command;
      state.heading_error = out.heading_error;
      state.goal_x = out.goal.x();
      state.goal_y = out.goal.y();
      state.steer_x = out.steer_point.x();
      state.steer_y = out.steer_point.y();
      state.safety_scale = out.safety_scale;
      break;
    }
    case FollowStateKind::kSearching:
      if (machine_.searchPhase() == SearchPhase::kDrive) {
        const FollowOutput out = controller_.track(robot_, 0.0, 0.0, latest_scan_.get(), dt);
        // Blocked: stopped, or crawling in the last tenth of the slow-down
        // band (a wall end ahead that the goal lies next to).
        drive_blocked_ = out.safety_scale < kBlockedSafetyScale;
        command = out.command;
        state.heading_error = out.heading_error;
        state.goal_x = out.goal.x();  // the trail's end: the last position seen
        state.goal_y = out.goal.y();
        state.steer_x = out.steer_point.x();
        state.steer_y = out.steer_point.y();
        state.safety_scale = out.safety_scale;
      } else if (machine_.searchPhase() == SearchPhase::kTurn) {
        command = controller_.turn(turn_direction_ * options_.search_turn_rate, dt);
        turned_ += std::abs(command.angular) * dt;
      } else {
        command = controller_.stop(dt);
      }
      break;
    default:
      command = controller_.stop(dt);
      break;
  }
  // Turning and waiting in a search: the goal is still where the drive went.
  if (machine_.state() == FollowStateKind::kSearching &&
      machine_.searchPhase() != SearchPhase::kDrive && last_seen_) {
    state.goal_x = last_seen_->x();
    state.goal_y = last_seen_->y();
  }
  if (user != nullptr) {
    state.distance = (Eigen::Vector2d(user->x, user->y) - robot_.position()).norm();
    state.target_x = user->x;
    state.target_y = user->y;
  }
  state.linear = command.linear;
  state.angular = command.angular;
  if (perceived) bus_->publish(topics::kFollowState, std::move(state));
  msg::BaseVelocity velocity;
  velocity.header.stamp = latest_sensor_;
  velocity.linear = command.linear;
  velocity.angular = command.angular;
  bus_->publish(topics::kCmdVel, std::move(velocity));
}

}  // namespace attendant::control
