#include "backend/recognition/enrollment/stored_user_model.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <opencv2/core/version.hpp>
#include <sstream>

#include "backend/core/logging.h"
#include "backend/recognition/body/model_codec.h"

namespace attendant::recognition {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
}

std::string svmText(const SvmParams& p) {
  return number(p.c) + "," + number(p.gamma) + "," + number(p.target_weight) + "," +
         std::to_string(p.probability_folds);
}

std::uint64_t hashValue(std::uint64_t hash, const void* p, std::size_t n) {
  return fnv1a64(std::string_view(static_cast<const char*>(p), n), hash);
}

}  // namespace

UserModelTraining UserModelTraining::fromConfig(const Config& config, FaceDetector& detector) {
  UserModelTraining t;
  t.options = UserModelOptions::fromConfig(config);
  t.face_background = config.getString("enrollment.face_background");
  t.body_background = config.getString("enrollment.body_background");
  const FaceRecognizerOptions face = t.options.face;
  // The config is copied: the training may run after the caller's is gone.
  t.background = [config, face, &detector]() {
    return loadConfiguredBackground(config, face, detector);
  };
  return t;
}

UserModelTraining UserModelTraining::standalone(const Config& config) {
  UserModelTraining t;
  t.options = UserModelOptions::fromConfig(config);
  t.face_background = config.getString("enrollment.face_background");
  t.body_background = config.getString("enrollment.body_background");
  const FaceRecognizerOptions face = t.options.face;
  const FaceDetectorOptions detector_options = FaceDetectorOptions::fromConfig(config);
  t.background = [config, face, detector_options]() -> Result<BackgroundSet> {
    auto detector = FaceDetector::create(detector_options);
    if (!detector.isOk()) return detector.status();
    return loadConfiguredBackground(config, face, *detector.value());
  };
  return t;
}

std::uint64_t samplesFingerprint(const EnrollmentSamples& samples) {
  std::uint64_t h = fnv1a64("attendant-samples");
  for (const cv::Mat& face : samples.faces) {
    const cv::Mat f = face.isContinuous() ? face : face.clone();
    const int dims[3] = {f.rows, f.cols, f.type()};
    h = hashValue(h, dims, sizeof(dims));
    h = hashValue(h, f.data, f.total() * f.elemSize());
  }
  for (const msg::Skeleton& s : samples.skeletons) {
    h = hashValue(h, &s.body_id, sizeof(s.body_id));
    for (int j = 0; j < msg::kJointCount; ++j) {
      const double xyz[3] = {s.joints[j].x(), s.joints[j].y(), s.joints[j].z()};
      const auto state = static_cast<std::uint8_t>(s.states[j]);
      h = hashValue(h, xyz, sizeof(xyz));
      h = hashValue(h, &state, 1);
    }
  }
  const unsigned long mask = samples.dress.valid.to_ulong();
  h = hashValue(h, &mask, sizeof(mask));
  h = hashValue(h, samples.dress.features.data(),
                samples.dress.features.size() * sizeof(samples.dress.features[0]));
  return h;
}

std::string userModelParams(const UserModelTraining& training, const EnrollmentSamples& samples) {
  const UserModelOptions& o = training.options;
  char fingerprint[20];
  std::snprintf(fingerprint, sizeof(fingerprint), "%016llx",
                static_cast<unsigned long long>(samplesFingerprint(samples)));
  std::ostringstream out;
  out << "format=" << kUserModelFormatVersion << ";opencv=" << CV_VERSION
      << ";samples=" << fingerprint << ";face_background=" << training.face_background
      << ";body_background=" << training.body_background << ";face.crop=" << o.face.crop_width
      << "x" << o.face.crop_height << ";face.blur_sigma=" << number(o.face.blur_sigma)
      << ";face.accept_distance=" << number(o.face.accept_distance)
      << ";face.raw_distance_threshold=" << number(o.face.raw_distance_threshold)
      << ";body.method=" << bodyMethodName(o.body.method)
      << ";body.baseline_svm=" << svmText(o.body.baseline_svm)
      << ";body.improved_svm=" << svmText(o.body.improved_svm) << ";body.window=" << o.body.window
      << ";body.max_samples_per_sequence=" << o.body.max_samples_per_sequence
      << ";body.training_stride=" << o.body.training_stride
      << ";body.accept_similarity=" << number(o.body.accept_similarity)
      << ";body.quality=" << (o.body.quality.require_tracked ? 1 : 0) << ","
      << number(o.body.quality.min_knee_angle_deg) << ","
      << number(o.body.quality.min_hip_angle_deg) << "," << number(o.body.quality.max_asymmetry)
      << ";upper.svm=" << svmText(o.upper_body.svm) << ";upper.window=" << o.upper_body.window
      << ";upper.training_stride=" << o.upper_body.training_stride
      << ";upper.max_samples_per_sequence=" << o.upper_body.max_samples_per_sequence
      << ";upper.max_asymmetry=" << number(o.upper_body.max_asymmetry)
      << ";upper.max_target_weight=" << number(o.upper_body.max_target_weight);
  return out.str();
}

Result<StoredUserModel> trainUserModel(const EnrollmentSamples& samples,
                                       const UserModelTraining& training, Rng& rng) {
  const auto started = std::chrono::steady_clock::now();
  if (!training.background) return failedPrecondition("no background data source for training");
  auto background = training.background();
  if (!background.isOk()) return background.status();
  StoredUserModel out;
  auto model = UserModel::train(samples, background.value().faces, background.value().bodies,
                                training.options, rng, &out.report);
  if (!model.isOk()) return model.status();
  out.model = std::move(model.value());
  out.retrained = true;
  out.elapsed_ms = msSince(started);
  return out;
}

Result<StoredUserModel> loadUserModel(EnrollmentStore& store, const std::string& name,
                                      const UserModelTraining& training, Rng& rng,
                                      bool force_retrain) {
  const auto started = std::chrono::steady_clock::now();
  auto samples = store.loadUser(name);
  if (!samples.isOk()) return samples.status();
  auto models = store.loadModels(name);
  if (!models.isOk()) return models.status();
  const std::string params = userModelParams(training, samples.value());

  std::string reason = force_retrain ? "retraining was asked for" : "no stored model";
  bool warning = false;
  if (!force_retrain) {
    for (const ModelRecord& record : models.value()) {
      if (record.kind != kUserModelKind) continue;
      if (record.version != kUserModelFormatVersion) {
        reason = "the stored model has format version " + std::to_string(record.version) +
                 ", this build writes " + std::to_string(kUserModelFormatVersion);
        break;
      }
      if (record.params != params) {
        reason = "the samples or the training parameters changed since the model was stored";
        break;
      }
      StoredUserModel out;
      auto model =
          UserModel::deserialize(record.blob, samples.value(), training.options, &out.report);
      if (model.isOk()) {
        out.model = std::move(model.value());
        out.elapsed_ms = msSince(started);
        return out;
      }
      reason = model.status().message();
      warning = true;
      break;
    }
  }
  if (warning) {
    moduleLogger("recognition")
        ->warn("enrollment store '{}': the model of '{}' is unusable ({}); retraining",
               store.path(), name, reason);
  }
  auto trained = trainUserModel(samples.value(), training, rng);
  if (!trained.isOk()) return trained.status();
  StoredUserModel out = std::move(trained.value());
  out.reason = reason;
  out.warning = warning;
  const ModelRecord record{kUserModelKind, kUserModelFormatVersion, params,
                           out.model->serialize(out.report)};
  if (Status s = store.putModel(name, record); s.isOk()) {
    out.saved = true;
  } else {
    out.warning = true;
    moduleLogger("recognition")
        ->warn("enrollment store '{}': the retrained model of '{}' could not be stored: {}",
               store.path(), name, s.message());
  }
  out.elapsed_ms = msSince(started);
  return out;
}

}  // namespace attendant::recognition
