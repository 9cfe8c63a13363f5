#include "backend/perception/slammot/trajectory_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backend/core/rng.h"
#include "backend/perception/slammot/odometry_noise.h"

namespace attendant::perception {
namespace {

// A loop of 40 poses: forward 0.2 m and a 9 deg turn per step.
std::vector<Pose2D> loop() {
  std::vector<Pose2D> poses{{1.0, -2.0, 0.3}};
  for (int i = 1; i < 40; ++i) poses.push_back(poses.back().compose({0.2, 0.0, degToRad(9.0)}));
  return poses;
}

TEST(TrajectoryErrorTest, IdenticalTrajectoriesHaveNoError) {
  const std::vector<Pose2D> truth = loop();
  const TrajectoryErrors e = compareTrajectories(truth, truth);
  EXPECT_EQ(e.poses, truth.size());
  EXPECT_NEAR(e.ate_rmse, 0.0, 1e-9);
  EXPECT_NEAR(e.ate_max, 0.0, 1e-9);
  EXPECT_NEAR(e.ate_unaligned_rmse, 0.0, 1e-12);
  EXPECT_NEAR(e.rpe_trans_rmse, 0.0, 1e-12);
  EXPECT_NEAR(e.rpe_rot_rmse, 0.0, 1e-12);
}

TEST(TrajectoryErrorTest, AlignmentRemovesARigidMotionOfTheWholeTrajectory) {
  const std::vector<Pose2D> truth = loop();
  const Pose2D moved_frame{3.0, -1.0, 0.7};
  std::vector<Pose2D> estimate;
  for (const Pose2D& p : truth) estimate.push_back(moved_frame.compose(p));
  const TrajectoryErrors e = compareTrajectories(estimate, truth);
  EXPECT_NEAR(e.ate_rmse, 0.0, 1e-9);
  EXPECT_GT(e.ate_unaligned_rmse, 1.0);
  // Increments do not depend on the frame.
  EXPECT_NEAR(e.rpe_trans_rmse, 0.0, 1e-9);
  EXPECT_NEAR(e.rpe_rot_rmse, 0.0, 1e-9);
  EXPECT_NEAR(absoluteTrajectoryError(estimate, truth, true), 0.0, 1e-9);
  EXPECT_NEAR(absoluteTrajectoryError(estimate, truth, false), e.ate_unaligned_rmse, 1e-12);
}

TEST(TrajectoryErrorTest, OffsetsAndStepErrorsHaveTheirSize) {
  const std::vector<Pose2D> truth = loop();
  // One pose off by 0.3 m along x: the unaligned RMSE is 0.3 / sqrt(n); the
  // two steps around it are each 0.3 m wrong.
  std::vector<Pose2D> estimate = truth;
  estimate[10].x += 0.3;
  const TrajectoryErrors e = compareTrajectories(estimate, truth);
  const double n = static_cast<double>(truth.size());
  EXPECT_NEAR(e.ate_unaligned_rmse, 0.3 / std::sqrt(n), 1e-12);
  EXPECT_NEAR(e.rpe_trans_rmse, std::sqrt(2.0 * 0.09 / (n - 1.0)), 1e-12);
  EXPECT_NEAR(e.rpe_rot_rmse, 0.0, 1e-12);
  EXPECT_GT(e.ate_max, 0.25);
  EXPECT_LE(e.ate_max, 0.3);

  // Every step turned 1 deg too far: 1 deg of RPE per step.
  std::vector<Pose2D> turning{truth.front()};
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2D step = truth[i - 1].inverse().compose(truth[i]);
    step.yaw += degToRad(1.0);
    turning.push_back(turning.back().compose(step));
  }
  EXPECT_NEAR(compareTrajectories(turning, truth).rpe_rot_rmse, degToRad(1.0), 1e-9);
}

TEST(TrajectoryErrorTest, ComparesTheCommonPrefixAndCopesWithEmptyInput) {
  const std::vector<Pose2D> truth = loop();
  const std::vector<Pose2D> prefix(truth.begin(), truth.begin() + 5);
  EXPECT_EQ(compareTrajectories(prefix, truth).poses, 5u);
  const TrajectoryErrors empty = compareTrajectories({}, truth);
  EXPECT_EQ(empty.poses, 0u);
  EXPECT_EQ(empty.ate_rmse, 0.0);
  EXPECT_EQ(compareTrajectories({truth.front()}, truth).rpe_trans_rmse, 0.0);
}

TEST(OdometryNoiseTest, ZeroNoiseReproducesTheTruthAndTheSeedFixesTheDraws) {
  const std::vector<Pose2D> truth = loop();
  Rng quiet(3);
  const TrajectoryErrors none = compareTrajectories(noisyOdometry(truth, 0.0, 0.0, quiet), truth);
  EXPECT_NEAR(none.ate_unaligned_rmse, 0.0, 1e-9);

  Rng a(11);
  Rng b(11);
  Rng c(12);
  const std::vector<Pose2D> noisy_a = noisyOdometry(truth, 0.05, 0.03, a);
  const std::vector<Pose2D> noisy_b = noisyOdometry(truth, 0.05, 0.03, b);
  const std::vector<Pose2D> noisy_c = noisyOdometry(truth, 0.05, 0.03, c);
  ASSERT_EQ(noisy_a.size(), truth.size());
  EXPECT_EQ(noisy_a.front().x, truth.front().x);
  EXPECT_EQ(noisy_a.back().x, noisy_b.back().x);
  EXPECT_NE(noisy_a.back().x, noisy_c.back().x);
  // Per-step errors of the size asked for: sigma 5% of 0.2 m on x and y
  // (RMS of the planar error 0.01 * sqrt(2)), 3% of 9 deg on yaw.
  const TrajectoryErrors e = compareTrajectories(noisy_a, truth);
  EXPECT_GT(e.rpe_trans_rmse, 0.005);
  EXPECT_LT(e.rpe_trans_rmse, 0.03);
  EXPECT_GT(e.rpe_rot_rmse, degToRad(0.1));
  EXPECT_LT(e.rpe_rot_rmse, degToRad(0.6));
}

}  // namespace
}  // namespace attendant::perception
