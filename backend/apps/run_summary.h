// Collects what a run did (events, speech, state changes, metrics) and
// writes it as the --summary-json document tools and tests read.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "backend/apps/escort_summary.h"
#include "backend/apps/slam_summary.h"
#include "backend/apps/tracking_summary.h"
#include "backend/control/following/follow_metrics.h"
#include "backend/runtime/backend.h"

namespace attendant {

// Thread-safe: bus callbacks may arrive on backend threads.
class RunSummary {
 public:
  // Subscribes to the backend's event, speech, state and ground-truth topics,
  // and to the following topics for the following metrics (present in the
  // document once a command was accepted and /following/state was published).
  explicit RunSummary(Backend& backend);

  // Metric keys end with their unit: _m, _s, _ms, _deg, _frac, _count, _hz.
  void setMetric(const std::string& key, double value);
  nlohmann::json toJson(const std::string& scenario, double wall_time_s) const;

 private:
  struct EventRecord {
    double t;
    std::string kind;
    std::string detail;
  };
  void addEvent(Stamp t, std::string kind, std::string detail);
  void subscribeFollowing(Backend& backend);
  // Following metrics (control/following/follow_metrics.h) into `metrics`
  // and the lost/reacquired times into document["following"]; nothing when
  // the run never followed. Called with mutex_ held.
  void addFollowingMetrics(nlohmann::json* metrics, nlohmann::json* document) const;

  Backend& backend_;
  mutable std::mutex mutex_;
  std::vector<EventRecord> events_;
  std::map<std::string, double> metrics_;
  std::string final_state_ = "none";
  std::size_t contacts_seen_ = 0;
  bool have_previous_robot_ = false;
  Eigen::Vector3d previous_robot_ = Eigen::Vector3d::Zero();
  double robot_distance_m_ = 0.0;
  control::FollowMetricsRecorder following_;  // guarded by mutex_
  EscortSummary escort_;                      // locks itself
  SlamSummary slam_;                          // locks itself
  TrackingSummary tracking_;                  // locks itself
  std::vector<Subscription> subscriptions_;
};

}  // namespace attendant
