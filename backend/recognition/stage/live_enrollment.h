// Enrollment from the live camera through the command path (ENROLL_START,
// ENROLL_CANCEL, ENROLL_DELETE on /command), as the operator starts it from
// a console: the recognition stage hands it its commands and the colour +
// skeleton pairs it matches; this class runs the enrollment procedure
// (EnrollmentSession with its quality checks) for enrollment.capture_frames
// camera frames, trains the user model, stores the user when
// enrollment.store_path is set, and gives the model back to the stage.
//
// The person enrolled is chosen on the first frame that has a candidate:
// of the skeletons whose hip is inside the distance band, the one nearest
// the optical axis (smallest |x/z| of the hip, i.e. nearest the image's
// vertical centre line: the person standing in front of the robot); the
// capture then stays with that body id. An argument "NAME|body=ID" (the
// console's click on a person) enrolls that skeleton instead.
//
// Every command gets exactly one /command_reply (ENROLL_START: accepted
// when the capture starts; its outcome follows on /enrollment/status and
// /events). /enrollment/status is published for every captured frame and
// at every state change.
//
// Training runs inside addFrame() and blocks the caller for the training
// time (about 1-5 s with the default background sets). Consent: the
// operator issuing ENROLL_START stands for the person's consent to storage.
//
// Not thread-safe: the recognition stage calls it from its own thread.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "backend/core/rng.h"
#include "backend/msgs/enrollment_msgs.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/recognition/enrollment/enrollment_session.h"
#include "backend/recognition/enrollment/stored_user_model.h"
#include "backend/runtime/bus.h"

namespace attendant::recognition {

struct LiveEnrollmentOptions {
  int capture_frames = 150;  // camera frames per capture, 1
  std::string store_path;    // empty: the user is kept in memory only
  EnrollmentQuality quality;

  // enrollment.*
  static LiveEnrollmentOptions fromConfig(const Config& config);
};

// "enrolled 'alice': 40 face, 30 skeleton samples, ..." (no timing: events
// are outputs and must be the same for the same scenario and seed).
std::string describeEnrollment(const EnrollmentReport& report);

class LiveEnrollment {
 public:
  LiveEnrollment(Bus& bus, LiveEnrollmentOptions options, Rng rng);
  ~LiveEnrollment();

  // What capturing and training need; without them (no face detector)
  // ENROLL_START is refused. Both must outlive this object.
  void setTools(const ObservationExtractor* extractor, const UserModelTraining* training);
  void setOptions(const LiveEnrollmentOptions& options) { options_ = options; }

  // One ENROLL_* command (others are ignored). Returns the name of a user
  // that ENROLL_DELETE removed, so the caller can drop that user's model.
  std::optional<std::string> handle(Stamp now, const msg::Command& command);

  struct Trained {
    std::unique_ptr<UserModel> model;
    EnrollmentReport report;
  };
  // A colour frame and the skeletons of its stamp. While capturing, offers
  // it to the capture; on the last frame trains (and stores) and returns the
  // new model.
  std::optional<Trained> addFrame(const msg::RawImage& color, const msg::Skeletons& skeletons);

  bool capturing() const { return session_ != nullptr; }
  msg::EnrollmentStatus::State state() const { return status_.state; }

 private:
  void reply(const msg::Command& command, bool accepted, const std::string& reason);
  void publishStatus(Stamp stamp);
  void publishEvent(Stamp stamp, const std::string& detail);
  void fail(Stamp stamp, const std::string& why);
  std::optional<Trained> finish(Stamp stamp);
  Result<std::unique_ptr<EnrollmentStore>> openStore() const;
  void start(Stamp now, const msg::Command& command);
  void cancel(Stamp now, const msg::Command& command);
  std::optional<std::string> remove(Stamp now, const msg::Command& command);

  Bus& bus_;
  LiveEnrollmentOptions options_;
  Rng rng_;
  const ObservationExtractor* extractor_ = nullptr;
  const UserModelTraining* training_ = nullptr;
  std::unique_ptr<EnrollmentSession> session_;  // set while capturing
  msg::EnrollmentStatus status_;
};

}  // namespace attendant::recognition
