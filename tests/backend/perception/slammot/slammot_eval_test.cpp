// Evaluation on the three CARMEN buildings (Radish: Intel Research Lab,
// Freiburg 101, UT Austin ACES). The -corrected logs carry corrected poses in
// both the FLASER pose and odometry fields (and the ODOM lines), so raw
// odometry is simulated: the corrected increments with 10% translation and 3%
// rotation noise. Prints ATE (m) and the time per scan. LABELS evaluation.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "backend/core/rng.h"
#include "backend/perception/slammot/slammot.h"
#include "carmen_log.h"
#include "tests/support/test_paths.h"

namespace attendant::perception {
namespace {

struct RunStats {
  double ate = 0.0;
  double ate_aligned = 0.0;
  double ms_per_scan = 0.0;
  int rejected = 0;
};

RunStats runOnce(const std::vector<testing::CarmenScan>& scans, const std::vector<Pose2D>& odometry,
                 const std::vector<Pose2D>& truth, const OccupancyGrid* map,
                 const SlammotOptions& options) {
  Slammot slam(options);
  if (map) {
    slam.startLocalisation(*map, truth.front());
  } else {
    slam.startMapping(truth.front());
  }
  std::vector<Pose2D> estimate;
  RunStats out;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const SlammotResult r = slam.processScan(testing::toLaserScan(scans[i]), odometry[i]);
    if (i > 0 && !r.match.accepted) ++out.rejected;
    estimate.push_back(r.pose);
  }
  const auto t1 = std::chrono::steady_clock::now();
  out.ms_per_scan = std::chrono::duration<double, std::milli>(t1 - t0).count() /
                    static_cast<double>(scans.size());
  out.ate = absoluteTrajectoryError(estimate, truth, false);
  out.ate_aligned = absoluteTrajectoryError(estimate, truth, true);
  return out;
}

void print(const char* building, const char* what, const RunStats& r) {
  std::printf("%-14s %-34s ATE %.4f m  aligned %.4f m  %.2f ms/scan  rejected %d\n", building, what,
              r.ate, r.ate_aligned, r.ms_per_scan, r.rejected);
}

class CarmenEvaluation : public ::testing::TestWithParam<std::string> {};

TEST_P(CarmenEvaluation, SlamAndLocalisation) {
  const std::string name = GetParam();
  ATTENDANT_REQUIRE_DATA(path, "laser/carmen/" + name + "-corrected.log.gz");
  const auto scans = testing::readCarmenLog(path);
  ASSERT_GT(scans.size(), 100u);
  std::vector<Pose2D> truth, logged;
  for (const auto& s : scans) {
    truth.push_back(s.pose);
    logged.push_back(s.odometry);
  }
  Rng rng(20260314);
  const std::vector<Pose2D> noisy = noisyOdometry(truth, 0.10, 0.03, rng);
  RunStats odo;
  odo.ate = absoluteTrajectoryError(noisy, truth, false);
  odo.ate_aligned = absoluteTrajectoryError(noisy, truth, true);
  std::printf("%-14s %zu scans\n", name.c_str(), scans.size());
  print(name.c_str(), "noisy odometry alone", odo);

  SlammotOptions options;
  options.detect_moving = false;
  const RunStats slam_noisy = runOnce(scans, noisy, truth, nullptr, options);
  print(name.c_str(), "SLAM, noisy odometry", slam_noisy);
  const RunStats slam_logged = runOnce(scans, logged, truth, nullptr, options);
  print(name.c_str(), "SLAM, logged (corrected) odometry", slam_logged);

  OccupancyGrid map(options.grid);
  for (const auto& s : scans) map.integrateScan(testing::toLaserScan(s), s.pose);
  const RunStats loc = runOnce(scans, noisy, truth, &map, options);
  print(name.c_str(), "localisation, noisy odometry", loc);

  SlammotOptions loc_corr = options;
  loc_corr.matcher.use_gauss_newton = false;
  print(name.c_str(), "localisation, correlative only",
        runOnce(scans, noisy, truth, &map, loc_corr));
  SlammotOptions gn_only = options;
  gn_only.matcher.use_correlative = false;
  print(name.c_str(), "SLAM noisy, Gauss-Newton only",
        runOnce(scans, noisy, truth, nullptr, gn_only));
  SlammotOptions correlative_only = options;
  correlative_only.matcher.use_gauss_newton = false;
  print(name.c_str(), "SLAM noisy, correlative only",
        runOnce(scans, noisy, truth, nullptr, correlative_only));
  SlammotOptions moving = options;
  moving.detect_moving = true;
  const RunStats slam_moving = runOnce(scans, noisy, truth, nullptr, moving);
  print(name.c_str(), "SLAM noisy, moving objects left out", slam_moving);

  EXPECT_LT(slam_noisy.ate_aligned, odo.ate_aligned);
  EXPECT_LT(slam_moving.ate_aligned, odo.ate_aligned);
  EXPECT_LT(loc.ate, odo.ate);
}

INSTANTIATE_TEST_SUITE_P(Buildings, CarmenEvaluation,
                         ::testing::Values("intel", "freiburg-101", "aces"));

}  // namespace
}  // namespace attendant::perception
