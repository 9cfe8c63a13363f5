// Body size from the upper body only: what the chest camera sees of a
// person followed at 1.8 m. The camera (1.35 m high, 43 deg vertical field
// of view) sees from the knees up at that distance, so the thigh and lower
// leg segments the thesis features and the improved method need are
// inferred or missing, and BodyRecognizer finds no usable frame. This
// recognizer uses the segments that stay in view: cervical, thoracic and
// lumbar spine, both shoulder halves and the shoulder width, upper arms,
// forearms and the hip width; per window the per-segment median over the
// usable frames (as the improved method does, for the same reason: single
// frames jitter by more than people differ), min-max scaled with the
// training limits (eq. 2.11) into an RBF C-SVC with Platt probabilities.
#pragma once

#include <optional>
#include <vector>

#include "backend/core/rng.h"
#include "backend/core/status.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/recognition/body/body_recognizer.h"
#include "backend/recognition/body/min_max_scaler.h"
#include "backend/recognition/body/svm_classifier.h"

namespace attendant::recognition {

class ModelReader;
class ModelWriter;

constexpr int kUpperBodyFeatureCount = 11;

struct UpperBodyOptions {
  SvmParams svm{0.5, 2.0, 1.0, 3};
  int window = 15;                     // frames per decision, 1
  int training_stride = 3;             // frames between training windows, 1
  int max_samples_per_sequence = 100;  // training windows kept per take, 1
  double max_asymmetry = 0.25;         // |left - right| / mean arm length, 1
  double max_target_weight = 10.0;     // cap on the class-imbalance weight of the user, 1
};

// Training is not thread-safe; the const methods are.
class UpperBodyRecognizer {
 public:
  explicit UpperBodyRecognizer(UpperBodyOptions options = {}) : options_(options) {}

  // Every upper-body joint tracked, torso upright, arms symmetric.
  bool usable(const msg::Skeleton& frame) const;
  // Median segments over the usable frames; nullopt when none is usable.
  std::optional<std::vector<double>> windowFeatures(
      const std::vector<const msg::Skeleton*>& frames) const;

  Status train(const std::vector<BodyTrainingSequence>& sequences, Rng& rng);
  bool trained() const { return svm_.trained(); }
  std::optional<double> scoreWindow(const std::vector<const msg::Skeleton*>& frames) const;

  const UpperBodyOptions& options() const { return options_; }

  // The training limits and the SVM (model_codec.h); options are the
  // caller's. Precondition for write: trained(). read() checks that the
  // limits have kUpperBodyFeatureCount features.
  void write(ModelWriter& out) const;
  Status read(ModelReader& in);

 private:
  UpperBodyOptions options_;
  MinMaxScaler scaler_;
  SvmClassifier svm_;
};

}  // namespace attendant::recognition
