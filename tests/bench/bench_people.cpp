// Laser people path on real data (leg_tracker's demo bag, Leigh et al. ICRA
// 2015, BSD-3-Clause): leg detection in one scan, a tracking step with ten
// people, and the whole per-scan path (clusters, features, forest, pairing,
// tracking), alone and with SLAMMOT's mapping on the same scan (the path the
// pipeline runs). Target for the whole path: p99 <= 2 ms per scan.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/io/importers/ros1_bag_reader.h"
#include "backend/perception/people/laser_people_tracker.h"
#include "backend/perception/slammot/slammot.h"
#include "backend/runtime/bus.h"
#include "backend/runtime/command_queue.h"
#include "backend/sim/simulator.h"
#include "tests/bench/bench_percentiles.h"

namespace attendant {
namespace {

using perception::LaserPeopleOptions;
using perception::LaserPeopleTracker;

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// The demo bag's 1265 scans, read once; empty when the data is absent.
const std::vector<msg::LaserScan>& demoScans() {
  static const std::vector<msg::LaserScan> scans = [] {
    std::vector<msg::LaserScan> out;
    const char* dir = std::getenv("ATTENDANT_DATA_DIR");
    const std::string path = std::string(dir ? dir : "../shared/data") +
                             "/laser/leg_tracker/demo_stationary_simple_environment.bag";
    auto bag = io::Ros1BagReader::open(path);
    if (!bag.isOk()) return out;
    auto read = bag->readLaserScans("/scan");
    if (!read.isOk()) return out;
    for (const io::Ros1LaserScan& s : read.value()) out.push_back(s.scan);
    return out;
  }();
  return scans;
}

LaserPeopleOptions defaultOptions() {
  const Config config;
  return LaserPeopleOptions::fromConfig(config);
}

void BM_LegDetection(benchmark::State& state) {
  const auto& scans = demoScans();
  auto detector = perception::LegDetector::create(defaultOptions().detector);
  if (scans.empty() || !detector.isOk()) {
    state.SkipWithError("demo bag not found (set ATTENDANT_DATA_DIR) or no leg model");
    return;
  }
  // The scan with the most clusters: the expensive case.
  std::vector<perception::LegDetection> legs;
  std::size_t busiest = 0;
  std::size_t most = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    detector->detect(scans[i], &legs);
    if (detector->clusters().size() > most) {
      most = detector->clusters().size();
      busiest = i;
    }
  }
  for (auto _ : state) {
    detector->detect(scans[busiest], &legs);
    benchmark::DoNotOptimize(legs.data());
  }
  state.counters["clusters"] = static_cast<double>(most);
  state.counters["beams"] = static_cast<double>(scans[busiest].ranges.size());
}
BENCHMARK(BM_LegDetection)->Unit(benchmark::kMicrosecond);

void BM_PeopleTracking10(benchmark::State& state) {
  constexpr int kPeople = 10;
  constexpr int kSteps = 2000;
  // Ten people walking circles 1.5 m apart, 10 Hz, 5 cm detection noise.
  Rng rng(17);
  std::vector<std::vector<Eigen::Vector2d>> steps(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    for (int p = 0; p < kPeople; ++p) {
      const double phase = 0.1 * k * 0.8 / 1.0 + p;
      const Eigen::Vector2d centre(1.5 * (p % 5), 1.5 * (p / 5));
      steps[k].push_back(centre + 0.5 * Eigen::Vector2d(std::cos(phase), std::sin(phase)) +
                         Eigen::Vector2d(rng.normal(0, 0.05), rng.normal(0, 0.05)));
    }
  }
  perception::PeopleTracker tracker(defaultOptions().tracker);
  std::int64_t k = 0;
  for (auto _ : state) {
    tracker.update(Stamp::fromSeconds(0.1 * static_cast<double>(k)), steps[k % kSteps]);
    ++k;
  }
  state.counters["tracks"] = static_cast<double>(tracker.tracks().size());
}
BENCHMARK(BM_PeopleTracking10)->Unit(benchmark::kMicrosecond);

void BM_LaserPathPerScan(benchmark::State& state) {
  const auto& scans = demoScans();
  auto path = LaserPeopleTracker::create(defaultOptions());
  if (scans.empty() || !path.isOk()) {
    state.SkipWithError("demo bag not found (set ATTENDANT_DATA_DIR) or no leg model");
    return;
  }
  std::vector<double> ms;
  std::vector<double> cpu_ms;
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == scans.size()) {
      state.PauseTiming();
      path->reset();  // the bag starts over: stamps go back
      i = 0;
      state.ResumeTiming();
    }
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = threadCpuMs();
    benchmark::DoNotOptimize(path->process(scans[i++], Pose2D()).tracks.size());
    cpu_ms.push_back(threadCpuMs() - cpu_start);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  auto p = [](const std::vector<double>& v, double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  // Wall time suffers from other load on a shared machine; thread CPU time does not.
  state.counters["p50_ms"] = p(ms, 0.5);
  state.counters["p99_ms"] = p(ms, 0.99);
  state.counters["p50_cpu_ms"] = p(cpu_ms, 0.5);
  state.counters["p99_cpu_ms"] = p(cpu_ms, 0.99);
  state.counters["max_cpu_ms"] = cpu_ms.back();
}
BENCHMARK(BM_LaserPathPerScan)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

// Leg detection and tracking per scan with ten people in view: the
// simulator's laser (361 beams, 37.5 Hz) in tests/bench/scenarios/
// ten_people.yaml, five people crossing the view and five walking towards
// and away, legs occluding each other; 30 s of scans after the first 2 s.
void BM_LegsAndTrackingTenPeople(benchmark::State& state) {
  static const std::vector<msg::LaserScan> scans = [] {
    std::vector<msg::LaserScan> out;
    auto simulator = sim::Simulator::fromScenarioFile(
        ATTENDANT_SOURCE_DIR "/tests/bench/scenarios/ten_people.yaml", std::nullopt, Config());
    if (!simulator.isOk()) return out;
    Bus bus;
    CommandQueue commands;
    if (!simulator.value()->connect(bus, commands).isOk()) return out;
    auto subscription =
        bus.subscribe(topics::kLaserScan, [&](const std::shared_ptr<const msg::LaserScan>& scan) {
          if (scan->header.stamp.toSeconds() >= 2.0) out.push_back(*scan);
        });
    while (simulator.value()->step(bus) &&
           (out.empty() || out.back().header.stamp.toSeconds() < 32.0)) {
    }
    return out;
  }();
  auto path = LaserPeopleTracker::create(defaultOptions());
  if (scans.empty() || !path.isOk()) {
    state.SkipWithError("ten_people.yaml did not load or no leg model");
    return;
  }
  std::vector<double> cpu_ms;
  double confirmed = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == scans.size()) {
      state.PauseTiming();
      path->reset();
      i = 0;
      state.ResumeTiming();
    }
    const double cpu_start = threadCpuMs();
    const auto people = path->process(scans[i++], Pose2D());
    cpu_ms.push_back(threadCpuMs() - cpu_start);
    for (const auto& track : people.tracks) confirmed += track.confirmed ? 1.0 : 0.0;
  }
  state.counters["p50_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 0.5);
  state.counters["p99_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 0.99);
  state.counters["confirmed_tracks_mean"] =
      cpu_ms.empty() ? 0.0 : confirmed / static_cast<double>(cpu_ms.size());
}
BENCHMARK(BM_LegsAndTrackingTenPeople)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

// The pipeline's laser path: the people path, then SLAMMOT matching the scan
// against the map and integrating it, every scan (the pipeline matches only
// after 0.1 m or 3 deg of motion, so this is the moving robot's worst case),
// at the pipeline's 2.5 cm cells. The bag's robot stands still: the map is the
// one room, as a following robot's local map is.
void BM_LaserPathWithSlamPerScan(benchmark::State& state) {
  const auto& scans = demoScans();
  auto path = LaserPeopleTracker::create(defaultOptions());
  if (scans.empty() || !path.isOk()) {
    state.SkipWithError("demo bag not found (set ATTENDANT_DATA_DIR) or no leg model");
    return;
  }
  const Config config;
  perception::SlammotOptions slam_options = perception::SlammotOptions::fromConfig(config);
  slam_options.grid.resolution = config.getDouble("slammot.pipeline.resolution");
  perception::Slammot slam(slam_options);
  slam.startMapping();
  std::vector<double> cpu_ms;
  std::size_t i = 0;
  std::size_t accepted = 0;
  for (auto _ : state) {
    if (i == scans.size()) {
      state.PauseTiming();
      path->reset();
      slam = perception::Slammot(slam_options);
      slam.startMapping();
      i = 0;
      state.ResumeTiming();
    }
    const double cpu_start = threadCpuMs();
    const auto people = path->process(scans[i], Pose2D());
    std::vector<Eigen::Vector2d> tracked;
    for (const auto& track : people.tracks) {
      if (track.confirmed) tracked.push_back(track.position());
    }
    accepted += slam.processScan(scans[i++], Pose2D(), tracked).match.accepted ? 1 : 0;
    cpu_ms.push_back(threadCpuMs() - cpu_start);
  }
  state.counters["p50_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 0.5);
  state.counters["p99_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 0.99);
  state.counters["max_cpu_ms"] = bench::nearestRankPercentile(cpu_ms, 1.0);
  state.counters["accepted_frac"] =
      cpu_ms.empty() ? 0.0 : static_cast<double>(accepted) / static_cast<double>(cpu_ms.size());
}
BENCHMARK(BM_LaserPathWithSlamPerScan)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

}  // namespace
}  // namespace attendant
