// The escort's part of --summary-json: gestures against the scenario's
// script, the obstacle stops with the visual distance they fired at, and the
// collision stops of the attitude monitor.
#pragma once

#include <nlohmann/json.hpp>

#include <mutex>
#include <string>
#include <vector>

#include "backend/runtime/backend.h"

namespace attendant {

// Thread-safe: bus callbacks may arrive on backend threads.
class EscortSummary {
 public:
  // Subscribes to /command, /perception/obstacle and /perception/attitude.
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
  mutable std::mutex mutex_;
  bool escort_seen_ = false;
  std::vector<msg::Command> commands_;
  std::vector<Stop> obstacle_stops_;
  std::vector<Stop> collision_stops_;
  bool obstacle_stopping_ = false;
  bool outlier_ = false;
};

}  // namespace attendant
