#include "backend/control/escort/escort_state_machine.h"

#include <algorithm>

namespace attendant::control {
namespace {

using Kind = msg::CommandKind;
constexpr Kind kForward = ::attendant::Command_Kind_GO_FORWARD;
constexpr Kind kBackward = ::attendant::Command_Kind_GO_BACKWARD;
constexpr Kind kLeft = ::attendant::Command_Kind_TURN_LEFT;
constexpr Kind kRight = ::attendant::Command_Kind_TURN_RIGHT;
constexpr Kind kStop = ::attendant::Command_Kind_STOP;
constexpr Kind kEmergency = ::attendant::Command_Kind_EMERGENCY_STOP;
constexpr Kind kLeave = ::attendant::Command_Kind_LEAVE_WHEELCHAIR;
constexpr Kind kReturn = ::attendant::Command_Kind_RETURN_TO_WHEELCHAIR;
constexpr Kind kHandOver = ::attendant::Command_Kind_HAND_OVER;

bool isPushing(EscortState s) {
  return s == EscortState::kPushingForward || s == EscortState::kPushingBackward ||
         s == EscortState::kTurningLeft || s == EscortState::kTurningRight;
}

bool isAwayFromChair(EscortState s) {
  return s == EscortState::kWalkingToObject || s == EscortState::kPickingUp ||
         s == EscortState::kReturning || s == EscortState::kRecognisingBar;
}

}  // namespace

const char* escortStateName(EscortState state) {
  switch (state) {
    case EscortState::kWaiting:
      return "waiting_for_instruction";
    case EscortState::kPushingForward:
      return "pushing_forward";
    case EscortState::kPushingBackward:
      return "pushing_backward";
    case EscortState::kTurningLeft:
      return "turning_left";
    case EscortState::kTurningRight:
      return "turning_right";
    case EscortState::kSuspended:
      return "suspended";
    case EscortState::kWaitingForPointing:
      return "waiting_for_pointing";
    case EscortState::kWalkingToObject:
      return "walking_to_object";
    case EscortState::kPickingUp:
      return "picking_up";
    case EscortState::kReturning:
      return "returning";
    case EscortState::kRecognisingBar:
      return "recognising_bar";
    case EscortState::kGrasping:
      return "grasping";
    case EscortState::kWaitingForFace:
      return "waiting_for_face";
  }
  return "unknown";
}

bool escortStatePushes(const std::string& state_name) {
  for (EscortState s : {EscortState::kPushingForward, EscortState::kPushingBackward,
                        EscortState::kTurningLeft, EscortState::kTurningRight}) {
    if (state_name == escortStateName(s)) return true;
  }
  return false;
}

const char* escortEventName(EscortEvent event) {
  switch (event) {
    case EscortEvent::kObstacleAhead:
      return "obstacle_ahead";
    case EscortEvent::kCollision:
      return "collision";
    case EscortEvent::kStopGesture:
      return "stop_gesture";
    case EscortEvent::kArrivedAtObject:
      return "arrived_at_object";
    case EscortEvent::kObjectPicked:
      return "object_picked";
    case EscortEvent::kArrivedAtChair:
      return "arrived_at_chair";
    case EscortEvent::kBarRecognised:
      return "bar_recognised";
    case EscortEvent::kGrasped:
      return "grasped";
    case EscortEvent::kFaceFound:
      return "face_found";
    case EscortEvent::kObjectNotFound:
      return "object_not_found";
    case EscortEvent::kPickFailed:
      return "pick_failed";
    case EscortEvent::kBarMisaligned:
      return "bar_misaligned";
    case EscortEvent::kGraspFailed:
      return "grasp_failed";
  }
  return "unknown";
}

Transition EscortStateMachine::moveTo(EscortState next, std::string reason, std::string speech) {
  Transition transition{state_, next, std::move(reason), std::move(speech)};
  state_ = next;
  reason_ = transition.reason;
  return transition;
}

bool EscortStateMachine::holdingBar() const {
  return !isAwayFromChair(state_) && state_ != EscortState::kGrasping && !away_;
}

std::vector<msg::CommandKind> EscortStateMachine::allowedCommands() const {
  std::vector<Kind> allowed{kStop, kEmergency};  // always: safety first
  const bool idle = state_ == EscortState::kWaiting || state_ == EscortState::kSuspended;
  if ((idle || isPushing(state_)) && holdingBar()) {
    for (Kind k : {kForward, kBackward, kLeft, kRight}) allowed.push_back(k);
  }
  if (idle && holdingBar() && !carrying_object_) allowed.push_back(kLeave);
  if (state_ == EscortState::kWaitingForPointing) {
    // Pointing is the answer; an operator gives the same directions with the pad.
    for (Kind k : {kForward, kLeft, kRight}) allowed.push_back(k);
  }
  if (state_ == EscortState::kWalkingToObject || state_ == EscortState::kPickingUp ||
      state_ == EscortState::kWaitingForPointing || (state_ == EscortState::kSuspended && away_)) {
    allowed.push_back(kReturn);
  }
  if (state_ == EscortState::kWaitingForFace) allowed.push_back(kHandOver);
  return allowed;
}

EscortStateMachine::Outcome EscortStateMachine::handleCommand(msg::CommandKind kind) {
  Outcome outcome;
  const auto allowed = allowedCommands();
  if (std::find(allowed.begin(), allowed.end(), kind) == allowed.end()) {
    outcome.reason = msg::commandKindName(kind) + " is not accepted while " +
                     escortStateName(state_) +
                     (kind == ::attendant::Command_Kind_FOLLOW_ME ||
                              kind == ::attendant::Command_Kind_STOP_FOLLOWING ||
                              kind == ::attendant::Command_Kind_SEARCH
                          ? " (a following instruction; this robot escorts a wheelchair)"
                      : msg::isEnrollmentCommand(kind)
                          ? " (enrollment belongs to the following robot's recognition)"
                          : "");
    return outcome;
  }
  outcome.accepted = true;
  const bool resuming = state_ == EscortState::kSuspended;
  if (state_ == EscortState::kWaitingForPointing &&
      (kind == kForward || kind == kLeft || kind == kRight)) {
    away_ = true;
    outcome.transition =
        moveTo(EscortState::kWalkingToObject, "pointed " + msg::commandKindName(kind),
               "I see it. I will fetch it for you. Please wait here.");
    outcome.reason = "now " + std::string(escortStateName(state_));
    return outcome;
  }
  switch (kind) {
    case kForward:
    case kBackward:
    case kLeft:
    case kRight: {
      const EscortState next = kind == kForward    ? EscortState::kPushingForward
                               : kind == kBackward ? EscortState::kPushingBackward
                               : kind == kLeft     ? EscortState::kTurningLeft
                                                   : EscortState::kTurningRight;
      if (next == state_) {
        outcome.reason = std::string("already ") + escortStateName(state_);
        return outcome;
      }
      // After a suspension the attitude statistics are learnt afresh, so the
      // terrain that stopped the robot becomes the new normal.
      relearn_requested_ = resuming || state_ == EscortState::kWaiting;
      static const char* kSpeech[] = {"Going forward.", "Going backward.", "Turning left.",
                                      "Turning right."};
      const int index = kind == kForward ? 0 : kind == kBackward ? 1 : kind == kLeft ? 2 : 3;
      outcome.transition = moveTo(next, msg::commandKindName(kind), kSpeech[index]);
      break;
    }
    case kStop:
    case kEmergency:
      if (state_ == EscortState::kSuspended && kind == kStop) {
        outcome.reason = "already stopped";
        return outcome;
      }
      away_ = away_ || isAwayFromChair(state_);
      outcome.transition =
          moveTo(EscortState::kSuspended, kind == kEmergency ? "emergency stop" : "stop requested",
                 kind == kEmergency ? "Emergency stop." : "Stopping. Tell me where to go next.");
      break;
    case kLeave:
      outcome.transition = moveTo(EscortState::kWaitingForPointing, "leave requested",
                                  "What shall I fetch? Please point at it.");
      break;
    case kReturn:
      if (state_ == EscortState::kWaitingForPointing) {
        // Nothing was pointed at: the hands never left the bar.
        outcome.transition =
            moveTo(EscortState::kWaiting, "fetch cancelled", "All right. Tell me where to go.");
        break;
      }
      outcome.transition =
          moveTo(EscortState::kReturning, "return requested", "Coming back to the wheelchair.");
      break;
    case kHandOver:
      carrying_object_ = false;
      outcome.transition = moveTo(EscortState::kWaiting, "handed over on request", "Here you are.");
      break;
    default:
      break;
  }
  outcome.reason = outcome.transition ? "now " + std::string(escortStateName(state_)) : "";
  return outcome;
}

std::optional<Transition> EscortStateMachine::handleEvent(EscortEvent event) {
  switch (event) {
    case EscortEvent::kObstacleAhead:
      if (state_ == EscortState::kPushingForward || state_ == EscortState::kTurningLeft ||
          state_ == EscortState::kTurningRight) {
        return moveTo(EscortState::kSuspended, "obstacle ahead",
                      "There is an obstacle ahead. I stopped.");
      }
      break;
    case EscortEvent::kCollision:
      if (isPushing(state_)) {
        return moveTo(EscortState::kSuspended, "collision detected from attitude",
                      "I felt a bump and stopped.");
      }
      break;
    case EscortEvent::kStopGesture:
      if (isPushing(state_)) {
        return moveTo(EscortState::kSuspended, "stop gesture", "Stopping.");
      }
      break;
    case EscortEvent::kArrivedAtObject:
      if (state_ == EscortState::kWalkingToObject) {
        return moveTo(EscortState::kPickingUp, "arrived at the object", "Picking it up.");
      }
      break;
    case EscortEvent::kObjectPicked:
      if (state_ == EscortState::kPickingUp) {
        carrying_object_ = true;
        return moveTo(EscortState::kReturning, "object picked up", "I have it. Coming back.");
      }
      break;
    case EscortEvent::kArrivedAtChair:
      if (state_ == EscortState::kReturning) {
        return moveTo(EscortState::kRecognisingBar, "back at the wheelchair",
                      "Looking for the grip bar.");
      }
      break;
    case EscortEvent::kBarMisaligned:
      if (state_ == EscortState::kRecognisingBar) {
        return moveTo(EscortState::kReturning, "stepping up to the grip bar",
                      "Getting closer to the wheelchair.");
      }
      break;
    case EscortEvent::kBarRecognised:
      if (state_ == EscortState::kRecognisingBar) {
        return moveTo(EscortState::kGrasping, "grip bar recognised", "Taking the wheelchair.");
      }
      break;
    case EscortEvent::kGraspFailed:
      if (state_ == EscortState::kGrasping) {
        if (++grasp_failures_ >= kMaxGraspAttempts) {
          grasp_failures_ = 0;
          return moveTo(EscortState::kSuspended, "could not grasp the grip bar",
                        "I cannot get hold of the wheelchair. Please help me.");
        }
        return moveTo(EscortState::kRecognisingBar, "missed the grip bar",
                      "Missed. Looking at the grip bar again.");
      }
      break;
    case EscortEvent::kObjectNotFound:
      if (state_ == EscortState::kWalkingToObject) {
        return moveTo(EscortState::kSuspended, "object not found",
                      "I cannot find it. Tell me to come back.");
      }
      break;
    case EscortEvent::kPickFailed:
      if (state_ == EscortState::kPickingUp) {
        return moveTo(EscortState::kSuspended, "could not pick it up",
                      "I cannot pick it up. Tell me to come back.");
      }
      break;
    case EscortEvent::kGrasped:
      if (state_ == EscortState::kGrasping) {
        away_ = false;
        grasp_failures_ = 0;
        if (carrying_object_) {
          return moveTo(EscortState::kWaitingForFace, "holding the bar with the object",
                        "I have your object. Please look back to take it.");
        }
        return moveTo(EscortState::kWaiting, "holding the bar", "Ready. Tell me where to go.");
      }
      break;
    case EscortEvent::kFaceFound:
      if (state_ == EscortState::kWaitingForFace) {
        carrying_object_ = false;
        return moveTo(EscortState::kWaiting, "the user looked back: object handed over",
                      "Here you are.");
      }
      break;
  }
  return std::nullopt;
}

EscortStateMachine::Motion EscortStateMachine::motion(double push_speed, double turn_rate) const {
  switch (state_) {
    case EscortState::kPushingForward:
      return {push_speed, 0.0};
    case EscortState::kPushingBackward:
      return {-0.6 * push_speed, 0.0};  // backing up is slower: the user cannot see behind
    case EscortState::kTurningLeft:
      return {0.0, turn_rate};
    case EscortState::kTurningRight:
      return {0.0, -turn_rate};
    default:
      // Away from the chair the fetch task steers (EscortStage); otherwise the robot stands.
      return {};
  }
}

bool EscortStateMachine::consumeRelearnRequest() {
  const bool requested = relearn_requested_;
  relearn_requested_ = false;
  return requested;
}

}  // namespace attendant::control
