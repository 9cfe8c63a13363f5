#include "backend/apps/escort_summary.h"

#include <algorithm>

#include "backend/sim/gesture_script_score.h"
#include "backend/sim/scenario_loader.h"

namespace attendant {

void EscortSummary::subscribe(Backend& backend, std::vector<Subscription>* subscriptions) {
  subscriptions->push_back(backend.subscribe(
      topics::kCommand, [this](const std::shared_ptr<const msg::Command>& command) {
        std::lock_guard<std::mutex> lock(mutex_);
        commands_.push_back(*command);
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kObstacle, [this](const std::shared_ptr<const msg::ObstacleEstimate>& obstacle) {
        std::lock_guard<std::mutex> lock(mutex_);
        escort_seen_ = true;
        // A stop is counted when it begins, not for every frame it lasts.
        if (obstacle->stop && !obstacle_stopping_) {
          obstacle_stops_.push_back({obstacle->header.stamp.toSeconds(), obstacle->distance});
        }
        obstacle_stopping_ = obstacle->stop;
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kAttitude, [this](const std::shared_ptr<const msg::AttitudeMonitor>& attitude) {
        std::lock_guard<std::mutex> lock(mutex_);
        escort_seen_ = true;
        if (attitude->outlier && !outlier_) {
          collision_stops_.push_back({attitude->header.stamp.toSeconds(), attitude->d});
        }
        outlier_ = attitude->outlier;
      }));
}

void EscortSummary::addTo(const std::string& scenario_path, nlohmann::json* metrics,
                          nlohmann::json* document) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!escort_seen_) return;
  auto& m = *metrics;
  nlohmann::json escort = nlohmann::json::object();
  nlohmann::json obstacle = nlohmann::json::array();
  double nearest_stop = 0.0;
  for (const Stop& stop : obstacle_stops_) {
    obstacle.push_back({{"t_s", stop.t_s}, {"visual_distance_m", stop.value}});
    nearest_stop = obstacle.size() == 1 ? stop.value : std::min(nearest_stop, stop.value);
  }
  nlohmann::json collision = nlohmann::json::array();
  for (const Stop& stop : collision_stops_)
    collision.push_back({{"t_s", stop.t_s}, {"d", stop.value}});
  escort["obstacle_stops"] = obstacle;
  escort["collision_stops"] = collision;
  m["obstacle_stops_count"] = static_cast<double>(obstacle_stops_.size());
  if (!obstacle_stops_.empty()) m["obstacle_stop_distance_min_m"] = nearest_stop;
  m["collision_stops_count"] = static_cast<double>(collision_stops_.size());

  auto scenario = sim::loadScenarioFile(scenario_path);
  if (scenario.isOk()) {
    // Only instructions whose start the run reached are scored.
    const double end_s = (*document)["sim_time_s"].get<double>();
    std::vector<sim::ScriptedInstruction> reached;
    for (const auto& instruction : sim::scriptedInstructions(scenario.value())) {
      if (instruction.at_s <= end_s) reached.push_back(instruction);
    }
    const sim::GestureScore score = sim::scoreGestures(reached, commands_);
    nlohmann::json gestures = nlohmann::json::array();
    double latency_max = 0.0;
    for (const auto& match : score.matches) {
      gestures.push_back({{"scripted_at_s", match.scripted.at_s},
                          {"command", msg::commandKindName(match.scripted.kind)},
                          {"latency_s", match.latency_s}});
      latency_max = std::max(latency_max, match.latency_s);
    }
    nlohmann::json spurious = nlohmann::json::array();
    for (const auto& command : score.spurious) {
      spurious.push_back(
          {{"t_s", command.stamp.toSeconds()}, {"command", msg::commandKindName(command.kind)}});
    }
    escort["gestures"] = gestures;
    escort["spurious_gestures"] = spurious;
    m["gestures_scripted_count"] = static_cast<double>(score.matches.size());
    m["gestures_recognised_count"] = static_cast<double>(score.recognised());
    m["gesture_accuracy_frac"] = score.accuracy();
    m["gesture_latency_max_s"] = latency_max;
    m["spurious_gesture_commands_count"] = static_cast<double>(score.spurious.size());
  }
  (*document)["escort"] = escort;
}

}  // namespace attendant
