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
// Training (about 1-5 s with the default background sets) runs on a worker
// thread (model_training_job.h) while the stage goes on scoring with the
// model it has. The new model is handed over by poll() at a point fixed in
// source time, not when the worker happens to end: the first poll at or
// after the capture's last frame + enrollment.model_swap_delay. If the
// worker has not finished by then, poll() waits for it there. So the swap
// frame, the DONE/FAILED status, the store rows and every score after them
// are the same for the same scenario and seed whatever the machine's speed:
// in deterministic runs (--rate max, tests), which outrun the wall clock,
// the stage usually waits at that point; in real time at rate 1 it rarely
// does. The store is written at the swap, on the stage's thread, so store
// commands (ENROLL_DELETE, the name check of ENROLL_START) see it in a fixed
// order. While TRAINING, ENROLL_START is refused and ENROLL_CANCEL drops the
// training (nothing is stored; the worker's result is discarded when it
// ends). Consent: the operator issuing ENROLL_START stands for the person's
// consent to storage.
//
// Not thread-safe: the recognition stage calls it from its own thread. The
// destructor waits for a training still running.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/rng.h"
#include "backend/msgs/enrollment_msgs.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/recognition/enrollment/enrollment_session.h"
#include "backend/recognition/enrollment/stored_user_model.h"
#include "backend/recognition/stage/model_training_job.h"
#include "backend/runtime/bus.h"

namespace attendant::recognition {

struct LiveEnrollmentOptions {
  int capture_frames = 150;  // camera frames per capture, 1
  std::string store_path;    // empty: the user is kept in memory only
  // s of source time from the capture's last frame to the model swap; the
  // stage waits for the training there if it is not done (see above).
  double swap_delay = 4.0;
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
  // ENROLL_START is refused. The extractor must outlive this object; the
  // training setup is copied into each training job, so its background
  // loader must not share state with this thread
  // (UserModelTraining::standalone).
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
  // it to the capture; after the last frame the training starts on its
  // worker (status TRAINING).
  void addFrame(const msg::RawImage& color, const msg::Skeletons& skeletons);
  // Call once per stage update with the source time. At the first call at
  // or after the swap point of a training (waiting for the worker if need
  // be): stores the user and model when a store is configured, publishes
  // DONE or FAILED and returns the new model on success. Otherwise nullopt,
  // without blocking.
  std::optional<Trained> poll(Stamp now);

  bool capturing() const { return session_ != nullptr; }
  bool training() const { return pending_ != nullptr; }
  // A training whose worker has ended but whose swap point has not come.
  bool trainingFinished() const { return pending_ && pending_->job->finished(); }
  // Source time at which the training in progress is swapped in.
  std::optional<Stamp> swapAt() const {
    return pending_ ? std::optional<Stamp>(pending_->swap_at) : std::nullopt;
  }
  msg::EnrollmentStatus::State state() const { return status_.state; }

 private:
  void reply(const msg::Command& command, bool accepted, const std::string& reason);
  void publishStatus(Stamp stamp);
  void publishEvent(Stamp stamp, const std::string& detail);
  struct PendingTraining {
    std::unique_ptr<ModelTrainingJob> job;
    Stamp swap_at;
  };

  void fail(Stamp stamp, const std::string& why);
  void finishCapture(Stamp stamp);
  std::optional<Trained> commit(Stamp now, PendingTraining pending);
  // Drops the jobs cancelled while training once their worker has ended.
  void reapAbandoned();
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
  std::unique_ptr<PendingTraining> pending_;    // set while training
  // Trainings cancelled while running, kept until their worker ends.
  std::vector<std::unique_ptr<ModelTrainingJob>> abandoned_;
  int trainings_ = 0;  // started so far: names each training's random stream
  msg::EnrollmentStatus status_;
};

}  // namespace attendant::recognition
