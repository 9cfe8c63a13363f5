// Following quality of a run, scored against the simulator's ground truth:
// distance to the user, time in the 1.5-2.1 m band, the person actually
// followed, recognition decisions per skeleton, lost/reacquired events and
// id switches of the user's track. Shared by the scenario tests and
// `attendant-backend --summary-json`, so both report the same numbers.
//
// The caller feeds the bus messages in publication order; the recorder
// subscribes to nothing itself. Ground truth is read for scoring only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backend/msgs/following_msgs.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/msgs/sensor_msgs.h"

namespace attendant::control {

// The lower and upper edge of the follow band (m) and the radius within
// which the followed track counts as at the user after a reacquisition (m).
inline constexpr double kFollowBandMin = 1.5;
inline constexpr double kFollowBandMax = 2.1;
inline constexpr double kAtPersonRadius = 0.7;
// A following sample counts as "following the wrong person" only when the
// followed track is on someone else: its position (map frame) is more than
// kWrongPersonMinUserOffset from the user AND nearer to another person than
// to the user. A pedestrian brushing past the user while the track stays on
// the user (within 0.5 m of her) is not a wrong-person sample, however close
// the pedestrian comes. (m)
inline constexpr double kWrongPersonMinUserOffset = 0.5;

// One /following/state sample with the ground truth at that time.
struct FollowSample {
  double t = 0.0;            // s
  int state = 0;             // msg::FollowState::State
  std::uint32_t target = 0;  // followed track id, 0 = none
  double distance = 0.0;     // m, robot to the user (ground truth)
  double linear = 0.0;       // m/s commanded
  double user_speed = 0.0;   // m/s, the user's track speed away from the robot
  bool in_camera = false;
  bool in_laser = false;
  // Ground truth positions in the map frame (m) and the followed track's
  // position mapped into it (valid when target != 0).
  double robot_x = 0.0, robot_y = 0.0;
  double user_x = 0.0, user_y = 0.0;
  double target_x = 0.0, target_y = 0.0;
  // What the controller commanded and why (for tracing a run): angular
  // speed (rad/s), the laser safety scale (1), the steering goal mapped into
  // the map frame (m) and the search phase ("" outside SEARCHING).
  double angular = 0.0;
  double safety_scale = 1.0;
  double goal_x = 0.0, goal_y = 0.0;
  std::string search_phase;
};

struct FollowMetrics {
  int samples = 0;  // /following/state samples after FOLLOW_ME with a user in the truth
  int following_samples = 0;
  double user_distance_mean = 0.0;  // m, while following
  double user_distance_min = 1e9;   // m, after FOLLOW_ME (any state)
  double time_in_band_frac = 0.0;   // kFollowBandMin..kFollowBandMax, while following
  double following_frac = 0.0;      // share of time after FOLLOW_ME spent following
  int wrong_person_samples = 0;     // following samples on someone else (kWrongPersonMinUserOffset)
  int wrong_person_events = 0;      // runs of such samples
  int target_lost = 0;
  int reacquired = 0;
  double reacquire_time_max = 0.0;        // s, target lost -> user reacquired
  std::vector<double> target_lost_times;  // s
  std::vector<double> reacquired_times;   // s
  int user_id_switches = 0;
  // The re-tracking events in order ("target_lost", "search_started",
  // "user_reacquired").
  std::vector<std::string> retracking;
  double first_following_time = -1.0;  // s, first sample in FOLLOWING
  int after_reacquire_samples = 0;     // following samples after the last reacquisition
  int after_reacquire_on_user = 0;     // of which the followed track is at the user
  // Recognition decisions per skeleton and frame against ground truth.
  int tp = 0, fp = 0, fn = 0, tn = 0, undecided = 0;
  std::vector<FollowSample> trace;

  double accuracy() const;
  double far() const;  // FP / (FP + TN)
  double frr() const;  // FN / (FN + TP)
};

// Not thread-safe: the caller serialises the calls (bus callbacks of one
// backend arrive on the stepping thread).
class FollowMetricsRecorder {
 public:
  void onGroundTruth(const std::shared_ptr<const msg::GroundTruth>& truth) { truth_ = truth; }
  void onOdometry(const std::shared_ptr<const msg::Odometry>& odometry) { odometry_ = odometry; }
  void onEvent(const msg::Event& event);
  // An accepted command (FOLLOW_ME) starts the scoring.
  void onCommandReply(const msg::CommandReply& reply);
  void onFollowState(const msg::FollowState& state);
  void onFusion(const msg::FusionResult& fusion);

  // Whether a command was accepted (the scoring has started).
  bool started() const { return follow_requested_; }
  // The metrics so far, with the fractions and the mean computed.
  FollowMetrics result() const;

 private:
  FollowMetrics m_;
  std::shared_ptr<const msg::GroundTruth> truth_;
  std::shared_ptr<const msg::Odometry> odometry_;
  bool follow_requested_ = false;
  bool wrong_ = false;
  double lost_at_ = -1.0;
  double distance_sum_ = 0.0;
  int in_band_ = 0;
  std::uint32_t last_target_ = 0;
};

}  // namespace attendant::control
