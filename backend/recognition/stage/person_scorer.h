// The per-person part of the recognition stage (thesis 2.2, DESIGN.md 6):
// one tracked skeleton in one camera frame through the face modality (Haar
// cascade near the projected head joint, at most face_rate times a second
// per body, Fisherfaces; a score is held for face_hold), the body size (SVM
// over the body id's last body_window frames; the published similarity is
// the median of the window scores over body_memory, so it stands in while
// the window is unusable), the dress colour (cosine with Z(0)) and the fuzzy
// fusion. The stage runs it for every skeleton of every frame; it is a class
// of its own so that the benchmark times exactly the code the stage runs.
//
// Not thread-safe: the face detector and the fuzzy engine keep scratch
// state. The extractor, the fusion and the model must outlive it (the
// model until setModel() replaces it).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <utility>

#include <opencv2/core.hpp>

#include "backend/core/config/config.h"
#include "backend/core/time.h"
#include "backend/msgs/following_msgs.h"
#include "backend/recognition/enrollment/person_observation.h"
#include "backend/recognition/enrollment/user_model.h"
#include "backend/recognition/fusion/fuzzy_fusion.h"

namespace attendant::recognition {

struct PersonScoringOptions {
  double face_rate = 10.0;    // Hz, face detections per body
  double face_hold = 0.5;     // s, a face score is reused this long when not re-detected
  double body_memory = 10.0;  // s, window scores of one body id pooled by their median
  int body_window = 15;       // frames per body-size decision
  // Frames of the window that must pass the body method's quality checks
  // for a body score, 1 (recognition.body.min_usable_fraction x window).
  int body_min_usable = 9;
  double forget_after = 1.0;  // s, a body id unseen this long is dropped

  // following.recognition.* and recognition.body.*
  static PersonScoringOptions fromConfig(const Config& config);
};

// What one skeleton of one frame gave: its modality scores and the fused
// decision (track ids are left 0 for the caller to fill in).
struct PersonScore {
  msg::PersonModalityScores scores;
  msg::PersonFusion fusion;
};

class PersonScorer {
 public:
  PersonScorer(const ObservationExtractor& extractor, FuzzyFusion& fusion,
               PersonScoringOptions options);

  void setOptions(const PersonScoringOptions& options) { options_ = options; }
  // The model that scores from now on (nullptr: no modality scores). The
  // scores held from the previous model mean nothing for this one and are
  // dropped.
  void setModel(const UserModel* model);
  const UserModel* model() const { return model_; }

  // `image`: the frame's colour image, CV_8UC3 in RGB order (a view of the
  // rgb8 RawImage); an empty or other image gives no modality scores.
  // `stamp`: the frame's time; calls come in time order.
  PersonScore score(Stamp stamp, const cv::Mat& image, const msg::Skeleton& body);

  // Drops the bodies not scored for forget_after before `stamp` (the
  // tracker gives a re-acquired person a new body id).
  void forgetStale(Stamp stamp);
  std::size_t trackedBodies() const { return bodies_.size(); }

 private:
  struct BodyHistory {
    std::deque<msg::Skeleton> frames;
    Stamp last_seen;
    Stamp last_face_try;
    bool has_face_try = false;
    std::optional<FaceScore> face;
    cv::Rect face_rect;
    Stamp face_stamp;
    // The window scores of this body id (one person: the tracker gives a
    // re-acquired person a new id) over the last body_memory seconds.
    std::deque<std::pair<Stamp, double>> body_scores;
  };

  void scoreModalities(Stamp stamp, const cv::Mat& image, const msg::Skeleton& body,
                       BodyHistory& history, msg::PersonModalityScores& person,
                       FusionInputs& inputs) const;

  const ObservationExtractor& extractor_;
  FuzzyFusion& fusion_;
  PersonScoringOptions options_;
  const UserModel* model_ = nullptr;
  std::map<std::uint32_t, BodyHistory> bodies_;
};

}  // namespace attendant::recognition
