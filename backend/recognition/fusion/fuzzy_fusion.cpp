#include "backend/recognition/fusion/fuzzy_fusion.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "backend/recognition/fusion/fll_locator.h"
#include "backend/recognition/fusion/rule_marginalizer.h"

namespace attendant::recognition {
namespace {

const char* const kInputs[3] = {kFaceInput, kBodyInput, kDressInput};
const char* const kShortNames[3] = {"face", "body", "dress"};

// "without_face", "body_only", ...: the block used for a presence mask
// (bit i set = input i present).
std::string blockName(unsigned mask) {
  if (mask == 7u) return kFullRuleBlock;
  int present = 0;
  for (int i = 0; i < 3; ++i) present += (mask >> i) & 1u;
  for (int i = 0; i < 3; ++i) {
    const bool has = (mask >> i) & 1u;
    if (present == 2 && !has) return std::string("without_") + kShortNames[i];
    if (present == 1 && has) return std::string(kShortNames[i]) + "_only";
  }
  return "";
}

std::optional<double> usable(const std::optional<double>& v) {
  if (!v || std::isnan(*v)) return std::nullopt;
  return std::clamp(*v, 0.0, 1.0);
}

}  // namespace

FuzzyFusionOptions FuzzyFusionOptions::fromConfig(const Config& config) {
  FuzzyFusionOptions o;
  o.rule_file = config.getString("recognition.fusion.rule_file");
  o.accept_threshold = config.getDouble("recognition.fusion.accept_threshold");
  return o;
}

FuzzyFusion::FuzzyFusion(std::unique_ptr<fl::Engine> engine, std::string source,
                         double accept_threshold)
    : engine_(std::move(engine)), source_(std::move(source)), accept_threshold_(accept_threshold) {}

FuzzyFusion::~FuzzyFusion() = default;

Result<std::unique_ptr<FuzzyFusion>> FuzzyFusion::load(const FuzzyFusionOptions& options) {
  Result<std::string> path = findFusionRuleFile(options.rule_file);
  if (!path.isOk()) return path.status();
  std::ifstream in(path.value());
  if (!in) return notFound("fusion rule file '" + path.value() + "' cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return fromText(text.str(), path.value(), options.accept_threshold);
}

Result<std::unique_ptr<FuzzyFusion>> FuzzyFusion::fromText(const std::string& fll_text,
                                                           const std::string& source_name,
                                                           double accept_threshold) {
  std::unique_ptr<fl::Engine> engine;
  try {
    engine.reset(fl::FllImporter().fromString(fll_text));
  } catch (const fl::Exception& e) {
    return invalidArgument(source_name + ": not a valid FLL rule base: " + e.getWhat());
  }
  std::string problems;
  if (!engine->isReady(&problems)) {
    return invalidArgument(source_name + ": fuzzy engine not ready: " + problems);
  }
  for (const char* name : kInputs) {
    if (!engine->hasInputVariable(name)) {
      return invalidArgument(source_name + ": missing input variable '" + name +
                             "' (needed: face_distance, body_similarity, dress_similarity)");
    }
  }
  if (!engine->hasOutputVariable(kUserScoreOutput)) {
    return invalidArgument(source_name + ": missing output variable 'user_score'");
  }
  if (!engine->hasRuleBlock(kFullRuleBlock)) {
    return invalidArgument(source_name + ": missing rule block 'full'");
  }
  std::unique_ptr<FuzzyFusion> fusion(
      new FuzzyFusion(std::move(engine), source_name, accept_threshold));
  if (Status s = fusion->buildMarginalBlocks(); !s.isOk()) {
    return invalidArgument(source_name + ": " + s.message());
  }
  return fusion;
}

Status FuzzyFusion::buildMarginalBlocks() {
  const fl::RuleBlock* full = engine_->getRuleBlock(kFullRuleBlock);
  Result<std::vector<RuleParts>> parts = decomposeRules(*full);
  if (!parts.isOk()) return parts.status();
  for (unsigned mask = 1; mask < 7u; ++mask) {
    std::vector<std::string> missing;
    for (int i = 0; i < 3; ++i) {
      if (!((mask >> i) & 1u)) missing.emplace_back(kInputs[i]);
    }
    fl::RuleBlock* block = full->clone();
    block->setName(blockName(mask));
    block->setDescription("'full' with " + std::to_string(missing.size()) +
                          " input(s) marginalised");
    while (block->numberOfRules() > 0) delete block->removeRule(0);
    try {
      for (const std::string& text : marginalRuleTexts(parts.value(), missing)) {
        block->addRule(fl::Rule::parse(text, engine_.get()));
      }
    } catch (const fl::Exception& e) {
      delete block;
      return internalError(std::string("marginal rule did not parse: ") + e.getWhat());
    }
    block->setEnabled(false);
    engine_->addRuleBlock(block);
  }
  return Status::ok();
}

Result<FusionResult> FuzzyFusion::fuse(const FusionInputs& inputs) {
  FusionResult result;
  result.inputs.face_distance = usable(inputs.face_distance);
  result.inputs.body_similarity = usable(inputs.body_similarity);
  result.inputs.dress_similarity = usable(inputs.dress_similarity);
  const std::optional<double>* values[3] = {&result.inputs.face_distance,
                                            &result.inputs.body_similarity,
                                            &result.inputs.dress_similarity};
  unsigned mask = 0;
  for (int i = 0; i < 3; ++i) {
    if (values[i]->has_value()) {
      mask |= 1u << i;
      engine_->getInputVariable(kInputs[i])->setValue(**values[i]);
    } else {
      // Not referenced by the marginal block; NaN makes any mistake visible.
      engine_->getInputVariable(kInputs[i])->setValue(fl::nan);
    }
  }
  if (mask == 0) return invalidArgument("fusion needs at least one modality score");
  result.rule_block = blockName(mask);
  for (std::size_t b = 0; b < engine_->numberOfRuleBlocks(); ++b) {
    fl::RuleBlock* block = engine_->getRuleBlock(b);
    block->setEnabled(block->getName() == result.rule_block);
  }
  engine_->process();
  result.score = engine_->getOutputVariable(kUserScoreOutput)->getValue();
  if (std::isnan(result.score)) {
    return internalError(source_ + ": no rule fired for these inputs");
  }
  // An output of HIGH alone defuzzifies to its peak, the thesis' threshold
  // 0.75, give or take rounding in the centroid sum (1e-15 either side,
  // which made "HIGH" accepted in some frames and rejected in others). The
  // thesis means HIGH to be accepted (one modality may fail), so the
  // comparison forgives rounding.
  result.accepted = result.score >= accept_threshold_ - kScoreRounding;
  for (const fl::Rule* rule : engine_->getRuleBlock(result.rule_block)->rules()) {
    const double a = rule->getActivationDegree();
    if (a > 0.0) result.fired.push_back({rule->getText(), a});
  }
  return result;
}

std::vector<std::string> FuzzyFusion::ruleTexts(const std::string& block_name) const {
  std::vector<std::string> texts;
  if (!engine_->hasRuleBlock(block_name)) return texts;
  for (const fl::Rule* rule : engine_->getRuleBlock(block_name)->rules()) {
    texts.push_back(rule->getText());
  }
  return texts;
}

std::vector<MembershipCurve> FuzzyFusion::membershipCurves(const std::string& variable,
                                                           int samples) const {
  const fl::Variable* v = nullptr;
  if (engine_->hasInputVariable(variable)) v = engine_->getInputVariable(variable);
  if (engine_->hasOutputVariable(variable)) v = engine_->getOutputVariable(variable);
  std::vector<MembershipCurve> curves;
  if (v == nullptr) return curves;
  const int n = std::max(2, samples);
  const double lo = v->getMinimum();
  const double hi = v->getMaximum();
  for (const fl::Term* term : v->terms()) {
    MembershipCurve curve{term->getName(), {}};
    for (int i = 0; i < n; ++i) {
      const double x = lo + (hi - lo) * i / (n - 1);
      curve.points.emplace_back(x, static_cast<double>(term->membership(x)));
    }
    curves.push_back(std::move(curve));
  }
  return curves;
}

}  // namespace attendant::recognition
