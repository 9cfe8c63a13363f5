// The escort's part of --summary-json: gestures against the scenario's
// script, the obstacle stops with the visual distance they fired at, the
// collision stops of the attitude monitor, contacts from ground truth, and
// for a fetch (experiment VI.A) how far each grasp's bar estimate was from
// the true bar and how soon the object was handed over after the user
// looked back.
#pragma once

#include <nlohmann/json.hpp>

#include <mutex>
#include <string>
#include <vector>

#include "backend/apps/escort_stop_metrics.h"
#include "backend/msgs/manipulation_msgs.h"
#include "backend/runtime/backend.h"

namespace attendant {

// Thread-safe: bus callbacks may arrive on backend threads.
class EscortSummary {
 public:
  // Subscribes to /command, /perception/obstacle, /perception/attitude,
  // /ground_truth, /arm/command, /arm/state and /behavior/state.
  void subscribe(Backend& backend, std::vector<Subscription>* subscriptions);
  // Adds the metrics and document["escort"]; nothing unless the run had the
  // escort's perception. `scenario_path` gives the script to score against
  // (no gesture score when it cannot be read, e.g. a replayed session).
  void addTo(const std::string& scenario_path, nlohmann::json* metrics,
             nlohmann::json* document) const;

 private:
  struct Stop {
    double t_s;
    double value;  // the visual distance (m) or the SDEM distance d (1)
  };
  struct Grasp {
    double t_s;
    double position_error_m;
    double yaw_error_rad;
  };
  void onArmCommand(const msg::ArmCommand& command);

  mutable std::mutex mutex_;
  EscortStopMetrics stops_;
  std::shared_ptr<const msg::GroundTruth> truth_;  // the newest
  std::vector<Grasp> grasps_;
  struct Interval {
    double from_s;
    double to_s;  // +inf while open
  };
  bool pushing() const;                     // whether the behaviour's newest state walks the chair
  std::vector<Interval> waiting_for_face_;  // the robot held the object out
  std::vector<double> handed_over_s_;       // hand-overs the arms reported done
  std::uint64_t last_arm_result_id_ = 0;
  std::string last_behavior_state_;
  bool escort_seen_ = false;
  std::vector<msg::Command> commands_;
  std::vector<Stop> obstacle_stops_;
  std::vector<Stop> collision_stops_;
  bool obstacle_stopping_ = false;
  bool outlier_ = false;
};

}  // namespace attendant
