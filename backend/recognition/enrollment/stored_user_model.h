// Trained user models kept in the enrollment store, so that loading a user
// does not retrain (training takes about a second and needs the background
// data; reading the stored model takes milliseconds and needs neither).
//
// A user has one models row of kind "user_model": version =
// kUserModelFormatVersion, params = userModelParams() (the format, the
// OpenCV version, a fingerprint of the user's samples, the background
// subject lists and every option training depends on), blob =
// UserModel::serialize(). loadUserModel() uses the stored model when
// version and params equal what it would train now, and otherwise trains
// and writes the new model back: when there is none, when the samples,
// options or format differ (retrained quietly, with the reason), and when
// the blob does not decode (retrained with a warning). Nothing in a stored
// model can crash the loader: the blob is checksummed and every field is
// checked before use.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/core/status.h"
#include "backend/recognition/enrollment/background_set.h"
#include "backend/recognition/enrollment/enrollment_store.h"
#include "backend/recognition/enrollment/user_model.h"

namespace attendant::recognition {

constexpr char kUserModelKind[] = "user_model";

// What training needs besides the user's samples.
struct UserModelTraining {
  UserModelOptions options;
  std::string face_background;  // enrollment.face_background, as configured
  std::string body_background;  // enrollment.body_background
  // The background people; called only when a model is trained.
  std::function<Result<BackgroundSet>()> background;

  // From config; `detector` (which crops the background faces) must
  // outlive the returned value.
  static UserModelTraining fromConfig(const Config& config, FaceDetector& detector);
  // From config, with a background loader that makes a face detector of its
  // own (recognition.face.*) on every call: the value shares nothing with
  // its creator, so a copy may train on another thread (live enrollment's
  // training worker) while the caller's detector is busy.
  static UserModelTraining standalone(const Config& config);
};

// FNV-1a over every face, skeleton and the dress template: a changed sample
// gives another fingerprint.
std::uint64_t samplesFingerprint(const EnrollmentSamples& samples);

// The params text a model trained now from `samples` would be stored with;
// "key=value" items separated by ';', doubles with 17 significant digits.
std::string userModelParams(const UserModelTraining& training, const EnrollmentSamples& samples);

struct StoredUserModel {
  std::unique_ptr<UserModel> model;
  EnrollmentReport report;
  bool retrained = false;   // false: the stored model was used
  bool warning = false;     // the stored model was corrupt (or could not be written back)
  bool saved = false;       // the retrained model was written to the store
  std::string reason;       // why it was retrained, empty when not
  double elapsed_ms = 0.0;  // loading, and training when retrained
};

// The user's model from `store`, retrained as described above (always when
// `force_retrain`). Errors: notFound for an unknown user, the store's
// errors for its samples, and training errors (background data missing,
// too few samples); a store that cannot be written is only a warning.
Result<StoredUserModel> loadUserModel(EnrollmentStore& store, const std::string& name,
                                      const UserModelTraining& training, Rng& rng,
                                      bool force_retrain = false);

// Training alone (no store), as loadUserModel does it.
Result<StoredUserModel> trainUserModel(const EnrollmentSamples& samples,
                                       const UserModelTraining& training, Rng& rng);

}  // namespace attendant::recognition
