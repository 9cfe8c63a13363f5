// The escort's stop timing and false stops for --summary-json (seed 000,
// experiment VI.B), from what the run published:
//   collision_stop_delay_max_ms, obstacle_stop_delay_max_ms: from the sensor
//     sample that carried the evidence (the IMU sample of the attitude
//     outlier, the depth frame of the obstacle stop) to the behaviour's
//     suspension for that reason;
//   false_stops_per_min_even, false_stops_per_min_rough: attitude outliers
//     while pushing that no collision explains (no ground-truth contact
//     within 1 s) and no change of terrain since the statistics were last
//     learnt (the first outlier on entering rough ground is the detection
//     the paper wants), per minute pushed on that terrain; on rough ground
//     only pushing that started there counts (after relearning).
// Not thread-safe; EscortSummary calls it under its lock.
#pragma once

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "backend/sim/scenario.h"

namespace attendant {

class EscortStopMetrics {
 public:
  // Every /behavior/state of the escort.
  void onState(double t, const std::string& state, const std::string& reason);
  // The onset of an obstacle stop / attitude outlier while pushing, stamped
  // with its sensor sample.
  void onObstacleStop(double evidence_t);
  void onOutlier(double evidence_t);
  // Every ground-truth sample: the robot's position and the contacts so far.
  void onTruth(double t, const Eigen::Vector2d& robot, std::size_t contacts);

  // Adds the four metrics (the delays only when there was such a stop).
  void addTo(const sim::Scenario& scenario, nlohmann::json* metrics) const;

 private:
  struct Outlier {
    double t;
    Eigen::Vector2d robot;
    Eigen::Vector2d segment_start;  // where the robot was when this push began
  };
  struct PushSample {
    double dt;
    Eigen::Vector2d robot;
    Eigen::Vector2d segment_start;
  };

  bool pushing_ = false;
  std::optional<double> pending_obstacle_;
  std::optional<double> pending_collision_;
  std::vector<double> obstacle_delays_s_;
  std::vector<double> collision_delays_s_;
  std::vector<Outlier> outliers_;
  std::vector<double> contact_times_;
  std::vector<PushSample> pushed_;
  Eigen::Vector2d robot_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d segment_start_ = Eigen::Vector2d::Zero();
  double last_truth_t_ = -1.0;
  std::size_t contacts_ = 0;
};

}  // namespace attendant
