#include "backend/apps/escort_summary.h"

#include <algorithm>
#include <limits>

#include "backend/control/escort/escort_state_machine.h"
#include "backend/core/geometry.h"
#include "backend/msgs/manipulation_topics.h"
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
        // A stop is counted when it begins, not for every frame it lasts,
        // and only where it stops the robot (walking the chair).
        if (obstacle->stop && !obstacle_stopping_ && pushing()) {
          obstacle_stops_.push_back({obstacle->header.stamp.toSeconds(), obstacle->distance});
          stops_.onObstacleStop(obstacle->header.stamp.toSeconds());
        }
        obstacle_stopping_ = obstacle->stop;
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kAttitude, [this](const std::shared_ptr<const msg::AttitudeMonitor>& attitude) {
        std::lock_guard<std::mutex> lock(mutex_);
        escort_seen_ = true;
        if (attitude->outlier && !outlier_ && pushing()) {
          collision_stops_.push_back({attitude->header.stamp.toSeconds(), attitude->d});
          stops_.onOutlier(attitude->header.stamp.toSeconds());
        }
        outlier_ = attitude->outlier;
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kGroundTruth, [this](const std::shared_ptr<const msg::GroundTruth>& truth) {
        std::lock_guard<std::mutex> lock(mutex_);
        truth_ = truth;
        stops_.onTruth(truth->header.stamp.toSeconds(), truth->robot.translation().head<2>(),
                       truth->contacts.size());
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kArmCommand, [this](const std::shared_ptr<const msg::ArmCommand>& command) {
        std::lock_guard<std::mutex> lock(mutex_);
        onArmCommand(*command);
      }));
  subscriptions->push_back(
      backend.subscribe(topics::kArmState, [this](const std::shared_ptr<const msg::ArmState>& arm) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (arm->busy || arm->last_command_id == last_arm_result_id_) return;
        last_arm_result_id_ = arm->last_command_id;
        if (arm->last_succeeded && arm->last_result.rfind("handed ", 0) == 0) {
          handed_over_s_.push_back(arm->header.stamp.toSeconds());
        }
      }));
  subscriptions->push_back(backend.subscribe(
      topics::kBehaviorState, [this](const std::shared_ptr<const msg::BehaviorState>& state) {
        std::lock_guard<std::mutex> lock(mutex_);
        const double t = state->header.stamp.toSeconds();
        if (state->state == "waiting_for_face" && last_behavior_state_ != state->state) {
          waiting_for_face_.push_back({t, std::numeric_limits<double>::infinity()});
        } else if (state->state != "waiting_for_face" && !waiting_for_face_.empty() &&
                   waiting_for_face_.back().to_s > t) {
          waiting_for_face_.back().to_s = t;
        }
        last_behavior_state_ = state->state;
        stops_.onState(t, state->state, state->reason);
      }));
}

bool EscortSummary::pushing() const {
  // Before the first state message the escort waits; nothing is pushed.
  return control::escortStatePushes(last_behavior_state_);
}

void EscortSummary::onArmCommand(const msg::ArmCommand& command) {
  if (command.action != msg::ArmAction::kGraspBar || !truth_ || !truth_->has_wheelchair) return;
  // The bar estimate the hands were sent to against the true bar, both in
  // the base frame (ground truth is at most one 30 Hz sample old; the robot
  // stands still while it grasps).
  const Pose2D truth = toPose2D(truth_->robot.inverse() * truth_->wheelchair);
  grasps_.push_back({command.header.stamp.toSeconds(),
                     (command.bar.position() - truth.position()).norm(),
                     std::abs(normalizeAngle(command.bar.yaw - truth.yaw))});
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

  // The obstacle_contact flag as a count (0: never touched anything).
  m["obstacle_contacts_count"] = truth_ ? static_cast<double>(truth_->contacts.size()) : 0.0;
  nlohmann::json grasps = nlohmann::json::array();
  for (const Grasp& g : grasps_) {
    grasps.push_back({{"t_s", g.t_s},
                      {"bar_position_error_m", g.position_error_m},
                      {"bar_yaw_error_deg", radToDeg(g.yaw_error_rad)}});
  }
  escort["grasps"] = grasps;
  if (!grasps_.empty()) {
    // The grasp that holds the chair is the last one.
    m["bar_position_error_m"] = grasps_.back().position_error_m;
    m["bar_yaw_error_deg"] = radToDeg(grasps_.back().yaw_error_rad);
  }
  m["objects_handed_over_count"] = static_cast<double>(handed_over_s_.size());

  auto scenario = sim::loadScenarioFile(scenario_path);
  if (scenario.isOk()) {
    // Hand-over delay: from the user's look back, or from when the robot held
    // the object out if the user looked back earlier, to the decision.
    double face_delay_max = -1.0;
    const auto during_hand_over = [&](double t) {
      return std::any_of(waiting_for_face_.begin(), waiting_for_face_.end(),
                         [t](const Interval& i) { return t >= i.from_s && t < i.to_s; });
    };
    for (const auto& person : scenario->people) {
      if (person.role != sim::PersonRole::kWheelchairUser) continue;
      for (const auto& step : person.script) {
        if (step.action != sim::ActionType::kLookBack) continue;
        for (const Interval& waiting : waiting_for_face_) {
          const double from = std::max(step.at, waiting.from_s);
          if (waiting.to_s >= from && waiting.to_s <= step.at + step.duration + 2.0) {
            face_delay_max = std::max(face_delay_max, waiting.to_s - from);
          }
        }
      }
    }
    if (face_delay_max >= 0.0) m["face_found_delay_max_s"] = face_delay_max;
    stops_.addTo(scenario.value(), &m);
    // Only instructions whose start the run reached are scored.
    const double end_s = (*document)["sim_time_s"].get<double>();
    std::vector<sim::ScriptedInstruction> reached;
    for (const auto& instruction : sim::scriptedInstructions(scenario.value())) {
      // Looking back while the robot holds an object out takes the object
      // (it is no Go Backward then, by design).
      const bool takes_object = instruction.kind == ::attendant::Command_Kind_GO_BACKWARD &&
                                during_hand_over(instruction.at_s);
      if (instruction.at_s <= end_s && !takes_object) reached.push_back(instruction);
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
