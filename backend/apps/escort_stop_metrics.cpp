#include "backend/apps/escort_stop_metrics.h"

#include <algorithm>
#include <cmath>

#include "backend/control/escort/escort_state_machine.h"
#include "backend/sim/world.h"

namespace attendant {

void EscortStopMetrics::onState(double t, const std::string& state, const std::string& reason) {
  const bool pushing = control::escortStatePushes(state);
  // A new push (from a stop or a wait) learns the attitude afresh.
  if (pushing && !pushing_) segment_start_ = robot_;
  pushing_ = pushing;
  if (state != "suspended") return;
  if (reason == "obstacle ahead" && pending_obstacle_) {
    obstacle_delays_s_.push_back(t - *pending_obstacle_);
    pending_obstacle_.reset();
  } else if (reason == "collision detected from attitude" && pending_collision_) {
    collision_delays_s_.push_back(t - *pending_collision_);
    pending_collision_.reset();
  }
}

void EscortStopMetrics::onObstacleStop(double evidence_t) { pending_obstacle_ = evidence_t; }

void EscortStopMetrics::onOutlier(double evidence_t) {
  pending_collision_ = evidence_t;
  outliers_.push_back({evidence_t, robot_, segment_start_});
}

void EscortStopMetrics::onTruth(double t, const Eigen::Vector2d& robot, std::size_t contacts) {
  if (contacts > contacts_) contact_times_.push_back(t);
  contacts_ = contacts;
  if (pushing_ && last_truth_t_ >= 0.0 && t > last_truth_t_) {
    pushed_.push_back({t - last_truth_t_, robot, segment_start_});
  }
  robot_ = robot;
  last_truth_t_ = t;
}

void EscortStopMetrics::addTo(const sim::Scenario& scenario, nlohmann::json* metrics) const {
  auto& m = *metrics;
  if (!obstacle_delays_s_.empty()) {
    m["obstacle_stop_delay_max_ms"] =
        1e3 * *std::max_element(obstacle_delays_s_.begin(), obstacle_delays_s_.end());
  }
  if (!collision_delays_s_.empty()) {
    m["collision_stop_delay_max_ms"] =
        1e3 * *std::max_element(collision_delays_s_.begin(), collision_delays_s_.end());
  }
  // The terrain as the simulator sees it; plain floor is even.
  const sim::World world(scenario);
  const auto rough = [&](const Eigen::Vector2d& p) {
    const sim::FloorRegion* floor = world.floorAt(p);
    return floor != nullptr && floor->type == sim::FloorType::kRough;
  };
  double even_s = 0.0, rough_s = 0.0;
  for (const PushSample& s : pushed_) {
    if (!rough(s.robot)) {
      even_s += s.dt;
    } else if (rough(s.segment_start)) {
      rough_s += s.dt;  // learnt on rough ground
    }
  }
  int false_even = 0, false_rough = 0;
  for (const Outlier& o : outliers_) {
    const bool collided = std::any_of(contact_times_.begin(), contact_times_.end(),
                                      [&](double c) { return std::abs(c - o.t) <= 1.0; });
    const bool terrain_changed = rough(o.robot) != rough(o.segment_start);
    if (collided || terrain_changed) continue;
    (rough(o.robot) ? false_rough : false_even) += 1;
  }
  m["false_stops_per_min_even"] = even_s > 0.0 ? false_even / (even_s / 60.0) : 0.0;
  m["false_stops_per_min_rough"] = rough_s > 0.0 ? false_rough / (rough_s / 60.0) : 0.0;
  m["pushed_even_s"] = even_s;
  m["pushed_rough_after_relearning_s"] = rough_s;
}

}  // namespace attendant
