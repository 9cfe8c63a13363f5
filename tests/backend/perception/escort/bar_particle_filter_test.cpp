#include "backend/perception/escort/bar_particle_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/backend/perception/escort/escort_sim_scene.h"
#include "tests/support/test_paths.h"

namespace attendant::perception {
namespace {

using testing::EscortSimScene;

WheelchairModel loadModel() {
  Result<WheelchairModel> model =
      WheelchairModel::load(testing::sourceDir() + "/resources/models/wheelchair_grip_bar.yaml");
  EXPECT_TRUE(model.isOk()) << model.status().message();
  return std::move(model).value();
}

struct TrackRun {
  BarEstimate estimate;
  bool ever_converged = false;
};

// Filters `frames` fresh simulator frames of a chair at `chair` from a prior
// that is off by (dx, dy, dyaw).
TrackRun track(EscortSimScene& scene, const Pose2D& chair, const Pose2D& prior_offset, int frames,
               std::uint64_t seed) {
  BarParticleFilter filter({}, loadModel(), Rng(seed));
  const Pose2D truth = EscortSimScene::barOf(chair);
  filter.reset({truth.x + prior_offset.x, truth.y + prior_offset.y, truth.yaw + prior_offset.yaw},
               0.05, 0.08);
  const RgbdGeometry geometry = scene.geometry();
  TrackRun run;
  for (int i = 0; i < frames; ++i) {
    testing::EscortFrame frame = scene.render(chair, testing::seated());
    run.estimate = filter.update(frame.images, geometry);
    run.ever_converged = run.ever_converged || run.estimate.converged;
  }
  return run;
}

TEST(WheelchairModelTest, LoadsTheBarModelAndItsDistanceField) {
  const WheelchairModel model = loadModel();
  EXPECT_EQ(model.edges().size(), 5u);
  // On the bar's surface, at its axis (inside: radius away) and far away.
  EXPECT_NEAR(model.distance(0.0f, 0.0f, 0.936f), 0.0f, 0.008f);
  EXPECT_NEAR(model.exactDistance({0.0f, 0.1f, 0.92f}), 0.016f, 1e-5f);
  EXPECT_FLOAT_EQ(model.distance(2.0f, 0.0f, 0.9f), model.truncation());
  EXPECT_FALSE(WheelchairModel::load("/nonexistent/model.yaml").isOk());
}

TEST(BarParticleFilterTest, TrueBarPoseIsMoreLikelyThanOffsetPoses) {
  EscortSimScene scene(11);
  const Pose2D chair = EscortSimScene::nominalChair();
  const Pose2D truth = EscortSimScene::barOf(chair);
  BarParticleFilter filter({}, loadModel(), Rng(3));
  filter.reset(truth, 0.0, 0.0);
  const RgbdGeometry geometry = scene.geometry();
  testing::EscortFrame frame = scene.render(chair, testing::seated());
  const BarEstimate e = filter.update(frame.images, geometry);
  EXPECT_GT(e.points, 50);
  EXPECT_GT(e.lines, 0);
  ASSERT_EQ(filter.lines().size(), static_cast<std::size_t>(e.lines));
  const double at_truth = filter.likelihood(truth, geometry);
  EXPECT_GT(at_truth, filter.likelihood({truth.x + 0.05, truth.y, truth.yaw}, geometry));
  EXPECT_GT(at_truth, filter.likelihood({truth.x, truth.y + 0.05, truth.yaw}, geometry));
  EXPECT_GT(at_truth, filter.likelihood({truth.x, truth.y, truth.yaw + 0.1}, geometry));
}

// Point-to-segment distance in pixels.
double distanceToSegment(const Eigen::Vector2d& p, const cv::Vec4i& l) {
  const Eigen::Vector2d a(l[0], l[1]), b(l[2], l[3]);
  const double t = std::clamp((p - a).dot(b - a) / std::max(1e-9, (b - a).squaredNorm()), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

// lines() are in pixels of the whole image (not of the filter's region of
// interest): one of them runs along the grip bar's top edge where the
// camera sees it, end to end inside the image.
TEST(BarParticleFilterTest, StraightEdgesAreInFullImagePixelsOnTheBar) {
  EscortSimScene scene(11);
  const Pose2D chair = EscortSimScene::nominalChair();
  const Pose2D truth = EscortSimScene::barOf(chair);
  const WheelchairModel model = loadModel();
  BarParticleFilter filter({}, model, Rng(3));
  filter.reset(truth, 0.0, 0.0);
  const RgbdGeometry geometry = scene.geometry();
  testing::EscortFrame frame = scene.render(chair, testing::seated());
  filter.update(frame.images, geometry);
  ASSERT_FALSE(filter.lines().empty());
  const int width = frame.images.rgb.cols, height = frame.images.rgb.rows;
  for (const cv::Vec4i& l : filter.lines()) {
    for (int k : {0, 2}) {
      EXPECT_GE(l[k], 0);
      EXPECT_LT(l[k], width);
      EXPECT_GE(l[k + 1], 0);
      EXPECT_LT(l[k + 1], height);
    }
  }
  // The bar's top edge (the model's highest), at the true pose, in the image.
  const ModelEdge& top = *std::max_element(model.edges().begin(), model.edges().end(),
                                           [](const ModelEdge& a, const ModelEdge& b) {
                                             return a.from.z() + a.to.z() < b.from.z() + b.to.z();
                                           });
  const Eigen::Vector3d middle = (0.5f * (top.from + top.to)).cast<double>();
  const Eigen::Vector3f base = (truth.toIsometry() * middle).cast<float>();
  Eigen::Vector2f pixel;
  ASSERT_TRUE(geometry.project(base, &pixel));
  double nearest = 1e9;
  for (const cv::Vec4i& l : filter.lines()) {
    nearest = std::min(nearest, distanceToSegment(pixel.cast<double>(), l));
  }
  std::printf("%zu straight edges; the nearest %.1f px from the bar's top edge at (%.0f, %.0f)\n",
              filter.lines().size(), nearest, pixel.x(), pixel.y());
  EXPECT_LT(nearest, 6.0);
}

struct PoseCase {
  double dx, dy, dyaw_deg;  // chair offset from the nominal pose
};

class BarConvergenceTest : public ::testing::TestWithParam<PoseCase> {};

TEST_P(BarConvergenceTest, ConvergesWithin3cmAnd3deg) {
  const PoseCase c = GetParam();
  EscortSimScene scene(21);
  const Pose2D nominal = EscortSimScene::nominalChair();
  const Pose2D chair{nominal.x + c.dx, nominal.y + c.dy, degToRad(c.dyaw_deg)};
  const Pose2D truth = EscortSimScene::barOf(chair);
  const TrackRun run = track(scene, chair, {0.06, -0.05, degToRad(6.0)}, 15, 7);
  const BarEstimate& e = run.estimate;
  std::printf("bar error %.4f m %.3f deg spread %.4f m %.3f deg\n",
              std::hypot(e.pose.x - truth.x, e.pose.y - truth.y),
              radToDeg(std::abs(normalizeAngle(e.pose.yaw - truth.yaw))), e.spread_xy,
              radToDeg(e.spread_yaw));
  EXPECT_TRUE(e.converged) << "spread " << e.spread_xy << " m, " << e.spread_yaw << " rad, best "
                           << e.best_likelihood;
  EXPECT_LT(std::hypot(e.pose.x - truth.x, e.pose.y - truth.y), 0.03)
      << "estimate " << e.pose.x << " " << e.pose.y << " truth " << truth.x << " " << truth.y;
  EXPECT_LT(std::abs(normalizeAngle(e.pose.yaw - truth.yaw)), degToRad(3.0))
      << "yaw " << e.pose.yaw << " truth " << truth.yaw;
}

INSTANTIATE_TEST_SUITE_P(KnownPoses, BarConvergenceTest,
                         ::testing::Values(PoseCase{0.0, 0.0, 0.0}, PoseCase{0.08, 0.05, 8.0},
                                           PoseCase{-0.05, -0.06, -10.0},
                                           PoseCase{0.15, 0.0, 4.0}));

TEST(BarParticleFilterTest, DeterministicWithTheSameSeed) {
  EscortSimScene scene_a(5), scene_b(5);
  const Pose2D chair = EscortSimScene::nominalChair();
  const TrackRun a = track(scene_a, chair, {0.05, 0.05, 0.1}, 3, 99);
  const TrackRun b = track(scene_b, chair, {0.05, 0.05, 0.1}, 3, 99);
  EXPECT_EQ(a.estimate.pose.x, b.estimate.pose.x);
  EXPECT_EQ(a.estimate.pose.y, b.estimate.pose.y);
  EXPECT_EQ(a.estimate.pose.yaw, b.estimate.pose.yaw);
}

TEST(BarParticleFilterTest, DoesNotConvergeWithoutAWheelchair) {
  EscortSimScene scene(8);
  BarParticleFilter filter({}, loadModel(), Rng(4));
  filter.reset(EscortSimScene::barOf(EscortSimScene::nominalChair()), 0.05, 0.08);
  const RgbdGeometry geometry = scene.geometry();
  // An empty floor: the chair is far away out of view.
  BarEstimate e;
  for (int i = 0; i < 8; ++i) {
    testing::EscortFrame frame = scene.render({20.0, 20.0, 0.0}, std::nullopt);
    e = filter.update(frame.images, geometry);
  }
  EXPECT_FALSE(e.converged);
}

}  // namespace
}  // namespace attendant::perception
