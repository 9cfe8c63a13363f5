#include "backend/recognition/stage/person_scorer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace attendant::recognition {
namespace {

double medianScore(const std::deque<std::pair<Stamp, double>>& scores) {
  std::vector<double> values;
  values.reserve(scores.size());
  for (const auto& [stamp, score] : scores) values.push_back(score);
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
  if (values.size() % 2 == 1) return values[mid];
  return 0.5 *
         (values[mid] + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
}

}  // namespace

PersonScoringOptions PersonScoringOptions::fromConfig(const Config& config) {
  PersonScoringOptions options;
  options.face_rate = config.getDouble("following.recognition.face_rate");
  options.face_hold = config.getDouble("following.recognition.face_hold");
  options.body_memory = config.getDouble("following.recognition.body_memory");
  options.forget_after = config.getDouble("following.recognition.forget_after");
  options.body_window = static_cast<int>(config.getInt("recognition.body.window"));
  options.body_min_usable = std::max(
      1, static_cast<int>(std::ceil(config.getDouble("recognition.body.min_usable_fraction") *
                                    options.body_window)));
  return options;
}

PersonScorer::PersonScorer(const ObservationExtractor& extractor, FuzzyFusion& fusion,
                           PersonScoringOptions options)
    : extractor_(extractor), fusion_(fusion), options_(options) {}

void PersonScorer::setModel(const UserModel* model) {
  model_ = model;
  for (auto& [id, history] : bodies_) {
    history.face.reset();
    history.has_face_try = false;
    history.body_scores.clear();
  }
}

PersonScore PersonScorer::score(Stamp stamp, const cv::Mat& image, const msg::Skeleton& body) {
  BodyHistory& history = bodies_[body.body_id];
  history.frames.push_back(body);
  while (static_cast<int>(history.frames.size()) > std::max(1, options_.body_window)) {
    history.frames.pop_front();
  }
  history.last_seen = stamp;

  PersonScore out;
  out.scores.body_id = body.body_id;
  FusionInputs inputs;
  if (model_ != nullptr && !image.empty() && image.channels() == 3) {
    scoreModalities(stamp, image, body, history, out.scores, inputs);
  }
  msg::PersonFusion& decision = out.fusion;
  decision.body_id = body.body_id;
  if (auto result = fusion_.fuse(inputs); result.isOk()) {
    decision.score = result.value().score;
    decision.accepted = result.value().accepted;
    decision.rule_block = result.value().rule_block;
    for (const auto& rule : result.value().fired) {
      decision.fired.push_back({rule.rule, rule.activation});
    }
  } else {
    decision.rule_block = "none";  // no modality this frame: no decision
  }
  return out;
}

void PersonScorer::scoreModalities(Stamp stamp, const cv::Mat& image, const msg::Skeleton& body,
                                   BodyHistory& history, msg::PersonModalityScores& person,
                                   FusionInputs& inputs) const {
  const bool face_due =
      model_->hasFace() && (!history.has_face_try || (stamp - history.last_face_try).toSeconds() >=
                                                         1.0 / std::max(0.1, options_.face_rate));
  const PersonObservation seen = extractor_.observe(image, body, face_due);
  if (face_due) {
    history.has_face_try = true;
    history.last_face_try = stamp;
    if (seen.face) {
      history.face = model_->scoreFace(seen.prepared_face);
      history.face_rect = *seen.face;
      history.face_stamp = stamp;
    }
  }
  if (history.face && (stamp - history.face_stamp).toSeconds() <= options_.face_hold) {
    person.has_face = true;
    person.face_distance = history.face->normalised;
    person.face_raw_distance = history.face->distance;
    person.face_x = history.face_rect.x;
    person.face_y = history.face_rect.y;
    person.face_width = history.face_rect.width;
    person.face_height = history.face_rect.height;
    inputs.face_distance = person.face_distance;
  }
  std::vector<const msg::Skeleton*> window;
  window.reserve(history.frames.size());
  for (const auto& frame : history.frames) window.push_back(&frame);
  if (auto body_score = model_->scoreBody(window, options_.body_min_usable)) {
    history.body_scores.emplace_back(stamp, body_score->similarity);
  }
  // Body sizes do not change: the scores of this body id's recent windows
  // measure the same thing, and their median carries over turns and close
  // approaches, when the window is unusable.
  while (!history.body_scores.empty() &&
         (stamp - history.body_scores.front().first).toSeconds() > options_.body_memory) {
    history.body_scores.pop_front();
  }
  if (!history.body_scores.empty()) {
    person.has_body = true;
    person.body_similarity = medianScore(history.body_scores);
    inputs.body_similarity = person.body_similarity;
  }
  if (seen.dress.valid.any()) {
    if (auto dress = model_->scoreDress(seen.dress)) {
      person.has_dress = true;
      person.dress_similarity = *dress;
      inputs.dress_similarity = person.dress_similarity;
    }
  }
}

void PersonScorer::forgetStale(Stamp stamp) {
  for (auto it = bodies_.begin(); it != bodies_.end();) {
    if ((stamp - it->second.last_seen).toSeconds() > options_.forget_after) {
      it = bodies_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace attendant::recognition
