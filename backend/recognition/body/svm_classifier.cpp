#include "backend/recognition/body/svm_classifier.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>

#include "backend/recognition/body/model_codec.h"

namespace attendant::recognition {
namespace {

void quiet(const char*) {}

// Rows as libsvm's sparse nodes (index 1.., terminated by index -1); the
// model keeps pointers into `nodes`, so it must outlive the model.
struct Problem {
  std::vector<svm_node> nodes;
  std::vector<svm_node*> rows;
  std::vector<double> labels;
  svm_problem problem{};
};

void fillProblem(const std::vector<std::vector<double>>& x, const std::vector<bool>& is_target,
                 const std::vector<std::size_t>& indices, Problem* p) {
  const std::size_t dim = x.front().size();
  p->nodes.resize(indices.size() * (dim + 1));
  p->rows.resize(indices.size());
  p->labels.resize(indices.size());
  for (std::size_t r = 0; r < indices.size(); ++r) {
    svm_node* row = &p->nodes[r * (dim + 1)];
    for (std::size_t i = 0; i < dim; ++i) {
      row[i].index = static_cast<int>(i) + 1;
      row[i].value = x[indices[r]][i];
    }
    row[dim].index = -1;
    row[dim].value = 0.0;
    p->rows[r] = row;
    p->labels[r] = is_target[indices[r]] ? 1.0 : -1.0;
  }
  p->problem.l = static_cast<int>(indices.size());
  p->problem.y = p->labels.data();
  p->problem.x = p->rows.data();
}

svm_parameter makeParameter(const SvmParams& params, int target_label[1], double weight[1]) {
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = params.gamma;
  param.C = params.c;
  param.cache_size = 64;  // MB
  param.eps = 1e-3;
  param.shrinking = 1;
  param.probability = 0;
  target_label[0] = 1;
  weight[0] = params.target_weight;
  param.nr_weight = 1;
  param.weight_label = target_label;
  param.weight = weight;
  return param;
}

}  // namespace

// The arrays of a model read from a blob; `model` points into them (libsvm
// predicts from any svm_model whose fields are filled, however allocated).
struct LoadedSvm {
  std::vector<svm_node> nodes;
  std::vector<svm_node*> sv;
  std::vector<double> coef;
  double* coef_rows[1] = {nullptr};
  double rho[1] = {0.0};
  int label[2] = {1, -1};
  int n_sv[2] = {0, 0};
  svm_model model{};
};

struct LibsvmModel {
  Problem problem;
  svm_model* model = nullptr;  // from svm_train, or &loaded->model
  std::unique_ptr<LoadedSvm> loaded;
  double sign = 1.0;  // libsvm's decision value is for its first label
  std::size_t dim = 0;
  ~LibsvmModel() {
    if (model != nullptr && !loaded) svm_free_and_destroy_model(&model);
  }

  Status train(const std::vector<std::vector<double>>& x, const std::vector<bool>& is_target,
               const std::vector<std::size_t>& indices, const SvmParams& params) {
    svm_set_print_string_function(&quiet);
    fillProblem(x, is_target, indices, &problem);
    int target_label[1];
    double weight[1];
    const svm_parameter param = makeParameter(params, target_label, weight);
    if (const char* error = svm_check_parameter(&problem.problem, &param)) {
      return invalidArgument(std::string("libsvm rejected the parameters: ") + error);
    }
    model = svm_train(&problem.problem, &param);
    int labels[2] = {1, -1};
    svm_get_labels(model, labels);
    sign = labels[0] == 1 ? 1.0 : -1.0;
    dim = x.front().size();
    return Status::ok();
  }

  double decision(const std::vector<double>& x) const {
    std::vector<svm_node> row(dim + 1);
    for (std::size_t i = 0; i < dim; ++i) {
      row[i].index = static_cast<int>(i) + 1;
      row[i].value = i < x.size() ? x[i] : 0.0;
    }
    row[dim].index = -1;
    double value = 0.0;
    svm_predict_values(model, row.data(), &value);
    return sign * value;
  }
};

namespace {

Status checkTrainingSet(const std::vector<std::vector<double>>& x,
                        const std::vector<bool>& is_target) {
  if (x.empty() || x.size() != is_target.size() || x.front().empty()) {
    return invalidArgument("SVM training needs one label per non-empty feature vector");
  }
  for (const auto& r : x) {
    if (r.size() != x.front().size()) return invalidArgument("feature vectors differ in length");
  }
  const auto n_target = std::count(is_target.begin(), is_target.end(), true);
  if (n_target == 0 || n_target == static_cast<long>(is_target.size())) {
    return invalidArgument("SVM training needs samples of the target and of other people");
  }
  return Status::ok();
}

}  // namespace

SvmClassifier::SvmClassifier() = default;
SvmClassifier::~SvmClassifier() = default;
SvmClassifier::SvmClassifier(SvmClassifier&&) noexcept = default;
SvmClassifier& SvmClassifier::operator=(SvmClassifier&&) noexcept = default;

bool SvmClassifier::trained() const { return model_ != nullptr; }

Status SvmClassifier::train(const std::vector<std::vector<double>>& x,
                            const std::vector<bool>& is_target, const SvmParams& params, Rng& rng,
                            const std::vector<int>* fold_of) {
  if (Status s = checkTrainingSet(x, is_target); !s.isOk()) return s;
  if (fold_of != nullptr && fold_of->size() != x.size()) {
    return invalidArgument("fold assignment needs one entry per training row");
  }
  std::vector<std::size_t> all(x.size());
  std::iota(all.begin(), all.end(), 0);
  auto model = std::make_unique<LibsvmModel>();
  if (Status s = model->train(x, is_target, all, params); !s.isOk()) return s;

  // Held-out decision values for the sigmoid: every sample is scored by a
  // model that did not see it.
  std::vector<double> values(x.size(), 0.0);
  const int folds = std::min<int>(params.probability_folds, static_cast<int>(x.size()));
  if (folds < 2) {
    for (std::size_t i = 0; i < x.size(); ++i) values[i] = model->decision(x[i]);
  } else {
    std::vector<int> fold(x.size());
    if (fold_of != nullptr) {
      for (std::size_t i = 0; i < x.size(); ++i) fold[i] = std::abs((*fold_of)[i]) % folds;
    } else {
      std::vector<std::size_t> order(all);
      std::shuffle(order.begin(), order.end(), rng.engine());
      for (std::size_t k = 0; k < order.size(); ++k) fold[order[k]] = static_cast<int>(k % folds);
    }
    for (int f = 0; f < folds; ++f) {
      std::vector<std::size_t> train_idx;
      std::vector<std::size_t> test_idx;
      for (std::size_t i = 0; i < x.size(); ++i) (fold[i] == f ? test_idx : train_idx).push_back(i);
      if (test_idx.empty()) continue;
      std::vector<bool> fold_labels;
      for (std::size_t i : train_idx) fold_labels.push_back(is_target[i]);
      const bool both = std::count(fold_labels.begin(), fold_labels.end(), true) > 0 &&
                        std::count(fold_labels.begin(), fold_labels.end(), false) > 0;
      if (!both) {
        for (std::size_t i : test_idx) values[i] = model->decision(x[i]);
        continue;
      }
      LibsvmModel fold;
      if (Status s = fold.train(x, is_target, train_idx, params); !s.isOk()) return s;
      for (std::size_t i : test_idx) values[i] = fold.decision(x[i]);
    }
  }
  sigmoid_ = fitPlattSigmoid(values, is_target);
  if (!(sigmoid_.a < 0.0)) {
    // Held-out values that do not rank the target higher (a model that
    // does not generalise across blocks) would give a decreasing sigmoid and
    // invert every score; the in-sample values at least keep the order.
    for (std::size_t i = 0; i < x.size(); ++i) values[i] = model->decision(x[i]);
    sigmoid_ = fitPlattSigmoid(values, is_target);
    if (!(sigmoid_.a < 0.0)) sigmoid_ = PlattSigmoid{};
  }
  model_ = std::move(model);
  return Status::ok();
}

namespace {

constexpr std::uint32_t kSvmEncoding = 1;
constexpr std::size_t kMaxFeatures = 4096;
constexpr std::int32_t kMaxSupportVectors = 1 << 20;

}  // namespace

void SvmClassifier::write(ModelWriter& out) const {
  const svm_model& m = *model_->model;
  out.u32(kSvmEncoding);
  out.f64(m.param.gamma);
  out.f64(model_->sign);
  out.u64(model_->dim);
  out.f64(m.rho[0]);
  out.i32(m.label[0]);
  out.i32(m.label[1]);
  out.i32(m.nSV[0]);
  out.i32(m.nSV[1]);
  out.i32(m.l);
  for (int i = 0; i < m.l; ++i) {
    out.f64(m.sv_coef[0][i]);
    std::vector<double> values;
    for (const svm_node* n = m.SV[i]; n->index != -1; ++n) {
      // Dense rows: node k has index k + 1 (fillProblem, decision()).
      values.push_back(n->value);
    }
    out.doubles(values);
  }
  out.f64(sigmoid_.a);
  out.f64(sigmoid_.b);
}

Status SvmClassifier::read(ModelReader& in) {
  const auto corrupt = [](const std::string& what) {
    return dataLoss("stored SVM is corrupt (" + what + ")");
  };
  std::uint32_t encoding = 0;
  if (!in.u32(&encoding) || encoding != kSvmEncoding) return corrupt("encoding");
  auto model = std::make_unique<LibsvmModel>();
  auto loaded = std::make_unique<LoadedSvm>();
  double gamma = 0.0;
  std::uint64_t dim = 0;
  std::int32_t l = 0;
  if (!in.finite(&gamma) || !in.finite(&model->sign) || !in.u64(&dim) ||
      !in.finite(&loaded->rho[0]) || !in.i32(&loaded->label[0]) || !in.i32(&loaded->label[1]) ||
      !in.i32(&loaded->n_sv[0]) || !in.i32(&loaded->n_sv[1]) || !in.i32(&l)) {
    return corrupt("header");
  }
  const bool labels_ok = (loaded->label[0] == 1 && loaded->label[1] == -1) ||
                         (loaded->label[0] == -1 && loaded->label[1] == 1);
  if (!(gamma > 0.0) || (model->sign != 1.0 && model->sign != -1.0) || dim == 0 ||
      dim > kMaxFeatures || !labels_ok || l <= 0 || l > kMaxSupportVectors || loaded->n_sv[0] < 0 ||
      loaded->n_sv[1] < 0 || loaded->n_sv[0] + loaded->n_sv[1] != l) {
    return corrupt("header values");
  }
  model->dim = static_cast<std::size_t>(dim);
  loaded->coef.resize(static_cast<std::size_t>(l));
  loaded->nodes.resize(static_cast<std::size_t>(l) * (model->dim + 1));
  for (std::int32_t i = 0; i < l; ++i) {
    std::vector<double> values;
    if (!in.finite(&loaded->coef[i]) || !in.doubles(&values, kMaxFeatures) ||
        values.size() != model->dim) {
      return corrupt("support vector " + std::to_string(i));
    }
    svm_node* row = &loaded->nodes[static_cast<std::size_t>(i) * (model->dim + 1)];
    for (std::size_t k = 0; k < model->dim; ++k) {
      row[k].index = static_cast<int>(k) + 1;
      row[k].value = values[k];
    }
    row[model->dim].index = -1;
    row[model->dim].value = 0.0;
  }
  PlattSigmoid sigmoid;
  if (!in.finite(&sigmoid.a) || !in.finite(&sigmoid.b)) return corrupt("sigmoid");
  for (std::int32_t i = 0; i < l; ++i) {
    loaded->sv.push_back(&loaded->nodes[static_cast<std::size_t>(i) * (model->dim + 1)]);
  }
  loaded->coef_rows[0] = loaded->coef.data();
  svm_model& m = loaded->model;
  int target_label[1];
  double weight[1];
  m.param = makeParameter(SvmParams{1.0, gamma, 1.0, 0}, target_label, weight);
  // The weight arrays are only read by training; none is kept.
  m.param.nr_weight = 0;
  m.param.weight_label = nullptr;
  m.param.weight = nullptr;
  m.nr_class = 2;
  m.l = l;
  m.SV = loaded->sv.data();
  m.sv_coef = loaded->coef_rows;
  m.rho = loaded->rho;
  m.label = loaded->label;
  m.nSV = loaded->n_sv;
  m.free_sv = 0;
  model->loaded = std::move(loaded);
  model->model = &model->loaded->model;
  model_ = std::move(model);
  sigmoid_ = sigmoid;
  return Status::ok();
}

double SvmClassifier::decisionValue(const std::vector<double>& x) const {
  return model_ ? model_->decision(x) : 0.0;
}

double SvmClassifier::probability(const std::vector<double>& x) const {
  return sigmoid_.probability(decisionValue(x));
}

Result<std::vector<double>> svmDecisionValues(const std::vector<std::vector<double>>& x,
                                              const std::vector<bool>& is_target,
                                              const SvmParams& params,
                                              const std::vector<std::vector<double>>& test_rows) {
  if (Status s = checkTrainingSet(x, is_target); !s.isOk()) return s;
  std::vector<std::size_t> all(x.size());
  std::iota(all.begin(), all.end(), 0);
  LibsvmModel model;
  if (Status s = model.train(x, is_target, all, params); !s.isOk()) return s;
  std::vector<double> out;
  out.reserve(test_rows.size());
  for (const auto& r : test_rows) out.push_back(model.decision(r));
  return out;
}

}  // namespace attendant::recognition
