// Body-size modality (thesis 2.2.2): body-size features per skeleton,
// min-max scaled to [-1, 1] with the training limits (eq. 2.11), an RBF
// C-SVC trained on the enrolled user against other people, and
// P(user | features) as the similarity in [0, 1].
//
// Two methods, selectable:
//  - kBaseline: the thesis exactly. The 12 features of every frame are a
//    sample (C = 32, gamma = 8); a window's similarity is the mean of its
//    frames' similarities.
//  - kImproved: only plausible frames are used (skeleton_quality.h); a
//    window's body is the per-segment median over its usable frames, and
//    its features are the 18 median segment lengths of BodySegments
//    instead of the 12 thesis features; training samples are such windows
//    too (sliding over each training take). Why: per-frame Kinect bone
//    lengths jitter by 2-5 cm, more than the 1-3 cm by which people differ,
//    so single frames are ambiguous; and on UTKinect the segments the
//    thesis leaves out (cervical spine, shoulder and hip widths and halves)
//    are the ones most stable between sessions relative to their spread
//    between people (cervical: 1.1 cm between people, 0.1 cm between
//    sessions), while the thesis' ratios only add noise once lengths are
//    medians.
#pragma once

#include <optional>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/core/status.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/recognition/body/min_max_scaler.h"
#include "backend/recognition/body/skeleton_quality.h"
#include "backend/recognition/body/svm_classifier.h"

namespace attendant::recognition {

class ModelReader;
class ModelWriter;

enum class BodyMethod { kBaseline, kImproved };

const char* bodyMethodName(BodyMethod method);
// "baseline" or "improved"; invalidArgument otherwise.
Result<BodyMethod> parseBodyMethod(const std::string& name);

struct BodyRecognizerOptions {
  BodyMethod method = BodyMethod::kImproved;
  SvmParams baseline_svm{32.0, 8.0, 1.0, 3};  // the thesis' cross-validated values
  SvmParams improved_svm{0.5, 2.0, 1.0, 3};   // from body-grid on UTKinect e01
  int window = 15;                            // frames per decision, 1
  int max_samples_per_sequence = 300;         // training samples kept per take (evenly spaced), 1
  int training_stride = 3;                    // improved: frames between training windows, 1
  double accept_similarity = 0.5;             // similarity accepted as the user, 1
  SkeletonQualityOptions quality;

  static BodyRecognizerOptions fromConfig(const Config& config);
};

// One take of one person, frames in time order.
struct BodyTrainingSequence {
  std::vector<msg::Skeleton> frames;
  bool is_target = false;
};

// Unscaled training samples. `block[i]` numbers contiguous stretches of a
// take (0 .. blocks-1), for cross-validation folds that do not put nearly
// identical neighbouring frames on both sides of a split.
struct BodyTrainingSet {
  std::vector<std::vector<double>> x;
  std::vector<bool> is_target;
  std::vector<int> block;
};

// Training is not thread-safe; the const scoring methods are.
class BodyRecognizer {
 public:
  explicit BodyRecognizer(BodyRecognizerOptions options = {});

  // The samples train() would use, cut into `blocks` blocks per take.
  BodyTrainingSet buildTrainingSet(const std::vector<BodyTrainingSequence>& sequences,
                                   int blocks) const;

  Status train(const std::vector<BodyTrainingSequence>& sequences, Rng& rng);
  bool trained() const { return svm_.trained(); }

  // Similarity of one frame; nullopt when the improved method finds the
  // frame implausible.
  std::optional<double> scoreFrame(const msg::Skeleton& frame) const;
  // Similarity of a window of consecutive frames (see the class comment);
  // nullopt when no frame is usable.
  std::optional<double> scoreWindow(const std::vector<const msg::Skeleton*>& frames) const;

  const BodyRecognizerOptions& options() const { return options_; }
  const MinMaxScaler& scaler() const { return scaler_; }

  // The training limits and the SVM (model_codec.h); the options are not
  // stored, the caller constructs with the ones it trained with.
  // Precondition for write: trained().
  void write(ModelWriter& out) const;
  Status read(ModelReader& in);

 private:
  std::optional<std::vector<double>> windowFeatures(
      const std::vector<const msg::Skeleton*>& frames) const;
  double similarity(const std::vector<double>& raw_features) const;

  BodyRecognizerOptions options_;
  MinMaxScaler scaler_;
  SvmClassifier svm_;
};

}  // namespace attendant::recognition
