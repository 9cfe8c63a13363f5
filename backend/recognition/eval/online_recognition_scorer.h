// Scoring of the recognition the pipeline does online (thesis 4.3.1, tables
// 4-2..4-6) against the simulator's ground truth: every person-frame the
// recognition stage scored (one skeleton in one camera frame) is genuine
// when the skeleton belongs to the enrolled user, an impostor otherwise,
// and each modality's accept decision and the fused one are counted into a
// confusion matrix (FAR = FP / (FP + TN), FRR = FN / (FN + TP), as in
// verification_metrics.h).
//
// Missing modalities are not decisions: a person-frame without a face (or
// body, dress) score is counted as missing for that modality, apart from
// its confusion matrix; a fused decision with no modality at all
// (rule_block "none") likewise. frr_with_missing() gives the rate a reader
// who counts "no score" as a rejection would quote (the thesis' face table
// does so).
//
// Matching: /ground_truth names, per person, the body id the skeleton
// tracker gives them. The truth at a camera stamp is published before that
// frame's skeletons, so a body id that appears in a frame is in the truth
// one tick later; a person-frame is matched to the truth snapshot nearest
// in time (within match_tolerance) that carries its body id, preferring the
// later one on a tie. Body ids no truth person carried that close in time
// are counted as unmatched and left out of every matrix.
//
// The scorer only reads the messages it is handed; it subscribes to
// nothing and reads no simulator internals.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/time.h"
#include "backend/msgs/following_msgs.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/recognition/eval/verification_metrics.h"

namespace attendant::recognition {

// The per-modality accept rules, the same the modalities use alone
// (recognition.face.accept_distance, recognition.body.accept_similarity,
// recognition.dress.accept_similarity). The fused decision is the one the
// FusionResult carries (recognition.fusion.accept_threshold).
struct ModalityThresholds {
  double face_accept_distance = 0.42;    // 1, normalised face distance <= this accepts
  double body_accept_similarity = 0.5;   // 1, body similarity >= this accepts
  double dress_accept_similarity = 0.8;  // 1, dress similarity >= this accepts

  static ModalityThresholds fromConfig(const Config& config);
};

// One modality's (or the fusion's) decisions over a set of person-frames.
struct ModalityTally {
  ConfusionCounts counts;             // person-frames the modality scored
  std::int64_t missing_genuine = 0;   // the user's person-frames without a score
  std::int64_t missing_impostor = 0;  // other people's person-frames without a score
  // The raw scores of the scored person-frames (face: distance, lower is a
  // match; body, dress, fused: similarity / user score, higher is a match),
  // for EER and DET.
  ScoreSet scores;

  std::int64_t missing() const { return missing_genuine + missing_impostor; }
  ErrorRates rates() const { return ratesFromConfusion(counts); }
  // (FN + missing genuine) / (TP + FN + missing genuine); 0 without genuine frames.
  double frrWithMissing() const;
};

// The four tallies of one set of person-frames.
struct RecognitionTallies {
  ModalityTally face;
  ModalityTally body;
  ModalityTally dress;
  ModalityTally fused;
  std::int64_t genuine = 0;   // the user's person-frames
  std::int64_t impostor = 0;  // everyone else's
};

// Person-frames by the person's ground-truth distance from the robot (m,
// map frame, floor positions): [0, 2), [2, 3), [3, inf). The skeleton
// tracker reports 0.8-4 m.
inline constexpr std::array<double, 2> kDistanceBandEdges = {2.0, 3.0};
inline constexpr int kDistanceBands = 3;

struct PersonRecognitionTally {
  std::uint32_t person_id = 0;  // the simulator's person id (ground truth)
  std::string name;
  bool is_user = false;
  std::int64_t frames = 0;          // matched person-frames
  std::int64_t fused_accepted = 0;  // of which the fusion accepted
  std::int64_t fused_missing = 0;   // of which the fusion could not decide
};

// One person-frame as scored, for a per-frame trace.
struct ScoredPersonFrame {
  Stamp stamp;  // of the camera frame
  std::uint32_t body_id = 0;
  std::uint32_t person_id = 0;  // 0: unmatched
  std::string name;             // empty when unmatched
  bool is_user = false;
  double distance = 0.0;  // m, ground truth, robot to person
  std::optional<double> face_distance;
  std::optional<double> body_similarity;
  std::optional<double> dress_similarity;
  std::optional<double> fused_score;  // nullopt: no fused decision
  bool fused_accepted = false;
  std::string rule_block;  // the fusion's rule block, "" without a FusionResult
};

struct OnlineRecognitionReport {
  std::int64_t camera_frames = 0;  // frames with at least one scored skeleton
  std::int64_t unmatched = 0;      // person-frames whose body id no truth person carried
  RecognitionTallies all;
  std::array<RecognitionTallies, kDistanceBands> by_distance;
  std::vector<PersonRecognitionTally> people;  // by person id, people seen at least once
  double fused_accept_threshold = 0.0;         // 1, as the FusionResult messages carried it
};

// Not thread-safe: the caller serialises the calls (bus callbacks of a
// deterministic backend arrive on the stepping thread). Messages may come in
// any order; report() may be called at any time.
class OnlineRecognitionScorer {
 public:
  explicit OnlineRecognitionScorer(ModalityThresholds thresholds,
                                   Duration match_tolerance = Duration::seconds(0.5));

  void onGroundTruth(const msg::GroundTruth& truth);
  void onScores(const msg::ModalityScores& scores);
  void onFusion(const msg::FusionResult& fusion);

  OnlineRecognitionReport report() const;
  // Every person-frame in (stamp, body id) order, unmatched ones included.
  std::vector<ScoredPersonFrame> personFrames() const;

 private:
  struct TruthEntry {
    std::uint32_t person_id = 0;
    double distance = 0.0;  // m, robot to person
  };
  struct TruthSnapshot {
    Stamp stamp;
    std::map<std::uint32_t, TruthEntry> by_body;  // skeleton body id -> person
  };
  struct PersonFrame {
    std::optional<msg::PersonModalityScores> scores;
    std::optional<msg::PersonFusion> fusion;
  };
  struct PersonInfo {
    std::string name;
    bool is_user = false;
  };

  // The truth entry for `body_id` nearest to `stamp`, nullptr if none within tolerance.
  const TruthEntry* match(Stamp stamp, std::uint32_t body_id) const;
  ScoredPersonFrame resolve(std::int64_t stamp_ns, std::uint32_t body_id,
                            const PersonFrame& frame) const;
  void count(const ScoredPersonFrame& frame, RecognitionTallies* tallies) const;

  ModalityThresholds thresholds_;
  Duration tolerance_;
  std::vector<TruthSnapshot> truth_;  // in stamp order
  std::map<std::uint32_t, PersonInfo> persons_;
  // (camera stamp ns, body id) -> what the stage published for it.
  std::map<std::pair<std::int64_t, std::uint32_t>, PersonFrame> frames_;
  double accept_threshold_ = 0.0;
};

}  // namespace attendant::recognition
