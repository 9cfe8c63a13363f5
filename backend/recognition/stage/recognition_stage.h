// Specific-user recognition in the pipeline (thesis 2.2, DESIGN.md 6): for
// every skeleton of every camera frame, the face near the projected head
// joint (Fisherfaces), the body size over the body's last frames (SVM) and
// the dress colour (cosine with Z(0)), fused by the fuzzy rule base; it
// publishes /recognition/scores and /recognition/fusion, each person tagged
// with the laser track the people stage associated with the skeleton. A
// body-size score needs enough frames of the window that pass the method's
// quality checks, and the body similarity published is the median of the
// body id's window scores over the last body_memory seconds, so it stands
// in while the window is unusable (a turn, hands leaving the image) and one
// odd window does not decide. The face score is held too (face_hold).
//
// The user model comes from the enrollment store (enrollment.store_path,
// enrollment.user) or, without a store, from enrollment frames handed in at
// construction (a scenario enrolling its user at start runs the same
// enrollment procedure on them). Without either, or without the background
// data, the stage publishes scores with no modality and an /events warning.
// A configured store that holds nobody yet is not an error: the stage
// starts without a model.
//
// It also answers the ENROLL_* commands on /command (live_enrollment.h):
// a user enrolled from the camera is trained on a worker thread while the
// stage goes on with the model it has, and replaces it at a fixed point in
// source time (enrollment.model_swap_delay after the capture); deleting the
// user whose model is in use drops it. The per-person work is PersonScorer
// (person_scorer.h).
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/recognition/enrollment/enrollment_session.h"
#include "backend/recognition/enrollment/stored_user_model.h"
#include "backend/recognition/enrollment/user_model.h"
#include "backend/recognition/fusion/fuzzy_fusion.h"
#include "backend/recognition/stage/live_enrollment.h"
#include "backend/recognition/stage/person_scorer.h"
#include "backend/runtime/stage.h"

namespace attendant::recognition {

struct EnrollmentFrame {
  msg::RawImage color;
  msg::Skeletons skeletons;
};

// Thread-safety: the pipeline calls it from one thread at a time; live
// enrollment's training runs on a worker of its own.
class RecognitionStage final : public Stage {
 public:
  explicit RecognitionStage(std::vector<EnrollmentFrame> enrollment = {},
                            std::string enrollment_name = "user");
  ~RecognitionStage() override;

  std::string name() const override { return "recognition"; }
  Status connect(StageContext& context) override;
  void update(Stamp now) override;
  void applyConfig(const Config& config) override;

  // The enrollment outcome (empty name when no model was trained).
  const EnrollmentReport& enrollmentReport() const { return report_; }
  bool hasModel() const { return model_ != nullptr; }
  // The name of the user recognised; empty without a model.
  std::string modelUser() const { return model_ ? model_->name() : std::string(); }

 private:
  Status buildModel(StageContext& context);
  void process(const msg::Skeletons& skeletons, const msg::RawImage& color);
  void publishEvent(Stamp stamp, const std::string& kind, const std::string& detail);
  void useModel(std::unique_ptr<UserModel> model, const EnrollmentReport& report);

  Bus* bus_ = nullptr;
  PersonScoringOptions options_;
  std::vector<EnrollmentFrame> enrollment_;
  std::string enrollment_name_;
  EnrollmentReport report_;
  std::unique_ptr<FaceDetector> detector_;
  std::unique_ptr<ObservationExtractor> extractor_;
  std::optional<UserModelTraining> training_;
  std::unique_ptr<LiveEnrollment> live_enrollment_;
  MailboxHandle<msg::Command> commands_;
  std::unique_ptr<UserModel> model_;
  std::unique_ptr<FuzzyFusion> fusion_;
  std::unique_ptr<PersonScorer> scorer_;  // set once the face detector exists
  MailboxHandle<msg::RawImage> color_;
  MailboxHandle<msg::Skeletons> skeletons_;
  MailboxHandle<msg::PeopleTracks> people_;
  std::deque<std::shared_ptr<const msg::RawImage>> recent_color_;
  std::shared_ptr<const msg::PeopleTracks> latest_people_;
  std::vector<std::string> pending_events_;
  bool events_published_ = false;
};

}  // namespace attendant::recognition
