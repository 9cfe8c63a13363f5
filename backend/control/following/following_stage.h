// The following behaviour in the pipeline (seed 001): binds the user's id
// to a laser track from the recognition results, runs the re-tracking state
// machine, answers every /command but ENROLL_* (the recognition stage's)
// with a /command_reply, and drives the base (/cmd_vel) with the follow
// controller. Publishes /following/state, /behavior/state, /speech ("target
// lost", "found you", ...) and /events (target_lost, search_started, user_reacquired, state).
#pragma once

#include <optional>

#include "backend/control/following/follow_controller.h"
#include "backend/control/following/follow_state_machine.h"
#include "backend/control/following/recent_obstacles.h"
#include "backend/control/following/user_identity.h"
#include "backend/runtime/stage.h"

namespace attendant::control {

struct FollowingOptions {
  FollowControllerOptions controller;
  FollowSearchOptions search;
  UserIdentityOptions identity;
  double goal_tolerance = 0.6;     // m
  double search_turn_rate = 0.7;   // rad/s
  double goal_clearance = 0.35;    // m, laser returns at least this far from the search goal
  double opening_lookahead = 1.5;  // m, a door the user walked into is looked for this far ahead

  static FollowingOptions fromConfig(const Config& config);
};

// Thread-safety: the pipeline calls it from one thread at a time.
class FollowingStage final : public Stage {
 public:
  std::string name() const override { return "following"; }
  bool handlesCommands() const override { return true; }
  Status connect(StageContext& context) override;
  void update(Stamp now) override;
  void applyConfig(const Config& config) override;

  const UserIdentity& identity() const { return identity_; }
  FollowStateKind state() const { return machine_.state(); }

 private:
  FollowInputs inputs(Stamp now) const;
  void announce(Stamp now, const FollowTransition& transition);
  void publishBehaviorState(Stamp now);
  void onEnter(const FollowTransition& transition);

  Bus* bus_ = nullptr;
  FollowingOptions options_;
  FollowStateMachine machine_;
  FollowController controller_;
  UserIdentity identity_;
  MailboxHandle<msg::Command> commands_;
  MailboxHandle<msg::PeopleTracks> people_;
  MailboxHandle<msg::FusionResult> fusion_;
  MailboxHandle<msg::Odometry> odometry_;
  MailboxHandle<msg::LaserScan> scan_;
  std::shared_ptr<const msg::LaserScan> latest_scan_;
  RecentObstacles obstacles_;  // what the laser saw stay put, for the search
  Pose2D robot_;
  bool has_odometry_ = false;
  std::optional<Eigen::Vector2d> last_seen_;
  std::uint32_t bound_track_ = 0;
  double turned_ = 0.0;
  bool drive_blocked_ = false;  // the last search drive step was stopped by the safety check
  double turn_direction_ = 1.0;
  int turn_hint_ = 0;  // searching in a doorway: the way to turn first (+1 left, -1 right, 0 none)
  SearchPhase last_phase_ = SearchPhase::kNone;
  std::optional<Stamp> last_update_;
  Stamp since_;
  Stamp latest_sensor_;
  bool state_published_ = false;
};

}  // namespace attendant::control
