#include "backend/recognition/enrollment/upper_body_recognizer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "backend/recognition/body/body_features.h"
#include "backend/recognition/body/model_codec.h"

namespace attendant::recognition {
namespace {

using msg::Joint;

constexpr std::array<Joint, 12> kUpperJoints = {
    Joint::kHead,         Joint::kShoulderCenter, Joint::kSpine,     Joint::kHipCenter,
    Joint::kShoulderLeft, Joint::kShoulderRight,  Joint::kElbowLeft, Joint::kElbowRight,
    Joint::kWristLeft,    Joint::kWristRight,     Joint::kHipLeft,   Joint::kHipRight};

std::array<double, kUpperBodyFeatureCount> upperSegments(const BodySegments& s) {
  return {s.cervical,       s.thoracic,       s.lumbar,         s.shoulder_left,
          s.shoulder_right, s.shoulder_width, s.upper_arm_left, s.upper_arm_right,
          s.forearm_left,   s.forearm_right,  s.hip_width};
}

double median(std::vector<double>& values) {
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
  double m = values[mid];
  if (values.size() % 2 == 0) {
    m = 0.5 * (m + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
  }
  return m;
}

}  // namespace

bool UpperBodyRecognizer::usable(const msg::Skeleton& frame) const {
  for (Joint j : kUpperJoints) {
    if (frame.stateOf(j) != msg::JointState::kTracked) return false;
  }
  // Upright: the shoulders above the hips (optical frame, y down).
  if (frame.at(Joint::kShoulderCenter).y() > frame.at(Joint::kHipCenter).y() - 0.2) return false;
  const BodySegments s = measureSegments(frame);
  const double left = s.upper_arm_left + s.forearm_left;
  const double right = s.upper_arm_right + s.forearm_right;
  const double mean = 0.5 * (left + right);
  return mean > 0.0 && std::abs(left - right) / mean <= options_.max_asymmetry;
}

std::optional<std::vector<double>> UpperBodyRecognizer::windowFeatures(
    const std::vector<const msg::Skeleton*>& frames) const {
  std::array<std::vector<double>, kUpperBodyFeatureCount> columns;
  for (const msg::Skeleton* frame : frames) {
    if (!usable(*frame)) continue;
    const auto segments = upperSegments(measureSegments(*frame));
    for (int i = 0; i < kUpperBodyFeatureCount; ++i) columns[i].push_back(segments[i]);
  }
  if (columns[0].empty()) return std::nullopt;
  std::vector<double> features(kUpperBodyFeatureCount);
  for (int i = 0; i < kUpperBodyFeatureCount; ++i) features[i] = median(columns[i]);
  return features;
}

Status UpperBodyRecognizer::train(const std::vector<BodyTrainingSequence>& sequences, Rng& rng) {
  std::vector<std::vector<double>> x;
  std::vector<bool> is_target;
  std::vector<int> block;
  const int folds = std::max(2, options_.svm.probability_folds);
  for (const BodyTrainingSequence& sequence : sequences) {
    std::vector<std::vector<double>> rows;
    const int n = static_cast<int>(sequence.frames.size());
    const int window = std::min(options_.window, std::max(1, n));
    for (int start = 0; start + window <= n; start += std::max(1, options_.training_stride)) {
      std::vector<const msg::Skeleton*> frames;
      for (int k = start; k < start + window; ++k) frames.push_back(&sequence.frames[k]);
      if (auto f = windowFeatures(frames)) rows.push_back(std::move(*f));
    }
    // Evenly spaced subset, so long takes do not dominate.
    const std::size_t keep =
        std::min(rows.size(), static_cast<std::size_t>(options_.max_samples_per_sequence));
    for (std::size_t i = 0; i < keep; ++i) {
      const std::size_t r = keep == rows.size() ? i : i * rows.size() / keep;
      x.push_back(rows[r]);
      is_target.push_back(sequence.is_target);
      block.push_back(static_cast<int>(i * folds / std::max<std::size_t>(1, keep)));
    }
  }
  const auto n_target = std::count(is_target.begin(), is_target.end(), true);
  const auto n_other = static_cast<long>(is_target.size()) - n_target;
  if (n_target == 0 || n_other == 0) {
    return invalidArgument(
        "upper-body training needs usable windows of the user and of other people (user " +
        std::to_string(n_target) + ", others " + std::to_string(n_other) + ")");
  }
  if (Status s = scaler_.fit(x); !s.isOk()) return s;
  for (auto& row : x) row = scaler_.transform(row);
  SvmParams params = options_.svm;
  params.target_weight = std::clamp(static_cast<double>(n_other) / static_cast<double>(n_target),
                                    1.0, options_.max_target_weight);
  return svm_.train(x, is_target, params, rng, &block);
}

std::optional<double> UpperBodyRecognizer::scoreWindow(
    const std::vector<const msg::Skeleton*>& frames) const {
  if (!trained()) return std::nullopt;
  auto f = windowFeatures(frames);
  if (!f) return std::nullopt;
  return svm_.probability(scaler_.transform(*f));
}

void UpperBodyRecognizer::write(ModelWriter& out) const {
  scaler_.write(out);
  svm_.write(out);
}

Status UpperBodyRecognizer::read(ModelReader& in) {
  MinMaxScaler scaler;
  SvmClassifier svm;
  if (Status s = scaler.read(in); !s.isOk()) return s;
  if (scaler.dimension() != static_cast<std::size_t>(kUpperBodyFeatureCount)) {
    return dataLoss("stored upper-body limits have " + std::to_string(scaler.dimension()) +
                    " features, expected " + std::to_string(kUpperBodyFeatureCount));
  }
  if (Status s = svm.read(in); !s.isOk()) return s;
  scaler_ = std::move(scaler);
  svm_ = std::move(svm);
  return Status::ok();
}

}  // namespace attendant::recognition
