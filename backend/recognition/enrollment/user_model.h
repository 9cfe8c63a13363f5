// The trained recognizers of one enrolled user (thesis 2.2): Fisherfaces
// with the user against background faces, the body-size SVMs (the full
// improved method when legs are in view, the upper-body variant otherwise)
// against background skeleton takes, and the dress template Z(0).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/core/status.h"
#include "backend/recognition/body/body_recognizer.h"
#include "backend/recognition/dress/dress_colour_features.h"
#include "backend/recognition/enrollment/background_set.h"
#include "backend/recognition/enrollment/enrollment_types.h"
#include "backend/recognition/enrollment/upper_body_recognizer.h"
#include "backend/recognition/face/face_recognizer.h"

namespace attendant::recognition {

constexpr int kUserFaceLabel = 0;  // background faces keep their ORL subject numbers (>= 1)
// Version of UserModel::serialize's encoding; a stored model of another
// version is retrained, not read.
constexpr int kUserModelFormatVersion = 1;

struct UserModelOptions {
  FaceRecognizerOptions face;
  BodyRecognizerOptions body;
  UpperBodyOptions upper_body;
  DressColourOptions dress;

  // recognition.face/body/dress.* and enrollment.*.
  static UserModelOptions fromConfig(const Config& config);
};

struct BodyScore {
  double similarity = 0.0;
  bool full_body = false;  // the full improved method (legs in view), else upper body
};

// Training is not thread-safe; after train() the const scoring is.
class UserModel {
 public:
  // Validation: every 4th block of the user's samples is held out; for the
  // background, faces 9-10 of every subject and every take but the first.
  static Result<std::unique_ptr<UserModel>> train(const EnrollmentSamples& samples,
                                                  const BackgroundFaces& faces,
                                                  const BackgroundBodies& bodies,
                                                  const UserModelOptions& options, Rng& rng,
                                                  EnrollmentReport* report);

  // The trained state (Fisherfaces, both body-size SVMs with their min-max
  // limits) and `report` (the validation of this training) as one blob:
  // magic, format version, payload length and FNV-1a checksum, then the
  // payload. The dress template Z(0) is not in it: it is a sample
  // (EnrollmentSamples::dress), stored and loaded as such.
  std::string serialize(const EnrollmentReport& report) const;
  // The model serialize() wrote, with `options` (those it was trained
  // with; the caller checks that) and the name and Z(0) of `samples`.
  // dataLoss for a blob that is truncated, fails its checksum, has another
  // format version or does not decode; never reads out of bounds.
  static Result<std::unique_ptr<UserModel>> deserialize(const std::string& blob,
                                                        const EnrollmentSamples& samples,
                                                        const UserModelOptions& options,
                                                        EnrollmentReport* report);

  std::optional<FaceScore> scoreFace(const cv::Mat& prepared_face) const;
  // The full-body method when at least `min_usable` frames of the window
  // pass its quality checks, else the upper-body method under the same
  // condition, else nullopt: a median over a few frames (a turn, feet
  // leaving the image) lands far from the user's sizes and would read as
  // "someone else" rather than "not measured".
  std::optional<BodyScore> scoreBody(const std::vector<const msg::Skeleton*>& window,
                                     int min_usable = 1) const;
  std::optional<double> scoreDress(const DressSignature& signature) const;

  const std::string& name() const { return name_; }
  const UserModelOptions& options() const { return options_; }
  bool hasFace() const { return face_.trained(); }

 private:
  explicit UserModel(UserModelOptions options);

  UserModelOptions options_;
  std::string name_;
  FaceRecognizer face_;
  BodyRecognizer body_;
  UpperBodyRecognizer upper_;
  DressSignature dress_;
};

}  // namespace attendant::recognition
