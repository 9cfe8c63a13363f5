// The wheelchair-escort behaviour (seed 000) as a table-driven state
// machine: what the humanoid does, which instructions it accepts in each
// state, and what it tells the user at every switch.
//
// Inputs are commands (operator buttons, remote consoles and recognised
// gestures all arrive as the same Command kinds) and perception events.
// Outputs are the state, the walking velocity and the speech text.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend/msgs/operation_msgs.h"

namespace attendant::control {

enum class EscortState {
  kWaiting,  // holding the bar, waiting for an instruction
  kPushingForward,
  kPushingBackward,
  kTurningLeft,
  kTurningRight,
  kSuspended,           // stopped by an obstacle, a collision or a stop; waits for an instruction
  kWaitingForPointing,  // asked to fetch something: waits for the user to point at it
  kWalkingToObject,     // released the bar, walking to the object the user pointed at
  kPickingUp,
  kReturning,       // walking back to where the wheelchair was left
  kRecognisingBar,  // looking for the grip bar with the particle filter
  kGrasping,
  kWaitingForFace,  // holding the object until the user looks back
};
const char* escortStateName(EscortState state);
// Whether the state (by escortStateName) walks the chair: pushing or turning.
bool escortStatePushes(const std::string& state_name);

// Perception and body events the behaviour reacts to.
enum class EscortEvent {
  kObstacleAhead,  // the visual obstacle check wants a stop
  kCollision,      // the attitude monitor saw an outlier
  kStopGesture,    // a raised hand entered the robot's space
  kArrivedAtObject,
  kObjectPicked,
  kArrivedAtChair,
  kBarRecognised,  // the bar filter converged, the bar within the arms' reach
  kGrasped,
  kFaceFound,       // the user looked back
  kObjectNotFound,  // walked the pointed direction without seeing the object
  kPickFailed,      // the hand closed on nothing, or the object was out of reach
  kBarMisaligned,   // the bar is found but too far from the holding position: step up to it
  kGraspFailed,     // the hands missed the bar
};
const char* escortEventName(EscortEvent event);

// A state change, with why it happened and what the robot says.
struct Transition {
  EscortState from;
  EscortState to;
  std::string reason;
  std::string speech;
};

// Grasp attempts before the robot gives up and asks for help.
inline constexpr int kMaxGraspAttempts = 3;

// Not thread-safe; owned by the escort stage.
class EscortStateMachine {
 public:
  struct Outcome {
    bool accepted = false;
    std::string reason;                    // why refused, or what it started
    std::optional<Transition> transition;  // set when the state changed
  };

  EscortState state() const { return state_; }
  const std::string& reason() const { return reason_; }
  // Command kinds accepted in the current state (names as in operation.proto).
  std::vector<msg::CommandKind> allowedCommands() const;

  Outcome handleCommand(msg::CommandKind kind);
  // Events that do not apply in the current state change nothing.
  std::optional<Transition> handleEvent(EscortEvent event);

  // The walking velocity the state asks for: forward m/s, turn rad/s.
  struct Motion {
    double linear = 0.0;
    double angular = 0.0;
  };
  Motion motion(double push_speed, double turn_rate) const;
  // Whether the hands are on the grip bar in this state.
  bool holdingBar() const;
  // Picked up and not yet handed over to the user.
  bool carryingObject() const { return carrying_object_; }
  // Whether a fresh attitude-learning period should start (after a resume).
  bool consumeRelearnRequest();

 private:
  Transition moveTo(EscortState next, std::string reason, std::string speech);

  EscortState state_ = EscortState::kWaiting;
  std::string reason_ = "started: waiting for an instruction";
  bool relearn_requested_ = false;
  int grasp_failures_ = 0;        // since arriving back at the chair
  bool away_ = false;             // the hands are off the bar (between leave and grasp)
  bool carrying_object_ = false;  // picked up, not yet handed over
};

}  // namespace attendant::control
