// Percentiles of per-call times for benchmarks: Google Benchmark reports
// means over iterations, while latency targets are about the tail (p99).
// CallTimes times each call with the steady clock (about 20-40 ns of
// overhead per call) and reports nearest-rank p50 / p99 / max as counters.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace attendant::bench {

// Nearest rank: the smallest value with at least a share q of the values at
// or below it (q = 0.5: the median, q = 1: the maximum). 0 for no values.
inline double nearestRankPercentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

// Not thread-safe: one per benchmark run.
class CallTimes {
 public:
  // `unit_name`: the counters' suffix, "us" or "ms".
  explicit CallTimes(const std::string& unit_name = "us")
      : unit_(unit_name), scale_(unit_name == "ms" ? 1e3 : 1e6) {}

  template <typename F>
  void time(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    const auto end = std::chrono::steady_clock::now();
    values_.push_back(std::chrono::duration<double>(end - start).count() * scale_);
  }

  // p50_<unit>, p99_<unit>, max_<unit> on `state`.
  void report(benchmark::State& state) const {
    state.counters["p50_" + unit_] = nearestRankPercentile(values_, 0.50);
    state.counters["p99_" + unit_] = nearestRankPercentile(values_, 0.99);
    state.counters["max_" + unit_] = nearestRankPercentile(values_, 1.0);
  }

 private:
  std::string unit_;
  double scale_;
  std::vector<double> values_;
};

}  // namespace attendant::bench
