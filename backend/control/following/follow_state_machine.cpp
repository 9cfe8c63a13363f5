#include "backend/control/following/follow_state_machine.h"

namespace attendant::control {
namespace {

using K = FollowStateKind;
constexpr auto kFollowMe = ::attendant::Command_Kind_FOLLOW_ME;
constexpr auto kStopFollowing = ::attendant::Command_Kind_STOP_FOLLOWING;
constexpr auto kSearch = ::attendant::Command_Kind_SEARCH;
constexpr auto kStop = ::attendant::Command_Kind_STOP;
constexpr auto kEmergencyStop = ::attendant::Command_Kind_EMERGENCY_STOP;

}  // namespace

const char* searchPhaseName(SearchPhase phase) {
  switch (phase) {
    case SearchPhase::kDrive:
      return "drive";
    case SearchPhase::kTurn:
      return "turn";
    case SearchPhase::kWait:
      return "wait";
    case SearchPhase::kNone:
      break;
  }
  return "";
}

FollowTransition FollowStateMachine::go(K to, double t, std::string reason, std::string speech,
                                        std::string event) {
  FollowTransition transition{state_, to, reason, std::move(speech), std::move(event)};
  state_ = to;
  reason_ = std::move(reason);
  state_started_ = t;
  phase_ = to == K::kSearching ? SearchPhase::kDrive : SearchPhase::kNone;
  phase_started_ = t;
  blocked_since_ = -1.0;
  return transition;
}

std::optional<std::string> FollowStateMachine::refusal(msg::CommandKind kind,
                                                       const FollowInputs& inputs) const {
  switch (kind) {
    case kFollowMe:
      if (state_ == K::kIdle) return std::nullopt;
      return std::string("already ") + (state_ == K::kTracking    ? "waiting for the user"
                                        : state_ == K::kFollowing ? "following"
                                                                  : "looking for the user");
    case kStopFollowing:
      if (state_ == K::kIdle) return std::string("not following");
      return std::nullopt;
    case kSearch:
      if (state_ == K::kIdle) return std::string("not following: say FOLLOW_ME first");
      if (state_ == K::kSearching) return std::string("already searching");
      if (!inputs.has_last_seen) return std::string("the user has not been seen yet");
      return std::nullopt;
    case kStop:
    case kEmergencyStop:
      return std::nullopt;
    default:
      return msg::commandKindName(kind) + " is not a following command";
  }
}

std::vector<msg::CommandKind> FollowStateMachine::allowedCommands(
    const FollowInputs& inputs) const {
  std::vector<msg::CommandKind> out;
  for (auto kind : {kFollowMe, kStopFollowing, kSearch, kStop, kEmergencyStop}) {
    if (!refusal(kind, inputs)) out.push_back(kind);
  }
  return out;
}

FollowCommandOutcome FollowStateMachine::handleCommand(msg::CommandKind kind,
                                                       const FollowInputs& inputs) {
  FollowCommandOutcome outcome;
  if (auto why = refusal(kind, inputs)) {
    outcome.reason = *why;
    return outcome;
  }
  outcome.accepted = true;
  const double t = inputs.t;
  switch (kind) {
    case kFollowMe:
      if (inputs.user_bound) {
        outcome.transition =
            go(K::kFollowing, t, "follow me: user recognised", "following you", "state");
      } else {
        outcome.transition = go(K::kTracking, t, "follow me: waiting to recognise the user",
                                "looking for you", "state");
      }
      outcome.reason = outcome.transition->reason;
      break;
    case kSearch:
      outcome.transition = go(K::kSearching, t, "search command", "searching", "search_started");
      outcome.reason = "searching at the last position seen";
      break;
    case kStop:
    case kEmergencyStop:
      if (state_ == K::kIdle) {
        outcome.reason = "stopped";
        break;
      }
      [[fallthrough]];
    default:
      outcome.transition = go(K::kIdle, t, msg::commandKindName(kind), "stopping", "state");
      outcome.reason = "stopped following";
      break;
  }
  return outcome;
}

std::optional<FollowTransition> FollowStateMachine::update(const FollowInputs& inputs) {
  const double t = inputs.t;
  switch (state_) {
    case K::kIdle:
      return std::nullopt;
    case K::kTracking:
      if (inputs.user_bound) {
        return go(K::kFollowing, t, "user recognised", "following you", "state");
      }
      return std::nullopt;
    case K::kFollowing:
      if (!inputs.user_bound) {
        return go(K::kLost, t, "user lost by laser and camera", "target lost", "target_lost");
      }
      return std::nullopt;
    case K::kLost:
      if (inputs.user_bound)
        return go(K::kFollowing, t, "user reacquired", "found you", "user_reacquired");
      if (t - state_started_ >= options_.lost_pause) {
        return go(K::kSearching, t, "searching at the last position seen", "searching",
                  "search_started");
      }
      return std::nullopt;
    case K::kSearching:
      if (inputs.user_bound) {
        return go(K::kFollowing, t, "user reacquired", "found you", "user_reacquired");
      }
      if (phase_ == SearchPhase::kDrive) {
        if (!inputs.drive_blocked) {
          blocked_since_ = -1.0;
        } else if (blocked_since_ < 0.0) {
          blocked_since_ = t;
        }
      }
      if (phase_ == SearchPhase::kDrive &&
          (inputs.goal_reached || t - phase_started_ >= options_.drive_timeout ||
           (blocked_since_ >= 0.0 && t - blocked_since_ >= options_.blocked_timeout))) {
        phase_ = SearchPhase::kTurn;
        phase_started_ = t;
      } else if (phase_ == SearchPhase::kTurn && inputs.turned >= options_.turn_angle) {
        phase_ = SearchPhase::kWait;
        phase_started_ = t;
      } else if (phase_ == SearchPhase::kWait && t - phase_started_ >= options_.wait) {
        return go(K::kTracking, t, "user not found; waiting for the user", "waiting for you",
                  "state");
      }
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace attendant::control
