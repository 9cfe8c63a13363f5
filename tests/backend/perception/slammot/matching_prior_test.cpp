// The odometry prior in scan matching (sub-cell refinement, no sliding along
// a corridor), the prior's size from the odometry increment, and the scan
// segments that make a moving-object candidate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backend/perception/slammot/likelihood_field.h"
#include "backend/perception/slammot/moving_object_detector.h"
#include "backend/perception/slammot/occupancy_grid.h"
#include "backend/perception/slammot/scan_matcher.h"
#include "backend/perception/slammot/slammot.h"
#include "synthetic_room.h"

namespace attendant::perception {
namespace {

using testing::Disc;
using testing::roomSegments;
using testing::Segment;
using testing::simulateScan;

OccupancyGrid mapOf(const std::vector<Segment>& segments, const std::vector<Pose2D>& poses) {
  OccupancyGrid grid;
  for (const Pose2D& p : poses) {
    for (int k = 0; k < 4; ++k) grid.integrateScan(simulateScan(segments, {}, p), p);
  }
  return grid;
}

OccupancyGrid roomMap() {
  return mapOf(roomSegments(), {Pose2D{2, 2, 0}, Pose2D{5, 2.5, 1.5}, Pose2D{8.5, 4, 3.0},
                                Pose2D{3, 4, -1.2}, Pose2D{6, 1, 2.2}});
}

TEST(ScanMatcherPriorTest, RefinementGoesBelowTheCellSize) {
  LikelihoodField field;
  field.build(roomMap(), 0.1, 8);
  const Pose2D truth{4.0, 2.0, 0.4};
  const auto points = scanToPoints(simulateScan(roomSegments(), {}, truth), 0.05, 30.0);
  ScanMatcher matcher;
  for (const Pose2D& offset : {Pose2D{0.022, -0.017, 0.006}, Pose2D{-0.04, 0.012, -0.01}}) {
    const Pose2D prior{truth.x + offset.x, truth.y + offset.y, truth.yaw + offset.yaw};
    const MatchResult r = matcher.match(field, points, prior, {0.05, 0.02});
    EXPECT_TRUE(r.accepted);
    // The grid search alone is quantised to 5 cm and 0.005 rad.
    EXPECT_NEAR(r.pose.x, truth.x, 0.006);
    EXPECT_NEAR(r.pose.y, truth.y, 0.006);
    EXPECT_NEAR(angleDifference(r.pose.yaw, truth.yaw), 0.0, 0.002);
  }
}

TEST(ScanMatcherPriorTest, AlongACorridorThePoseStaysWithTheOdometry) {
  // Two walls 2 m apart and 80 m long: with a 20 m range nothing in the scan
  // fixes the position along them, so the prior must.
  const std::vector<Segment> corridor = {{{-40, 0.025}, {40, 0.025}}, {{-40, 2.025}, {40, 2.025}}};
  std::vector<Pose2D> along;  // mapped end to end, so the walls have no gaps
  for (double x = -30; x <= 30; x += 0.5) along.push_back({x, 1.0, 0.0});
  LikelihoodField field;
  field.build(mapOf(corridor, along), 0.1, 8);
  const Pose2D truth{0.0, 1.0, 0.0};
  const auto points = scanToPoints(simulateScan(corridor, {}, truth), 0.05, 30.0);
  ScanMatcher matcher;
  const Pose2D prior{0.2, 1.08, 0.03};
  const MatchResult r = matcher.match(field, points, prior, {0.1, 0.05});
  EXPECT_TRUE(r.accepted);
  EXPECT_NEAR(r.pose.y, truth.y, 0.01);  // across: the walls
  EXPECT_NEAR(angleDifference(r.pose.yaw, truth.yaw), 0.0, 0.003);
  EXPECT_NEAR(r.pose.x, prior.x, 0.02);  // along: the odometry
}

TEST(OdometryNoiseModelTest, SigmasGrowWithTheStepAboveAFloor) {
  const OdometryNoiseModel model;  // 10 %, 5 %, floors 0.01 m, 0.005 rad
  const PriorSigma still = model.of({0, 0, 0});
  EXPECT_DOUBLE_EQ(still.xy, model.min_xy);
  EXPECT_DOUBLE_EQ(still.yaw, model.min_yaw);
  const PriorSigma step = model.of({0.6, 0.8, -0.4});
  EXPECT_NEAR(step.xy, std::hypot(0.01, 0.1), 1e-12);
  EXPECT_NEAR(step.yaw, std::hypot(0.005, 0.02), 1e-12);
  // The search window follows the prior, within the configured maximum.
  const ScanMatcher matcher;
  EXPECT_NEAR(matcher.window(step, 0.05).linear, 3.0 * step.xy, 1e-12);
  EXPECT_NEAR(matcher.window({1.0, 1.0}, 0.05).angular, matcher.options().angular_window, 1e-12);
}

TEST(OccupancyGridNoHitTest, AFreeOnlyReturnFreesItsRayButLeavesItsEndpoint) {
  OccupancyGridOptions o;
  o.resolution = 0.1;
  OccupancyGrid grid(o);
  grid.integratePoints({0.05, 0.05}, {}, {{2.05, 0.05}});
  const Eigen::Vector2i end = grid.worldToCell({2.05, 0.05});
  EXPECT_EQ(grid.logOdds(end.x(), end.y()), 0.0f);
  EXPECT_NEAR(grid.logOdds(end.x() - 1, end.y()), o.log_odds_miss, 1e-6);
}

TEST(MovingObjectSegmentsTest, OnlySmallWhollyUnexplainedSegmentsAreCandidates) {
  OccupancyGrid map = roomMap();
  // The map has lost 1 m of the far wall (x = 10.025), as grazing beams do to
  // walls seen along a corridor.
  for (double y = 2.5; y <= 3.5; y += 0.025) {
    for (double x = 9.6; x <= 10.4; x += 0.025) {
      const Eigen::Vector2i c = map.worldToCell({x, y});
      map.setLogOdds(c.x(), c.y(), static_cast<float>(map.options().log_odds_min));
    }
  }
  const Pose2D pose{2.0, 3.0, 0.0};
  // A person and a 2 m board, both in known free space.
  const Disc person{{3.5, 2.2}, 0.2};
  std::vector<Segment> segments = roomSegments();
  segments.push_back({{4.025, 3.3}, {4.025, 5.3}});
  std::vector<int> beams;
  const auto points = scanToPoints(simulateScan(segments, {person}, pose), 0.05, 30.0, &beams);
  const MovingObjectCandidates c = MovingObjectDetector().detect(map, points, beams, pose);
  int on_person = 0;
  for (const auto& p : c.points) {
    EXPECT_LT(p.x(), 9.0) << "a return of the partly lost wall";
    EXPECT_FALSE(p.x() > 3.9 && p.x() < 4.2) << "a return of the board";
    if ((p - person.centre).norm() < person.radius + 0.06) ++on_person;
  }
  EXPECT_GE(on_person, 5);
  EXPECT_EQ(on_person, static_cast<int>(c.points.size()));
}

}  // namespace
}  // namespace attendant::perception
