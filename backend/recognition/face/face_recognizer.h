// Face modality (thesis 2.2.1): Fisherfaces (OpenCV contrib `face`) with
// nearest-neighbour matching, trained on the enrolled user together with the
// other enrolled users and a background set of other people, one label per
// person.
//
// Output for a query face and a target (the user being verified):
//  - distance: OpenCV's own number, the L2 distance in Fisherface space to
//    the target's nearest training face. The thesis accepts below 1000 in
//    these units (raw_distance_threshold); the scale depends on image size
//    and training set, so it does not transfer between data sets.
//  - normalised = d_target / (d_target + d_other) in [0, 1], with d_other the
//    distance to the nearest training face of anyone else. Low = match; 0.5
//    means "equally close to the target and to someone else", i.e. exactly
//    the nearest-neighbour decision boundary. Dividing by the nearest other
//    person (cohort normalisation) cancels how far the query is from every
//    face (pose, light), which a raw distance cannot, and needs no per-data-set
//    scale.
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "backend/core/config/config.h"
#include "backend/core/status.h"

namespace cv::face {
class FisherFaceRecognizer;
}

namespace attendant::recognition {

class ModelReader;
class ModelWriter;

struct FaceRecognizerOptions {
  int crop_width = 32;                     // px, prepared face size
  int crop_height = 40;                    // px
  double blur_sigma = 0.8;                 // px, Gaussian blur of the prepared face
  double accept_distance = 0.42;           // normalised distance accepted as the target, 1
  double raw_distance_threshold = 1000.0;  // thesis threshold, OpenCV units

  cv::Size cropSize() const { return {crop_width, crop_height}; }
  // prepareFace with these options.
  cv::Mat prepare(const cv::Mat& image, const cv::Rect& face) const;
  static FaceRecognizerOptions fromConfig(const Config& config);
};

struct FaceScore {
  double distance = 0.0;        // OpenCV units, to the target's nearest training face
  double other_distance = 0.0;  // OpenCV units, to the nearest face of anyone else
  double normalised = 0.5;      // distance / (distance + other_distance), low = match
  int nearest_label = -1;       // label of the nearest training face overall
  bool accepted = false;        // normalised <= accept_distance
  // The thesis' rule: nearest face is the target's and distance < 1000.
  bool thesis_accepted = false;
};

// Enrollment: give the user's faces the user's label, every other enrolled
// user's faces their own labels, and the background set (people who will
// never be verified, e.g. ORL subjects) one label per background person.
// Fisherfaces then learns directions that separate all of them, and
// d_other comes from whoever of them the query resembles most.
//
// Training is not thread-safe; after train() returns, score() may be called
// from several threads (it only reads the model).
class FaceRecognizer {
 public:
  explicit FaceRecognizer(FaceRecognizerOptions options = {});
  ~FaceRecognizer();
  FaceRecognizer(FaceRecognizer&&) noexcept;
  FaceRecognizer& operator=(FaceRecognizer&&) noexcept;

  // `faces`: prepared faces (options().prepare), one
  // label per face; at least two distinct labels.
  Status train(const std::vector<cv::Mat>& faces, const std::vector<int>& labels);
  bool trained() const { return model_ != nullptr; }

  // Precondition: trained(). notFound if `target_label` was not trained.
  Result<FaceScore> score(const cv::Mat& prepared_face, int target_label) const;

  const FaceRecognizerOptions& options() const { return options_; }

  // The trained Fisherfaces model (mean, eigenvalues, eigenvectors,
  // training projections and labels, threshold) in model_codec.h's
  // encoding. read() checks every size against this recognizer's crop size
  // and hands OpenCV only a FileStorage that OpenCV's own writer made from
  // the checked matrices (its parser is not made for hostile input), so the
  // read model predicts bit for bit as the written one. dataLoss for data
  // that is not such a model; the recognizer is then left as it was.
  // Precondition for write: trained().
  void write(ModelWriter& out) const;
  Status read(ModelReader& in);

 private:
  FaceRecognizerOptions options_;
  cv::Ptr<cv::face::FisherFaceRecognizer> model_;
  std::vector<int> labels_;  // distinct trained labels
};

}  // namespace attendant::recognition
