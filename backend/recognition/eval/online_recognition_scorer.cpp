#include "backend/recognition/eval/online_recognition_scorer.h"

#include <algorithm>
#include <cstdlib>

namespace attendant::recognition {
namespace {

// A decision (or a missing score) of one modality on one person-frame.
void tally(ModalityTally* t, bool genuine, std::optional<double> score, bool accepted) {
  if (!score) {
    (genuine ? t->missing_genuine : t->missing_impostor) += 1;
    return;
  }
  (genuine ? t->scores.genuine : t->scores.impostor).push_back(*score);
  if (genuine) {
    (accepted ? t->counts.tp : t->counts.fn) += 1;
  } else {
    (accepted ? t->counts.fp : t->counts.tn) += 1;
  }
}

int distanceBand(double distance) {
  int band = 0;
  for (double edge : kDistanceBandEdges) {
    if (distance >= edge) ++band;
  }
  return band;
}

RecognitionTallies emptyTallies() {
  RecognitionTallies t;
  t.face.scores.polarity = ScorePolarity::kLowerIsMatch;
  return t;
}

}  // namespace

ModalityThresholds ModalityThresholds::fromConfig(const Config& config) {
  ModalityThresholds t;
  t.face_accept_distance = config.getDouble("recognition.face.accept_distance");
  t.body_accept_similarity = config.getDouble("recognition.body.accept_similarity");
  t.dress_accept_similarity = config.getDouble("recognition.dress.accept_similarity");
  return t;
}

double ModalityTally::frrWithMissing() const {
  const std::int64_t genuine = counts.tp + counts.fn + missing_genuine;
  return genuine > 0 ? static_cast<double>(counts.fn + missing_genuine) / genuine : 0.0;
}

OnlineRecognitionScorer::OnlineRecognitionScorer(ModalityThresholds thresholds,
                                                 Duration match_tolerance)
    : thresholds_(thresholds), tolerance_(match_tolerance) {}

void OnlineRecognitionScorer::onGroundTruth(const msg::GroundTruth& truth) {
  TruthSnapshot snapshot;
  snapshot.stamp = truth.header.stamp;
  const Eigen::Vector3d robot = truth.robot.translation();
  for (const msg::GroundTruthPerson& person : truth.people) {
    PersonInfo& info = persons_[person.person_id];
    info.name = person.name;
    info.is_user = person.is_user;
    if (person.skeleton_body_id == 0) continue;
    const Eigen::Vector3d offset = person.pose.translation() - robot;
    snapshot.by_body[person.skeleton_body_id] = {person.person_id, offset.head<2>().norm()};
  }
  // Usually in order; a late one is inserted where it belongs.
  const auto at =
      std::upper_bound(truth_.begin(), truth_.end(), snapshot.stamp,
                       [](Stamp stamp, const TruthSnapshot& s) { return stamp < s.stamp; });
  truth_.insert(at, std::move(snapshot));
}

void OnlineRecognitionScorer::onScores(const msg::ModalityScores& scores) {
  for (const msg::PersonModalityScores& person : scores.people) {
    frames_[{scores.header.stamp.ns(), person.body_id}].scores = person;
  }
}

void OnlineRecognitionScorer::onFusion(const msg::FusionResult& fusion) {
  accept_threshold_ = fusion.accept_threshold;
  for (const msg::PersonFusion& person : fusion.people) {
    frames_[{fusion.header.stamp.ns(), person.body_id}].fusion = person;
  }
}

const OnlineRecognitionScorer::TruthEntry* OnlineRecognitionScorer::match(
    Stamp stamp, std::uint32_t body_id) const {
  if (body_id == 0) return nullptr;
  // Walk outwards from the first snapshot at or after `stamp`, later side
  // first, until both sides are beyond the tolerance.
  const auto first = std::lower_bound(truth_.begin(), truth_.end(), stamp,
                                      [](const TruthSnapshot& s, Stamp t) { return s.stamp < t; });
  auto later = first;
  auto earlier = first;
  const std::int64_t limit = std::llabs(tolerance_.ns());
  while (true) {
    const bool later_ok = later != truth_.end() && (later->stamp - stamp).ns() <= limit;
    const bool earlier_ok =
        earlier != truth_.begin() && (stamp - (earlier - 1)->stamp).ns() <= limit;
    if (!later_ok && !earlier_ok) return nullptr;
    // Take the nearer side; on a tie the later one (it was published after
    // the frame's skeletons).
    const bool take_later =
        later_ok && (!earlier_ok || (later->stamp - stamp) <= (stamp - (earlier - 1)->stamp));
    const TruthSnapshot& s = take_later ? *later : *(earlier - 1);
    if (const auto it = s.by_body.find(body_id); it != s.by_body.end()) return &it->second;
    if (take_later) {
      ++later;
    } else {
      --earlier;
    }
  }
}

ScoredPersonFrame OnlineRecognitionScorer::resolve(std::int64_t stamp_ns, std::uint32_t body_id,
                                                   const PersonFrame& frame) const {
  ScoredPersonFrame out;
  out.stamp = Stamp::fromNanoseconds(stamp_ns);
  out.body_id = body_id;
  if (const TruthEntry* truth = match(out.stamp, body_id)) {
    const PersonInfo& info = persons_.at(truth->person_id);
    out.person_id = truth->person_id;
    out.name = info.name;
    out.is_user = info.is_user;
    out.distance = truth->distance;
  }
  if (frame.scores) {
    const msg::PersonModalityScores& s = *frame.scores;
    if (s.has_face) out.face_distance = s.face_distance;
    if (s.has_body) out.body_similarity = s.body_similarity;
    if (s.has_dress) out.dress_similarity = s.dress_similarity;
  }
  if (frame.fusion) {
    out.rule_block = frame.fusion->rule_block;
    if (frame.fusion->rule_block != "none") {
      out.fused_score = frame.fusion->score;
      out.fused_accepted = frame.fusion->accepted;
    }
  }
  return out;
}

void OnlineRecognitionScorer::count(const ScoredPersonFrame& f, RecognitionTallies* t) const {
  const bool genuine = f.is_user;
  (genuine ? t->genuine : t->impostor) += 1;
  const auto& face = f.face_distance;
  const auto& body = f.body_similarity;
  const auto& dress = f.dress_similarity;
  tally(&t->face, genuine, face, face && *face <= thresholds_.face_accept_distance);
  tally(&t->body, genuine, body, body && *body >= thresholds_.body_accept_similarity);
  tally(&t->dress, genuine, dress, dress && *dress >= thresholds_.dress_accept_similarity);
  tally(&t->fused, genuine, f.fused_score, f.fused_accepted);
}

std::vector<ScoredPersonFrame> OnlineRecognitionScorer::personFrames() const {
  std::vector<ScoredPersonFrame> out;
  out.reserve(frames_.size());
  for (const auto& [key, frame] : frames_) out.push_back(resolve(key.first, key.second, frame));
  return out;
}

OnlineRecognitionReport OnlineRecognitionScorer::report() const {
  OnlineRecognitionReport r;
  r.all = emptyTallies();
  for (auto& band : r.by_distance) band = emptyTallies();
  r.fused_accept_threshold = accept_threshold_;
  std::map<std::uint32_t, PersonRecognitionTally> people;
  std::optional<Stamp> last_stamp;
  for (const ScoredPersonFrame& f : personFrames()) {
    if (!last_stamp || f.stamp != *last_stamp) ++r.camera_frames;
    last_stamp = f.stamp;
    if (f.person_id == 0) {
      ++r.unmatched;
      continue;
    }
    count(f, &r.all);
    count(f, &r.by_distance[distanceBand(f.distance)]);
    PersonRecognitionTally& person = people[f.person_id];
    person.person_id = f.person_id;
    person.name = f.name;
    person.is_user = f.is_user;
    ++person.frames;
    if (!f.fused_score) ++person.fused_missing;
    if (f.fused_accepted) ++person.fused_accepted;
  }
  for (auto& [id, person] : people) r.people.push_back(std::move(person));
  return r;
}

}  // namespace attendant::recognition
