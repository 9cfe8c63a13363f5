#include "backend/recognition/body/min_max_scaler.h"

#include <algorithm>

#include "backend/recognition/body/model_codec.h"

namespace attendant::recognition {

Status MinMaxScaler::fit(const std::vector<std::vector<double>>& rows) {
  if (rows.empty() || rows.front().empty()) {
    return invalidArgument("min-max scaling needs at least one non-empty feature vector");
  }
  const std::size_t n = rows.front().size();
  std::vector<double> lo(rows.front());
  std::vector<double> hi(rows.front());
  for (const std::vector<double>& r : rows) {
    if (r.size() != n) return invalidArgument("feature vectors of different lengths");
    for (std::size_t i = 0; i < n; ++i) {
      lo[i] = std::min(lo[i], r[i]);
      hi[i] = std::max(hi[i], r[i]);
    }
  }
  minimum_ = std::move(lo);
  maximum_ = std::move(hi);
  return Status::ok();
}

std::vector<double> MinMaxScaler::transform(const std::vector<double>& x) const {
  std::vector<double> out(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size() && i < minimum_.size(); ++i) {
    const double range = maximum_[i] - minimum_[i];
    out[i] = range > 0.0 ? 2.0 * (x[i] - minimum_[i]) / range - 1.0 : 0.0;
  }
  return out;
}

void MinMaxScaler::write(ModelWriter& out) const {
  out.doubles(minimum_);
  out.doubles(maximum_);
}

Status MinMaxScaler::read(ModelReader& in) {
  constexpr std::size_t kMaxFeatures = 4096;
  std::vector<double> lo;
  std::vector<double> hi;
  if (!in.doubles(&lo, kMaxFeatures) || !in.doubles(&hi, kMaxFeatures) || lo.empty() ||
      lo.size() != hi.size()) {
    return dataLoss("stored min-max limits are corrupt");
  }
  for (std::size_t i = 0; i < lo.size(); ++i) {
    if (hi[i] < lo[i]) return dataLoss("stored min-max limits are corrupt (max < min)");
  }
  minimum_ = std::move(lo);
  maximum_ = std::move(hi);
  return Status::ok();
}

}  // namespace attendant::recognition
