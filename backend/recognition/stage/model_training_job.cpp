#include "backend/recognition/stage/model_training_job.h"

#include <chrono>
#include <exception>

namespace attendant::recognition {

ModelTrainingJob::ModelTrainingJob(EnrollmentSamples samples, UserModelTraining training, Rng rng,
                                   EnrollmentReport capture)
    : samples_(std::move(samples)),
      training_(std::move(training)),
      rng_(rng),
      capture_(std::move(capture)) {
  std::promise<Outcome> promise;
  outcome_ = promise.get_future();
  // The members the worker reads are complete before it starts, and only
  // read (samples_, training_) or its own (rng_) from then on.
  worker_ = std::thread([this, promise = std::move(promise)]() mutable {
    try {
      auto trained = trainUserModel(samples_, training_, rng_);
      std::string blob;
      if (trained.isOk()) {
        EnrollmentReport& report = trained.value().report;
        report.frames_seen = capture_.frames_seen;
        report.frames_rejected = capture_.frames_rejected;
        blob = trained.value().model->serialize(report);
      }
      promise.set_value(Outcome{std::move(trained), std::move(blob)});
    } catch (const std::exception& e) {
      // OpenCV and libsvm report some bad input by throwing; the stage
      // thread must get a failure, not a broken promise.
      promise.set_value(Outcome{internalError(std::string("training threw: ") + e.what()), {}});
    }
  });
}

ModelTrainingJob::~ModelTrainingJob() {
  if (worker_.joinable()) worker_.join();
}

bool ModelTrainingJob::finished() const {
  return outcome_.valid() &&
         outcome_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

ModelTrainingJob::Outcome ModelTrainingJob::wait() {
  Outcome outcome = outcome_.get();
  worker_.join();
  return outcome;
}

}  // namespace attendant::recognition
