// Fetching what the seated user pointed at (seed 000, experiment VI.A): let
// go of the grip bar, back away, walk along the pointed direction until the
// object is seen, walk up to it, pick it up, walk back to where the chair was
// left (by odometry, which drifts), find the bar again with the particle
// filter, step up to it when it is not where the hands can reach, and grasp
// it. The state machine decides what happens next; this task does the
// walking, tells the arms what to do and reports the events that move the
// machine on (arrived, picked, back at the chair, bar recognised, grasped).
//
// Frames: the odometry frame for everything remembered (the robot moves);
// perception arrives in the base frame and is converted with the newest
// odometry pose. Not thread-safe; owned by the escort stage.
#pragma once

#include <optional>
#include <vector>

#include "backend/control/escort/escort_state_machine.h"
#include "backend/control/escort/goal_navigator.h"
#include "backend/core/config/config.h"
#include "backend/msgs/escort_msgs.h"
#include "backend/msgs/manipulation_msgs.h"

namespace attendant::control {

struct FetchOptions {
  double walk_speed = 0.25;             // m/s
  double turn_rate = 0.4;               // rad/s
  double back_off = 0.45;               // m, straight back from the bar before turning away
  double search_distance = 2.5;         // m along the pointed ray from the hand
  double view_distance = 1.5;           // m: the search walk stops this short of its end
  double ray_corridor = 0.5;            // m: objects farther from the ray were not pointed at
  double reach_distance = 0.5;          // m, base centre to object when picking
  int object_confirm = 3;               // agreeing detections before walking up to it
  double object_agreement = 0.10;       // m, detections this close to their median agree
  Pose2D bar_nominal{0.625, 0.0, 0.0};  // the bar model frame when holding (base frame)
  double bar_alignment_xy = 0.06;       // m: farther from nominal, step up to the bar first
  double bar_alignment_yaw = 0.1;       // rad
  int bar_confirm = 5;                  // converged, steady estimates in a row before deciding
  double bar_steady_xy = 0.005;         // m: the window's estimates stay this close to their mean
  double bar_steady_yaw = 0.01;         // rad
  double bar_settle_s = 0.5;            // s after arriving before estimates count
  int max_alignments = 3;               // then grasp with what there is

  static FetchOptions fromConfig(const Config& config);
};

// What a pointing gesture (or the operator's pad) said: a ray in the base frame.
struct PointedRay {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();      // m, the hand
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit
};

class FetchTask {
 public:
  explicit FetchTask(FetchOptions options = {});

  struct Inputs {
    Stamp now;
    EscortState state = EscortState::kWaiting;
    std::optional<Pose2D> odometry;                 // newest robot pose, odometry frame
    const msg::ArmState* arm = nullptr;             // newest, or nullptr
    const msg::DetectedObjects* objects = nullptr;  // new this update, or nullptr
    const msg::WheelchairEstimate* bar = nullptr;   // new this update, or nullptr
  };
  struct Output {
    double linear = 0.0;   // m/s
    double angular = 0.0;  // rad/s
    std::optional<msg::ArmCommand> arm;
    std::optional<EscortEvent> event;
  };

  // Starts a fetch: the machine has just entered walking_to_object. `ray`
  // in the base frame at `odometry`, the robot still holding the bar.
  void begin(const PointedRay& ray, const Pose2D& odometry);
  Output update(const Inputs& in);
  // The arm command that gives the carried object to the user.
  msg::ArmCommand handOver(Stamp now);

  // For the console and tests.
  const char* phaseName() const;
  std::optional<Eigen::Vector2d> objectInOdom() const { return object_; }
  // The bar estimate the grasp was aimed with (base frame), once decided.
  std::optional<Pose2D> graspedBarEstimate() const { return bar_decided_; }

 private:
  enum class Phase {
    kIdle,
    kReleasing,
    kBackingOff,
    kSearching,
    kApproaching,
    kPicking,
    kReturnBackOff,
    kReturnFinal,
    kRecognising,
    kAligning,
    kGrasping,
  };

  void onStateEntered(EscortState state, const Inputs& in, Output* out);
  // Steers towards goal_; true on arrival.
  bool walk(const Pose2D& pose, Output* out);
  void setGoal(const NavigationGoal& goal);
  void observeObjects(const msg::DetectedObjects& objects, const Pose2D& pose);
  void observeBar(const msg::WheelchairEstimate& bar, const Pose2D& pose, Output* out);
  std::optional<bool> armResult(const Inputs& in) const;  // nullopt: not finished
  msg::ArmCommand armCommand(Stamp now, msg::ArmAction action);
  Pose2D releasePoseBackedOff() const;

  FetchOptions options_;
  GoalNavigator navigator_;
  Phase phase_ = Phase::kIdle;
  EscortState last_state_ = EscortState::kWaiting;
  Pose2D release_pose_;  // odometry frame, where the bar was let go
  Eigen::Vector2d ray_origin_ = Eigen::Vector2d::Zero();      // odometry frame
  Eigen::Vector2d ray_direction_ = Eigen::Vector2d::UnitX();  // odometry frame
  std::vector<Eigen::Vector2d> sightings_;  // odometry frame, candidates on the ray
  std::optional<Eigen::Vector2d> object_;   // odometry frame, once confirmed
  Eigen::Vector2d approach_direction_ = Eigen::Vector2d::UnitX();
  NavigationGoal goal_;
  std::uint64_t next_arm_id_ = 1;
  std::uint64_t awaited_arm_id_ = 0;  // 0: nothing awaited
  Stamp recognising_since_;
  std::vector<Pose2D> bar_window_;  // the latest converged estimates, oldest first
  std::optional<Pose2D> bar_decided_;
  int alignments_ = 0;
};

}  // namespace attendant::control
