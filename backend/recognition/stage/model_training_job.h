// One user-model training on a thread of its own, so that finishing a live
// enrollment (Fisherfaces + SVMs, about 1-5 s) does not stop the
// recognition stage: it keeps scoring with the model it has meanwhile.
//
// The job owns everything the training reads (the samples, a copy of the
// training setup, whose background loader must make its own face detector:
// UserModelTraining::standalone, and its own Rng), so nothing is shared with
// the owner's thread while the worker runs. The serialised model (the blob
// the store keeps) is made on the worker too. When the swap happens is the
// owner's decision (live_enrollment.h), not the worker's: outputs must not
// depend on how long the training took.
//
// Thread-safety: construct, finished(), wait() and destroy on one thread;
// the training runs on the job's thread. The destructor waits for it.
#pragma once

#include <future>
#include <string>
#include <thread>

#include "backend/core/rng.h"
#include "backend/core/status.h"
#include "backend/recognition/enrollment/enrollment_types.h"
#include "backend/recognition/enrollment/stored_user_model.h"

namespace attendant::recognition {

class ModelTrainingJob {
 public:
  struct Outcome {
    Result<StoredUserModel> trained;
    std::string blob;  // trained.model->serialize(trained.report); empty on failure
  };

  // Starts training at once. `capture` holds the capture's frame counts
  // (frames_seen, frames_rejected), which go into the report and its blob.
  ModelTrainingJob(EnrollmentSamples samples, UserModelTraining training, Rng rng,
                   EnrollmentReport capture);
  ~ModelTrainingJob();
  ModelTrainingJob(const ModelTrainingJob&) = delete;
  ModelTrainingJob& operator=(const ModelTrainingJob&) = delete;

  // True once the training has ended (successfully or not); never blocks.
  bool finished() const;
  // The outcome, waiting for the training if it is still running. Once.
  Outcome wait();
  // The samples trained on (for the store); constant while the job lives.
  const EnrollmentSamples& samples() const { return samples_; }

 private:
  const EnrollmentSamples samples_;
  const UserModelTraining training_;
  Rng rng_;  // the worker's alone until it ends
  const EnrollmentReport capture_;
  std::future<Outcome> outcome_;
  std::thread worker_;
};

}  // namespace attendant::recognition
