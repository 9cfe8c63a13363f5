// The re-tracking state machine of the following robot (thesis 3.2,
// figure 3-2), with the operator's commands:
//
//   IDLE --FOLLOW_ME--> TRACKING --user recognised--> FOLLOWING
//   FOLLOWING --user lost by laser and camera--> LOST --pause--> SEARCHING
//   SEARCHING: drive to the last position seen (or until stopped by the
//              safety check for blocked_timeout), turn on the spot, wait;
//              user recognised again --> FOLLOWING ("found you");
//              nobody verified after the wait --> TRACKING
//   STOP_FOLLOWING, STOP, EMERGENCY_STOP --> IDLE;  SEARCH --> SEARCHING
//
// Commands that the state does not allow are refused with a reason. Pure
// logic over plain inputs, no I/O; the stage turns transitions into speech,
// events and motion.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend/msgs/following_msgs.h"
#include "backend/msgs/operation_msgs.h"

namespace attendant::control {

using FollowStateKind = msg::FollowState::State;

enum class SearchPhase { kNone, kDrive, kTurn, kWait };
const char* searchPhaseName(SearchPhase phase);

struct FollowTransition {
  FollowStateKind from = FollowStateKind::kIdle;
  FollowStateKind to = FollowStateKind::kIdle;
  std::string reason;
  std::string speech;  // what the robot says; empty for nothing
  std::string event;   // event kind: "state", "target_lost", "search_started", "user_reacquired"
};

struct FollowCommandOutcome {
  bool accepted = false;
  std::string reason;
  std::optional<FollowTransition> transition;
};

struct FollowSearchOptions {
  double lost_pause = 0.5;       // s
  double turn_angle = 6.283;     // rad
  double wait = 10.0;            // s
  double drive_timeout = 20.0;   // s
  double blocked_timeout = 2.0;  // s the safety check may stop the drive before it turns
};

// What the stage observed this step.
struct FollowInputs {
  double t = 0.0;              // s
  bool user_bound = false;     // a live track carries the user's id
  bool has_last_seen = false;  // the user was seen at some point
  bool goal_reached = false;   // searching: at the last position seen
  double turned = 0.0;         // rad, turned since the turn phase began
  bool drive_blocked = false;  // searching: the safety check stops the drive
};

// Not thread-safe.
class FollowStateMachine {
 public:
  explicit FollowStateMachine(FollowSearchOptions options = {}) : options_(options) {}

  FollowCommandOutcome handleCommand(msg::CommandKind kind, const FollowInputs& inputs);
  // Advances time-driven and perception-driven transitions.
  std::optional<FollowTransition> update(const FollowInputs& inputs);

  FollowStateKind state() const { return state_; }
  SearchPhase searchPhase() const { return phase_; }
  const std::string& reason() const { return reason_; }
  double phaseStarted() const { return phase_started_; }
  std::vector<msg::CommandKind> allowedCommands(const FollowInputs& inputs) const;
  void setOptions(const FollowSearchOptions& options) { options_ = options; }

 private:
  FollowTransition go(FollowStateKind to, double t, std::string reason, std::string speech,
                      std::string event);
  std::optional<std::string> refusal(msg::CommandKind kind, const FollowInputs& inputs) const;

  FollowSearchOptions options_;
  FollowStateKind state_ = FollowStateKind::kIdle;
  SearchPhase phase_ = SearchPhase::kNone;
  std::string reason_ = "started";
  double state_started_ = 0.0;
  double phase_started_ = 0.0;
  double blocked_since_ = -1.0;  // s, start of the current safety stop in the drive; -1 none
};

}  // namespace attendant::control
