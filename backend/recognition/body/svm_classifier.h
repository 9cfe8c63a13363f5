// Two-class C-SVC with an RBF kernel K(u, v) = exp(-gamma |u - v|^2) on
// libsvm (Chang and Lin), as in the thesis (C = 32, gamma = 8 after
// cross-validation), with probability output by Platt scaling.
//
// libsvm's own probability estimates shuffle with the C library's rand();
// here the held-out decision values for the sigmoid come from a k-fold split
// drawn from the injected Rng (or given folds), so training is deterministic
// per seed. The sigmoid is kept increasing: if the held-out fit comes out
// decreasing, it is refitted on the training decision values.
#pragma once

#include <memory>
#include <vector>

#include "backend/core/rng.h"
#include "backend/core/status.h"
#include "backend/recognition/body/platt_scaling.h"

struct svm_model;
struct svm_node;

namespace attendant::recognition {

struct LibsvmModel;  // svm_classifier.cpp
class ModelReader;
class ModelWriter;

struct SvmParams {
  double c = 32.0;             // cost of a margin violation, 1
  double gamma = 8.0;          // RBF width, 1 / (feature unit)^2
  double target_weight = 1.0;  // multiplies C for target samples (class imbalance)
  int probability_folds = 3;   // folds for the Platt sigmoid; < 2 fits on training values
};

// Training is not thread-safe; after train() returns, the const methods may
// be called concurrently. Movable, not copyable (the model points into its
// own training data).
class SvmClassifier {
 public:
  SvmClassifier();
  ~SvmClassifier();
  SvmClassifier(SvmClassifier&&) noexcept;
  SvmClassifier& operator=(SvmClassifier&&) noexcept;

  // `x`: rows of equal length; `is_target`: one flag per row; both classes
  // must be present. `fold_of` (optional, one entry >= 0 per row) fixes the
  // probability folds (fold = fold_of[i] % probability_folds), e.g. to keep
  // temporally adjacent, near-identical frames in the same fold; otherwise
  // rows are shuffled into folds with `rng`.
  Status train(const std::vector<std::vector<double>>& x, const std::vector<bool>& is_target,
               const SvmParams& params, Rng& rng, const std::vector<int>* fold_of = nullptr);
  bool trained() const;

  // Signed distance to the margin; > 0 means target (0 when not trained).
  double decisionValue(const std::vector<double>& x) const;
  // P(target | x) in [0, 1].
  double probability(const std::vector<double>& x) const;

  const PlattSigmoid& sigmoid() const { return sigmoid_; }

  // The trained model (support vectors, coefficients, rho, kernel
  // parameters) and the sigmoid in model_codec.h's encoding. A read
  // classifier gives bit-identical decision values and probabilities: the
  // same libsvm prediction runs on the same numbers in the same order.
  // Precondition for write: trained(). read() gives dataLoss for data that
  // is not a two-class RBF C-SVC of this encoding.
  void write(ModelWriter& out) const;
  Status read(ModelReader& in);

 private:
  std::unique_ptr<LibsvmModel> model_;
  PlattSigmoid sigmoid_;
};

// Trains without the sigmoid (for cross-validation) and returns decision
// values of `test_rows`.
Result<std::vector<double>> svmDecisionValues(const std::vector<std::vector<double>>& x,
                                              const std::vector<bool>& is_target,
                                              const SvmParams& params,
                                              const std::vector<std::vector<double>>& test_rows);

}  // namespace attendant::recognition
