#include "backend/apps/run_summary.h"

namespace attendant {

RunSummary::RunSummary(Backend& backend) : backend_(backend) {
  subscriptions_.push_back(
      backend.subscribe(topics::kEvents, [this](const std::shared_ptr<const msg::Event>& event) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          following_.onEvent(*event);
        }
        addEvent(
            event->header.stamp, event->kind,
            event->source.empty() ? event->detail : event->detail + " [" + event->source + "]");
      }));
  subscriptions_.push_back(
      backend.subscribe(topics::kSpeech, [this](const std::shared_ptr<const msg::Speech>& speech) {
        addEvent(speech->header.stamp, "speech", speech->text);
      }));
  subscriptions_.push_back(backend.subscribe(
      topics::kBehaviorState, [this](const std::shared_ptr<const msg::BehaviorState>& state) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (state->state == final_state_) return;
          final_state_ = state->state;
        }
        addEvent(state->header.stamp, "state", state->state + ": " + state->reason);
      }));
  // Ground truth only feeds evaluation metrics, never the behaviour.
  subscriptions_.push_back(backend.subscribe(
      topics::kGroundTruth, [this](const std::shared_ptr<const msg::GroundTruth>& truth) {
        std::vector<std::string> new_contacts;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          following_.onGroundTruth(truth);
          const Eigen::Vector3d robot = truth->robot.translation();
          if (have_previous_robot_) robot_distance_m_ += (robot - previous_robot_).norm();
          previous_robot_ = robot;
          have_previous_robot_ = true;
          for (std::size_t i = contacts_seen_; i < truth->contacts.size(); ++i) {
            new_contacts.push_back(truth->contacts[i]);
          }
          contacts_seen_ = truth->contacts.size();
        }
        for (const auto& contact : new_contacts) {
          addEvent(truth->header.stamp, "contact", contact + " (ground truth)");
        }
      }));
  subscribeFollowing(backend);
  escort_.subscribe(backend, &subscriptions_);
  slam_.subscribe(backend, &subscriptions_);
  tracking_.subscribe(backend, &subscriptions_);
}

void RunSummary::subscribeFollowing(Backend& backend) {
  subscriptions_.push_back(backend.subscribe(
      topics::kOdometry, [this](const std::shared_ptr<const msg::Odometry>& odometry) {
        std::lock_guard<std::mutex> lock(mutex_);
        following_.onOdometry(odometry);
      }));
  subscriptions_.push_back(backend.subscribe(
      topics::kCommandReply, [this](const std::shared_ptr<const msg::CommandReply>& reply) {
        std::lock_guard<std::mutex> lock(mutex_);
        following_.onCommandReply(*reply);
      }));
  subscriptions_.push_back(backend.subscribe(
      topics::kFollowState, [this](const std::shared_ptr<const msg::FollowState>& state) {
        std::lock_guard<std::mutex> lock(mutex_);
        following_.onFollowState(*state);
      }));
  subscriptions_.push_back(backend.subscribe(
      topics::kRecognitionFusion, [this](const std::shared_ptr<const msg::FusionResult>& fusion) {
        std::lock_guard<std::mutex> lock(mutex_);
        following_.onFusion(*fusion);
      }));
}

void RunSummary::addFollowingMetrics(nlohmann::json* metrics, nlohmann::json* document) const {
  const control::FollowMetrics f = following_.result();
  if (f.samples == 0) return;
  auto& m = *metrics;
  m["user_distance_mean_m"] = f.user_distance_mean;
  m["user_distance_min_m"] = f.user_distance_min;
  m["time_in_band_frac"] = f.time_in_band_frac;
  m["following_frac"] = f.following_frac;
  m["wrong_person_events_count"] = static_cast<double>(f.wrong_person_events);
  m["wrong_person_samples_count"] = static_cast<double>(f.wrong_person_samples);
  m["target_lost_count"] = static_cast<double>(f.target_lost);
  m["user_reacquired_count"] = static_cast<double>(f.reacquired);
  m["reacquire_time_max_s"] = f.reacquire_time_max;
  m["user_id_switches_count"] = static_cast<double>(f.user_id_switches);
  m["recognition_accuracy_frac"] = f.accuracy();
  m["recognition_far_frac"] = f.far();
  m["recognition_frr_frac"] = f.frr();
  (*document)["following"] = {{"target_lost_t_s", f.target_lost_times},
                              {"user_reacquired_t_s", f.reacquired_times},
                              {"retracking", f.retracking},
                              {"band_m", {control::kFollowBandMin, control::kFollowBandMax}}};
}

void RunSummary::addEvent(Stamp t, std::string kind, std::string detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  events_.push_back({t.toSeconds(), std::move(kind), std::move(detail)});
}

void RunSummary::setMetric(const std::string& key, double value) {
  std::lock_guard<std::mutex> lock(mutex_);
  metrics_[key] = value;
}

nlohmann::json RunSummary::toJson(const std::string& scenario, double wall_time_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json events = nlohmann::json::array();
  for (const auto& event : events_) {
    events.push_back({{"t", event.t}, {"kind", event.kind}, {"detail", event.detail}});
  }
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [key, value] : metrics_) metrics[key] = value;
  metrics["robot_distance_m"] = robot_distance_m_;
  metrics["contacts_count"] = static_cast<double>(contacts_seen_);
  const auto e2e = backend_.endToEnd();
  metrics["end_to_end_p50_ms"] = e2e.p50_ms;
  metrics["end_to_end_p99_ms"] = e2e.p99_ms;
  double dropped = 0;
  for (const auto& drops : backend_.drops()) dropped += static_cast<double>(drops.dropped);
  metrics["dropped_messages_count"] = dropped;
  for (const auto& stage : backend_.stageLatencies()) {
    metrics["stage_" + stage.stage + "_p50_ms"] = stage.p50_ms;
    metrics["stage_" + stage.stage + "_p99_ms"] = stage.p99_ms;
  }
  nlohmann::json document = {{"scenario", scenario},
                             {"seed", backend_.seed()},
                             {"sim_time_s", backend_.now().toSeconds()},
                             {"wall_time_s", wall_time_s},
                             {"events", events},
                             {"final_state", final_state_}};
  addFollowingMetrics(&metrics, &document);
  escort_.addTo(scenario, &metrics, &document);
  slam_.addTo(&metrics);
  tracking_.addTo(&metrics);
  document["metrics"] = metrics;
  return document;
}

}  // namespace attendant
