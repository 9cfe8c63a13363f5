// The localisation target on real data (Intel Research Lab, CARMEN
// log from the Radish repository): localisation in a map built from the
// corrected poses, from odometry with 10% translation and 3% rotation noise.
#include <gtest/gtest.h>

#include <cstdio>

#include "backend/core/rng.h"
#include "backend/perception/slammot/slammot.h"
#include "carmen_log.h"
#include "tests/support/test_paths.h"

namespace attendant::perception {
namespace {

TEST(CarmenLocalisationTest, IntelWithNoisyOdometryStaysWithin15cm) {
  ATTENDANT_REQUIRE_DATA(path, "laser/carmen/intel-corrected.log.gz");
  const auto scans = testing::readCarmenLog(path);
  ASSERT_GT(scans.size(), 500u);
  SlammotOptions options;
  options.detect_moving = false;
  OccupancyGrid map(options.grid);
  std::vector<Pose2D> truth;
  for (const auto& s : scans) {
    map.integrateScan(testing::toLaserScan(s), s.pose);
    truth.push_back(s.pose);
  }
  Rng rng(20260314);
  const std::vector<Pose2D> odometry = noisyOdometry(truth, 0.10, 0.03, rng);
  // Sanity: the injected noise alone drifts far beyond the target.
  const double odometry_ate = absoluteTrajectoryError(odometry, truth, false);
  EXPECT_GT(odometry_ate, 0.5);

  Slammot slam(options);
  slam.startLocalisation(map, truth.front());
  std::vector<Pose2D> estimate;
  int rejected = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const SlammotResult r = slam.processScan(testing::toLaserScan(scans[i]), odometry[i]);
    if (i > 0 && !r.match.accepted) ++rejected;
    estimate.push_back(r.pose);
  }
  const double ate = absoluteTrajectoryError(estimate, truth, false);
  const double ate_aligned = absoluteTrajectoryError(estimate, truth, true);
  std::printf(
      "intel localisation: %zu scans, odometry ATE %.3f m, localisation ATE %.4f m "
      "(aligned %.4f m), %d rejected matches\n",
      scans.size(), odometry_ate, ate, ate_aligned, rejected);
  EXPECT_LE(ate, 0.15);
}

}  // namespace
}  // namespace attendant::perception
