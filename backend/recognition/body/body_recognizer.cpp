#include "backend/recognition/body/body_recognizer.h"

#include <algorithm>

#include "backend/recognition/body/model_codec.h"

namespace attendant::recognition {
namespace {

std::vector<double> thesisFeatures(const msg::Skeleton& frame) {
  const BodyFeatures f = bodyFeatures(frame);
  return {f.begin(), f.end()};
}

// Indices of at most `max_count` evenly spaced items out of `count`.
std::vector<std::size_t> evenlySpaced(std::size_t count, int max_count) {
  std::vector<std::size_t> out;
  if (max_count <= 0 || count <= static_cast<std::size_t>(max_count)) {
    for (std::size_t i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  const double step = static_cast<double>(count) / max_count;
  for (int i = 0; i < max_count; ++i) out.push_back(static_cast<std::size_t>(i * step));
  return out;
}

}  // namespace

const char* bodyMethodName(BodyMethod method) {
  return method == BodyMethod::kBaseline ? "baseline" : "improved";
}

Result<BodyMethod> parseBodyMethod(const std::string& name) {
  if (name == "baseline") return BodyMethod::kBaseline;
  if (name == "improved") return BodyMethod::kImproved;
  return invalidArgument("body method '" + name + "': allowed values are baseline, improved");
}

BodyRecognizerOptions BodyRecognizerOptions::fromConfig(const Config& config) {
  BodyRecognizerOptions o;
  Result<BodyMethod> method = parseBodyMethod(config.getString("recognition.body.method"));
  if (method.isOk()) o.method = method.value();
  o.baseline_svm.c = config.getDouble("recognition.body.svm_c");
  o.baseline_svm.gamma = config.getDouble("recognition.body.svm_gamma");
  o.improved_svm.c = config.getDouble("recognition.body.improved_svm_c");
  o.improved_svm.gamma = config.getDouble("recognition.body.improved_svm_gamma");
  o.window = static_cast<int>(config.getInt("recognition.body.window"));
  o.max_samples_per_sequence =
      static_cast<int>(config.getInt("recognition.body.max_samples_per_take"));
  o.training_stride = static_cast<int>(config.getInt("recognition.body.training_stride"));
  o.accept_similarity = config.getDouble("recognition.body.accept_similarity");
  o.quality = SkeletonQualityOptions::fromConfig(config);
  return o;
}

BodyRecognizer::BodyRecognizer(BodyRecognizerOptions options) : options_(std::move(options)) {}

std::optional<std::vector<double>> BodyRecognizer::windowFeatures(
    const std::vector<const msg::Skeleton*>& frames) const {
  const std::optional<BodySegments> segments = medianSegments(frames, options_.quality);
  if (!segments) return std::nullopt;
  const std::array<double, kBodySegmentCount> a = segmentArray(*segments);
  return std::vector<double>(a.begin(), a.end());
}

BodyTrainingSet BodyRecognizer::buildTrainingSet(const std::vector<BodyTrainingSequence>& sequences,
                                                 int blocks) const {
  BodyTrainingSet set;
  const int w = std::max(1, options_.window);
  const int stride = std::max(1, options_.training_stride);
  for (const BodyTrainingSequence& seq : sequences) {
    std::vector<std::vector<double>> samples;
    if (options_.method == BodyMethod::kBaseline) {
      for (const msg::Skeleton& f : seq.frames) samples.push_back(thesisFeatures(f));
    } else {
      const int n = static_cast<int>(seq.frames.size());
      // Windows of w frames every `stride` frames; a take shorter than one
      // window gives one window of all its frames.
      for (int start = 0; start == 0 || start + w <= n; start += stride) {
        std::vector<const msg::Skeleton*> window;
        for (int i = start; i < std::min(n, start + w); ++i) window.push_back(&seq.frames[i]);
        if (std::optional<std::vector<double>> f = windowFeatures(window)) {
          samples.push_back(std::move(*f));
        }
        if (start + w >= n) break;
      }
    }
    const std::vector<std::size_t> keep =
        evenlySpaced(samples.size(), options_.max_samples_per_sequence);
    for (std::size_t k = 0; k < keep.size(); ++k) {
      set.x.push_back(std::move(samples[keep[k]]));
      set.is_target.push_back(seq.is_target);
      set.block.push_back(static_cast<int>(k * std::max(1, blocks) / keep.size()));
    }
  }
  return set;
}

Status BodyRecognizer::train(const std::vector<BodyTrainingSequence>& sequences, Rng& rng) {
  const SvmParams& params =
      options_.method == BodyMethod::kImproved ? options_.improved_svm : options_.baseline_svm;
  BodyTrainingSet set = buildTrainingSet(sequences, std::max(2, params.probability_folds));
  const auto n_target = std::count(set.is_target.begin(), set.is_target.end(), true);
  if (n_target == 0 || n_target == static_cast<long>(set.is_target.size())) {
    return invalidArgument("body training needs usable frames of the user and of other people");
  }
  if (Status s = scaler_.fit(set.x); !s.isOk()) return s;
  for (std::vector<double>& row : set.x) row = scaler_.transform(row);
  // Probability folds by contiguous blocks: neighbouring frames (and
  // overlapping windows) are near copies, and random folds would calibrate
  // the sigmoid on them.
  return svm_.train(set.x, set.is_target, params, rng, &set.block);
}

double BodyRecognizer::similarity(const std::vector<double>& raw_features) const {
  return svm_.probability(scaler_.transform(raw_features));
}

std::optional<double> BodyRecognizer::scoreFrame(const msg::Skeleton& frame) const {
  if (!trained()) return std::nullopt;
  if (options_.method == BodyMethod::kBaseline) return similarity(thesisFeatures(frame));
  std::optional<std::vector<double>> f = windowFeatures({&frame});
  if (!f) return std::nullopt;
  return similarity(*f);
}

std::optional<double> BodyRecognizer::scoreWindow(
    const std::vector<const msg::Skeleton*>& frames) const {
  if (!trained() || frames.empty()) return std::nullopt;
  if (options_.method == BodyMethod::kBaseline) {
    double sum = 0.0;
    for (const msg::Skeleton* f : frames) sum += similarity(thesisFeatures(*f));
    return sum / static_cast<double>(frames.size());
  }
  std::optional<std::vector<double>> f = windowFeatures(frames);
  if (!f) return std::nullopt;
  return similarity(*f);
}

void BodyRecognizer::write(ModelWriter& out) const {
  scaler_.write(out);
  svm_.write(out);
}

Status BodyRecognizer::read(ModelReader& in) {
  MinMaxScaler scaler;
  SvmClassifier svm;
  if (Status s = scaler.read(in); !s.isOk()) return s;
  const std::size_t expected =
      options_.method == BodyMethod::kBaseline ? kBodyFeatureCount : kBodySegmentCount;
  if (scaler.dimension() != expected) {
    return dataLoss("stored body-size limits have " + std::to_string(scaler.dimension()) +
                    " features, the " + bodyMethodName(options_.method) + " method has " +
                    std::to_string(expected));
  }
  if (Status s = svm.read(in); !s.isOk()) return s;
  scaler_ = std::move(scaler);
  svm_ = std::move(svm);
  return Status::ok();
}

}  // namespace attendant::recognition
