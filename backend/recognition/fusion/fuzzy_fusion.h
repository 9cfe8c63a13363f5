// Matching-score fusion of the three modalities by Mamdani fuzzy inference
// (thesis 2.2.4) on fuzzylite 6, with the rule base read from an FLL file
// (resources/fusion/user_fusion.fll) so it can be inspected and tuned
// without rebuilding.
//
// The FLL must define input variables face_distance, body_similarity,
// dress_similarity, an output variable user_score and a rule block "full"
// whose rules are conjunctions of plain propositions. When modalities are
// missing, a rule block derived by marginalising them (rule_marginalizer.h)
// is used instead; the result names the block and lists the rules that
// fired with their activation degrees.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/status.h"
#include "backend/recognition/fusion/fusion_types.h"

namespace fl {
class Engine;
}

namespace attendant::recognition {

constexpr const char* kFaceInput = "face_distance";
constexpr const char* kBodyInput = "body_similarity";
constexpr const char* kDressInput = "dress_similarity";
constexpr const char* kUserScoreOutput = "user_score";
constexpr const char* kFullRuleBlock = "full";
// Defuzzified scores within this of the accept threshold count as reaching
// it (centroid rounding; see fuse()), 1.
constexpr double kScoreRounding = 1e-9;

// One linguistic term of a variable sampled over the variable's range, for
// plotting: (x, membership) pairs.
struct MembershipCurve {
  std::string term;
  std::vector<std::pair<double, double>> points;
};

struct FuzzyFusionOptions {
  std::string rule_file;           // empty: see fll_locator.h
  double accept_threshold = 0.75;  // user score accepted as the user (>=, up to kScoreRounding), 1

  static FuzzyFusionOptions fromConfig(const Config& config);
};

// Not thread-safe: fuzzylite engines keep the last inputs and activations.
// One instance per thread.
class FuzzyFusion {
 public:
  static Result<std::unique_ptr<FuzzyFusion>> load(const FuzzyFusionOptions& options);
  // `source_name` names the text in error messages.
  static Result<std::unique_ptr<FuzzyFusion>> fromText(const std::string& fll_text,
                                                       const std::string& source_name,
                                                       double accept_threshold);
  ~FuzzyFusion();

  // invalidArgument when no modality is present (there is nothing to decide
  // on). Inputs are clamped to [0, 1]; NaN counts as missing.
  Result<FusionResult> fuse(const FusionInputs& inputs);

  // Rule texts of a block ("full" or a marginal block such as
  // "without_face", "body_only"); empty for an unknown block.
  std::vector<std::string> ruleTexts(const std::string& block = kFullRuleBlock) const;
  // The terms of an input or output variable (kFaceInput, ..,
  // kUserScoreOutput) as fuzzylite evaluates them, at `samples` evenly
  // spaced points over its range; empty for an unknown variable.
  std::vector<MembershipCurve> membershipCurves(const std::string& variable,
                                                int samples = 101) const;
  double acceptThreshold() const { return accept_threshold_; }
  const std::string& source() const { return source_; }

 private:
  FuzzyFusion(std::unique_ptr<fl::Engine> engine, std::string source, double accept_threshold);
  Status buildMarginalBlocks();

  std::unique_ptr<fl::Engine> engine_;
  std::string source_;
  double accept_threshold_;
};

}  // namespace attendant::recognition
