// Min-max feature normalisation to [-1, 1] (thesis eq. 2.11):
//   x' = 2 (x - x_min) / (x_max - x_min) - 1
// with x_min, x_max per feature taken from the training data and stored, so
// query features are mapped with the training limits (values outside the
// training range map outside [-1, 1], as libsvm's svm-scale does).
#pragma once

#include <vector>

#include "backend/core/status.h"

namespace attendant::recognition {

class ModelReader;
class ModelWriter;

// Plain value type; const methods are thread-safe.
class MinMaxScaler {
 public:
  // Rows of equal, non-zero length. invalidArgument otherwise.
  Status fit(const std::vector<std::vector<double>>& rows);
  // Precondition: fitted, x.size() == dimension(). A feature that was
  // constant in training maps to 0.
  std::vector<double> transform(const std::vector<double>& x) const;

  bool fitted() const { return !minimum_.empty(); }
  std::size_t dimension() const { return minimum_.size(); }
  const std::vector<double>& minimum() const { return minimum_; }
  const std::vector<double>& maximum() const { return maximum_; }

  // The stored limits (model_codec.h), exactly: a read scaler transforms
  // bit for bit as the written one. read() gives dataLoss for data that is
  // not a scaler (lengths differ, a limit not finite, max < min).
  void write(ModelWriter& out) const;
  Status read(ModelReader& in);

 private:
  std::vector<double> minimum_;
  std::vector<double> maximum_;
};

}  // namespace attendant::recognition
