#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/perception/slammot/likelihood_field.h"
#include "backend/perception/slammot/map_io.h"
#include "backend/perception/slammot/moving_object_detector.h"
#include "backend/perception/slammot/occupancy_grid.h"
#include "backend/perception/slammot/scan_matcher.h"
#include "backend/perception/slammot/slammot.h"
#include "synthetic_room.h"
#include "tests/support/test_paths.h"

namespace attendant::perception {
namespace {

using testing::roomSegments;
using testing::simulateScan;

// A room map built from scans at known poses.
OccupancyGrid roomMap(const OccupancyGridOptions& options = {}) {
  OccupancyGrid grid(options);
  const auto segments = roomSegments();
  for (const Pose2D& p : {Pose2D{2, 2, 0}, Pose2D{5, 2.5, 1.5}, Pose2D{8.5, 4, 3.0},
                          Pose2D{3, 4, -1.2}, Pose2D{6, 1, 2.2}}) {
    for (int k = 0; k < 4; ++k) grid.integrateScan(simulateScan(segments, {}, p), p);
  }
  return grid;
}

TEST(OccupancyGridTest, LogOddsAccumulateAndClamp) {
  OccupancyGridOptions o;
  OccupancyGrid grid(o);
  grid.reset({0, 0}, 10, 10);
  grid.addLogOdds(3, 3, o.log_odds_hit);
  EXPECT_NEAR(grid.logOdds(3, 3), 0.85, 1e-6);
  EXPECT_EQ(grid.state(3, 3), CellState::kOccupied);  // p = 0.70 > 0.65
  for (int i = 0; i < 20; ++i) grid.addLogOdds(3, 3, o.log_odds_hit);
  EXPECT_NEAR(grid.logOdds(3, 3), o.log_odds_max, 1e-6);
  for (int i = 0; i < 3; ++i) grid.addLogOdds(4, 4, o.log_odds_miss);
  EXPECT_NEAR(grid.logOdds(4, 4), -1.2, 1e-6);
  EXPECT_EQ(grid.state(4, 4), CellState::kUnknown);  // p = 0.23 > 0.196
  for (int i = 0; i < 20; ++i) grid.addLogOdds(4, 4, o.log_odds_miss);
  EXPECT_NEAR(grid.logOdds(4, 4), o.log_odds_min, 1e-6);
  EXPECT_EQ(grid.state(4, 4), CellState::kFree);
  EXPECT_NEAR(grid.probability(5, 5), 0.5, 1e-12);
  EXPECT_EQ(grid.state(50, 50), CellState::kUnknown);  // outside
}

TEST(OccupancyGridTest, BresenhamVisitsAConnectedLineWithBothEnds) {
  std::vector<Eigen::Vector2i> cells;
  bresenhamLine(0, 0, 7, -3, [&](int x, int y) {
    cells.emplace_back(x, y);
    return true;
  });
  ASSERT_EQ(cells.size(), 8u);  // max(|dx|, |dy|) + 1
  EXPECT_EQ(cells.front(), Eigen::Vector2i(0, 0));
  EXPECT_EQ(cells.back(), Eigen::Vector2i(7, -3));
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const Eigen::Vector2i d = cells[i] - cells[i - 1];
    EXPECT_EQ(d.x(), 1);
    EXPECT_LE(std::abs(d.y()), 1);
    // Within half a cell of the true line y = -3/7 x.
    EXPECT_LE(std::abs(cells[i].y() + 3.0 / 7.0 * cells[i].x()), 0.5 + 1e-9);
  }
  int visited = 0;
  bresenhamLine(0, 0, 0, 9, [&](int, int) { return ++visited < 4; });
  EXPECT_EQ(visited, 4);  // stops when asked
}

TEST(OccupancyGridTest, ARayFreesTheCellsBeforeItsEndpoint) {
  OccupancyGridOptions o;
  o.resolution = 0.1;
  OccupancyGrid grid(o);
  grid.integratePoints({0.05, 0.05}, {{2.05, 0.05}});
  const Eigen::Vector2i end = grid.worldToCell({2.05, 0.05});
  EXPECT_NEAR(grid.logOdds(end.x(), end.y()), o.log_odds_hit, 1e-6);
  for (int ix = end.x() - 20; ix < end.x(); ++ix) {
    EXPECT_NEAR(grid.logOdds(ix, end.y()), o.log_odds_miss, 1e-6) << ix;
  }
  EXPECT_EQ(grid.logOdds(end.x() + 1, end.y()), 0.0f);  // beyond the wall: unknown
  EXPECT_EQ(grid.logOdds(end.x() - 5, end.y() + 1), 0.0f);
}

TEST(OccupancyGridTest, GrowingKeepsContents) {
  OccupancyGrid grid;
  grid.integratePoints({0, 0}, {{1, 0}});
  const Eigen::Vector2i before = grid.worldToCell({1, 0});
  const float value = grid.logOdds(before.x(), before.y());
  grid.ensureContains({-30, -30}, {40, 2});
  const Eigen::Vector2i after = grid.worldToCell({1, 0});
  EXPECT_EQ(grid.logOdds(after.x(), after.y()), value);
  EXPECT_GT(value, 0.0f);
}

TEST(MapIoTest, SaveLoadRoundTripIsExactForTheThreeStates) {
  const OccupancyGrid grid = roomMap();
  const std::string dir = attendant::testing::scratchDir("SlammotMapIo");
  ASSERT_TRUE(saveMap(grid, dir + "/room.yaml").isOk());
  Result<OccupancyGrid> loaded = loadMap(dir + "/room.yaml");
  ASSERT_TRUE(loaded.isOk()) << loaded.status().message();
  const OccupancyGrid& back = loaded.value();
  ASSERT_EQ(back.width(), grid.width());
  ASSERT_EQ(back.height(), grid.height());
  EXPECT_NEAR(back.origin().x(), grid.origin().x(), 1e-9);
  EXPECT_NEAR(back.origin().y(), grid.origin().y(), 1e-9);
  int counts[3] = {0, 0, 0};
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      ASSERT_EQ(back.state(ix, iy), grid.state(ix, iy)) << ix << "," << iy;
      ++counts[static_cast<int>(grid.state(ix, iy))];
    }
  }
  EXPECT_GT(counts[0], 100);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 100);
  // Saving the loaded map gives the same bytes.
  ASSERT_TRUE(saveMap(back, dir + "/again.yaml").isOk());
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(dir + "/room.pgm"), bytes(dir + "/again.pgm"));
  // The pixel convention of map_server: first row is the top of the map.
  const std::string pgm = bytes(dir + "/room.pgm");
  const std::size_t header = pgm.size() - static_cast<std::size_t>(grid.width()) * grid.height();
  const Eigen::Vector2i wall = grid.worldToCell({5.025, 0.025});  // on the lower wall
  ASSERT_EQ(grid.state(wall.x(), wall.y()), CellState::kOccupied);
  const std::size_t at =
      header + static_cast<std::size_t>(grid.height() - 1 - wall.y()) * grid.width() + wall.x();
  EXPECT_EQ(static_cast<unsigned char>(pgm[at]), 0);
  EXPECT_FALSE(loadMap(dir + "/missing.yaml").isOk());
}

TEST(ScanMatcherTest, RecoversAKnownOffsetInASyntheticRoom) {
  const OccupancyGrid grid = roomMap();
  LikelihoodField field;
  field.build(grid, 0.1, 8);
  ScanMatcher matcher;
  const auto segments = roomSegments();
  const Pose2D truth{4.0, 2.0, 0.4};
  const msg::LaserScan scan = simulateScan(segments, {}, truth);
  const auto points = scanToPoints(scan, 0.05, 30.0);
  for (const Pose2D& offset :
       {Pose2D{0.3, -0.2, 0.15}, Pose2D{-0.35, 0.3, -0.25}, Pose2D{0.1, 0.4, 0.0}}) {
    const Pose2D prior{truth.x + offset.x, truth.y + offset.y, truth.yaw + offset.yaw};
    const MatchResult r = matcher.match(field, points, prior);
    EXPECT_TRUE(r.accepted);
    EXPECT_NEAR(r.pose.x, truth.x, 0.02);
    EXPECT_NEAR(r.pose.y, truth.y, 0.02);
    EXPECT_NEAR(angleDifference(r.pose.yaw, truth.yaw), 0.0, 0.01);
    EXPECT_GT(r.score, 0.8);
  }
  // Gauss-Newton alone only converges from close by; the search is what
  // makes a 0.35 m, 0.25 rad error recoverable.
  ScanMatcherOptions gn_only;
  gn_only.use_correlative = false;
  ScanMatcher refine(gn_only);
  const MatchResult near = refine.match(field, points, {truth.x + 0.04, truth.y - 0.03, 0.41});
  EXPECT_NEAR(near.pose.x, truth.x, 0.02);
  EXPECT_NEAR(near.pose.y, truth.y, 0.02);
}

TEST(MovingObjectTest, APersonInKnownFreeSpaceIsACandidateAndStaysOutOfTheMap) {
  SlammotOptions options;
  Slammot slam(options);
  slam.startLocalisation(roomMap(options.grid), {2.0, 3.0, 0.0});
  const testing::Disc person{{3.5, 2.2}, 0.2};
  const msg::LaserScan scan = simulateScan(roomSegments(), {person}, {2.0, 3.0, 0.0});
  const SlammotResult r = slam.processScan(scan, {0, 0, 0});
  ASSERT_FALSE(r.moving.points.empty());
  for (const auto& p : r.moving.points) {
    EXPECT_NEAR((p - person.centre).norm(), person.radius, 0.06);
  }
  // Every return that hit the person is a candidate; walls are not.
  int person_returns = 0;
  const auto points = scanToPoints(scan, 0.05, 30.0);
  for (const auto& p : points) {
    if ((Pose2D{2.0, 3.0, 0.0}.transformPoint(p) - person.centre).norm() < 0.25) ++person_returns;
  }
  EXPECT_GE(static_cast<int>(r.moving.points.size()), person_returns - 1);
  EXPECT_LE(static_cast<int>(r.moving.points.size()), person_returns);

  // In mapping mode the candidate returns do not mark the map occupied.
  Slammot mapping(options);
  mapping.startMapping({2.0, 3.0, 0.0});
  for (int i = 0; i < 6; ++i) {
    mapping.processScan(simulateScan(roomSegments(), {}, {2.0, 3.0, 0.0}), {0, 0, 0});
  }
  for (int i = 0; i < 5; ++i) {
    const SlammotResult m = mapping.processScan(scan, {0, 0, 0});
    EXPECT_FALSE(m.moving.points.empty());
  }
  const Eigen::Vector2i c = mapping.map().worldToCell({3.3, 2.2});
  EXPECT_NE(mapping.map().state(c.x(), c.y()), CellState::kOccupied);
}

TEST(SlammotTest, ReturnsNearTrackedPeopleStayOutOfTheMap) {
  // A person standing in the first scan is no moving-object candidate (the
  // map knows nothing yet): only the tracker's word keeps them out.
  const testing::Disc person{{3.5, 2.2}, 0.2};
  const Pose2D pose{2.0, 3.0, 0.0};
  const msg::LaserScan scan = simulateScan(roomSegments(), {person}, pose);
  // The side of the person the laser sees.
  const Eigen::Vector2d front =
      person.centre + person.radius * (pose.position() - person.centre).normalized();
  for (const bool told : {false, true}) {
    Slammot slam;
    slam.startMapping(pose);
    std::size_t left_out = 0;
    for (int i = 0; i < 5; ++i) {
      const std::vector<Eigen::Vector2d> people =
          told ? std::vector<Eigen::Vector2d>{person.centre} : std::vector<Eigen::Vector2d>{};
      left_out += slam.processScan(scan, {0, 0, 0}, people).people_returns;
    }
    const Eigen::Vector2i c = slam.map().worldToCell(front);
    if (told) {
      EXPECT_GT(left_out, 5u);
      EXPECT_NE(slam.map().state(c.x(), c.y()), CellState::kOccupied);
    } else {
      EXPECT_EQ(left_out, 0u);
      EXPECT_EQ(slam.map().state(c.x(), c.y()), CellState::kOccupied);  // mapped as a wall
    }
  }
}

TEST(SlammotTest, MapsASyntheticRoomFromDriftingOdometry) {
  Slammot slam;
  const Pose2D start{4.0, 2.0, 0.0};
  slam.startMapping(start);
  const auto segments = roomSegments();
  Pose2D odom{0, 0, 0};
  Pose2D truth = start;
  double worst = 0.0;
  slam.processScan(simulateScan(segments, {}, truth), odom);
  for (int i = 0; i < 40; ++i) {
    // A circle of radius 1 m around (4, 3).
    const Pose2D step{0.1, 0.0, 0.1};
    truth = truth.compose(step);
    // Odometry over-reads distance by 10% and turn by 5%; over the run it drifts far.
    odom = odom.compose({0.11, 0.0, 0.105});
    const SlammotResult r = slam.processScan(simulateScan(segments, {}, truth), odom);
    worst = std::max(worst, (r.pose.position() - truth.position()).norm());
  }
  EXPECT_LT(worst, 0.05);
}

TEST(SlammotTest, OptionsComeFromTheConfigSchema) {
  const Config config;
  const SlammotOptions o = SlammotOptions::fromConfig(config);
  EXPECT_TRUE(o.validate().isOk());
  EXPECT_DOUBLE_EQ(o.grid.resolution, 0.05);
  EXPECT_DOUBLE_EQ(o.grid.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(o.grid.free_thresh, 0.196);
}

}  // namespace
}  // namespace attendant::perception
