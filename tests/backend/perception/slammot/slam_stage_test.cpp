// SLAMMOT's mapping in the pipeline, on follow_short.yaml (the robot follows
// its user 6 m along the lobby and round a turn while a pedestrian crosses):
// the map pose stays with the truth, the lobby's walls are in the map, the
// people who walked through it are not, and the map travels as foxglove.Grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "backend/apps/slam_summary.h"
#include "backend/msgs/slam_convert.h"
#include "backend/msgs/slam_topics.h"
#include "backend/perception/slammot/stage/slam_stage.h"
#include "backend/runtime/backend.h"
#include "tests/support/test_paths.h"

namespace attendant {
namespace {

struct SlamRun {
  SlamSummary summary;
  std::vector<msg::MapPose> poses;
  std::vector<std::pair<Stamp, Pose2D>> truths;            // world frame
  std::vector<std::vector<Eigen::Vector2d>> people_paths;  // world frame
  std::shared_ptr<const msg::OccupancyMap> map;
  std::size_t maps = 0;
};

void runFollowShort(double seconds, SlamRun* run) {
  BackendOptions options;
  options.scenario_path = testing::sourceDir() + "/sessions/scenarios/follow_short.yaml";
  auto backend = Backend::create(std::move(options));
  ASSERT_TRUE(backend.isOk()) << backend.status().toString();
  std::vector<Subscription> subscriptions;
  run->summary.subscribe(*backend.value(), &subscriptions);
  subscriptions.push_back(backend.value()->subscribe(
      topics::kGroundTruth, [run](const std::shared_ptr<const msg::GroundTruth>& t) {
        run->truths.push_back({t->header.stamp, toPose2D(t->robot)});
        run->people_paths.resize(std::max(run->people_paths.size(), t->people.size()));
        for (std::size_t i = 0; i < t->people.size(); ++i) {
          run->people_paths[i].push_back(t->people[i].pose.translation().head<2>());
        }
      }));
  subscriptions.push_back(backend.value()->subscribe(
      topics::kMapPose,
      [run](const std::shared_ptr<const msg::MapPose>& pose) { run->poses.push_back(*pose); }));
  subscriptions.push_back(backend.value()->subscribe(
      topics::kMap, [run](const std::shared_ptr<const msg::OccupancyMap>& map) {
        run->map = map;
        ++run->maps;
      }));
  backend.value()->runUntil(Stamp::fromSeconds(seconds));
}

std::int8_t cellAt(const msg::OccupancyMap& map, const Eigen::Vector2d& p) {
  const int ix = static_cast<int>(std::floor((p.x() - map.origin_x) / map.resolution));
  const int iy = static_cast<int>(std::floor((p.y() - map.origin_y) / map.resolution));
  if (ix < 0 || iy < 0 || ix >= static_cast<int>(map.width) || iy >= static_cast<int>(map.height)) {
    return -1;
  }
  return map.cells[static_cast<std::size_t>(iy) * map.width + static_cast<std::size_t>(ix)];
}

TEST(SlamStage, MapsTheLobbyAndStaysWithTheTruth) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");  // the user's enrollment
  SlamRun run;
  runFollowShort(14.0, &run);
  ASSERT_GT(run.poses.size(), 400u);  // 37.5 Hz
  ASSERT_NE(run.map, nullptr);
  EXPECT_GE(run.maps, 13u);
  const SlamErrors e = run.summary.errors();
  std::cout << "slam pose RMSE " << e.ate_rmse_m << " m (max " << e.ate_max_m << "), odometry RMSE "
            << e.odometry_ate_rmse_m << " m, matched " << e.matched << "/" << e.poses << ", map "
            << run.map->width << "x" << run.map->height << "\n";
  EXPECT_LT(e.ate_rmse_m, 0.04);  // half a 5 cm cell of bias, see slammot.pipeline.resolution
  EXPECT_LT(e.ate_max_m, 0.06);
  EXPECT_GT(e.matched, 40u);  // matched once it moved 0.1 m or turned 3 deg
  // map <- world: the map starts at the odometry's pose of the first scan;
  // the robot stands still then, so the nearest truth sample is its pose.
  ASSERT_FALSE(run.truths.empty());
  const Stamp start = run.poses.front().header.stamp;
  const Pose2D first_truth =
      std::min_element(run.truths.begin(), run.truths.end(), [&](const auto& a, const auto& b) {
        return std::abs((a.first - start).toSeconds()) < std::abs((b.first - start).toSeconds());
      })->second;
  const Pose2D world_to_map = run.poses.front().pose.compose(first_truth.inverse());

  // Every occupied cell is on a wall or on the desk of follow_short.yaml
  // (world frame), and there are enough of them to be the walls in view.
  const msg::OccupancyMap& map = *run.map;
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments = {
      {{0, 0}, {12, 0}},     {{12, 0}, {12, 8}},    {{12, 8}, {0, 8}},
      {{0, 8}, {0, 0}},      {{8, 6.4}, {11, 6.4}}, {{11, 6.4}, {11, 7.2}},
      {{11, 7.2}, {8, 7.2}}, {{8, 7.2}, {8, 6.4}}};  // the walls, the reception desk
  const Pose2D map_to_world = world_to_map.inverse();
  int occupied = 0;
  int on_world = 0;
  for (std::uint32_t iy = 0; iy < map.height; ++iy) {
    for (std::uint32_t ix = 0; ix < map.width; ++ix) {
      if (map.cells[iy * map.width + ix] < 65) continue;
      ++occupied;
      const Eigen::Vector2d p = map_to_world.transformPoint(
          {map.origin_x + (ix + 0.5) * map.resolution, map.origin_y + (iy + 0.5) * map.resolution});
      double nearest = 1e9;
      for (const auto& [a, b] : segments) {
        const Eigen::Vector2d ab = b - a;
        const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (a + t * ab - p).norm());
      }
      on_world += nearest <= 0.1 ? 1 : 0;
    }
  }
  std::cout << "occupied cells " << occupied << ", on a wall or the desk " << on_world << "\n";
  EXPECT_GT(occupied, 200);
  EXPECT_GT(static_cast<double>(on_world) / occupied, 0.97);

  // Where the user and the pedestrian walked is free or unknown, not wall.
  int path_samples = 0;
  int path_occupied = 0;
  for (const auto& path : run.people_paths) {
    for (std::size_t i = 0; i < path.size(); i += 5) {
      ++path_samples;
      path_occupied += cellAt(map, world_to_map.transformPoint(path[i])) >= 65 ? 1 : 0;
    }
  }
  ASSERT_GT(path_samples, 100);
  EXPECT_LT(static_cast<double>(path_occupied) / path_samples, 0.02)
      << path_occupied << "/" << path_samples;
}

TEST(SlamSummary, InterpolatesTheTruthToEachScanWhicheverArrivesFirst) {
  SlamSummary summary;
  auto pose = [](double t, double x, bool matched) {
    msg::MapPose p;
    p.header.stamp = Stamp::fromSeconds(t);
    p.pose = {x, 0.0, 0.0};
    p.odometry = {x, 0.0, 0.0};
    p.matched = matched;
    return p;
  };
  summary.onMapPose(pose(0.0, 0.0, false));  // before any truth: dropped
  summary.onTruth(Stamp::fromSeconds(0.1), {2.0, 1.0, 0.0});
  summary.onMapPose(pose(0.1, 0.0, true));
  summary.onMapPose(pose(0.15, 0.5, true));  // the truth after it comes later
  summary.onTruth(Stamp::fromSeconds(0.2), {3.0, 1.0, 0.0});
  summary.onMapPose(pose(0.2, 1.0, false));
  summary.onTruth(Stamp::fromSeconds(0.3), {4.0, 1.0, 0.0});
  const SlamErrors e = summary.errors();
  EXPECT_EQ(e.poses, 3u);
  EXPECT_EQ(e.matched, 2u);
  // The map frame is tied to the world at the first pair, (0, 0) <- (2, 1):
  // truth at 0.15 is x 2.5 (0.5 in the map), the pose says 0.5; at 0.2 the
  // truth is 1.0 in the map, the pose says 1.0.
  EXPECT_NEAR(e.ate_rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(e.odometry_ate_rmse_m, 0.0, 1e-12);
  // A pose 0.3 m off shows.
  summary.onMapPose(pose(0.3, 2.3, true));
  summary.onTruth(Stamp::fromSeconds(0.4), {5.0, 1.0, 0.0});
  EXPECT_NEAR(summary.errors().ate_max_m, 0.3, 1e-9);
}

TEST(SlamStage, MapRoundTripsThroughFoxgloveGrid) {
  perception::OccupancyGrid grid;
  grid.reset({-1.0, 2.0}, 4, 3);
  grid.setLogOdds(1, 2, 3.0f);
  grid.setLogOdds(2, 0, -2.0f);
  const msg::OccupancyMap map = perception::toOccupancyMap(grid, Stamp::fromSeconds(2.0));
  EXPECT_EQ(map.cells[2 * 4 + 1], 95);  // 1 / (1 + e^-3)
  EXPECT_EQ(map.cells[2], 12);          // 1 / (1 + e^2)
  EXPECT_EQ(map.cells[0], -1);          // never seen
  ::foxglove::Grid proto;
  msg::toProto(map, &proto);
  EXPECT_EQ(proto.column_count(), 4u);
  ASSERT_EQ(proto.fields_size(), 1);
  EXPECT_EQ(proto.fields(0).type(), ::foxglove::PackedElementField::INT8);
  const msg::OccupancyMap back = msg::fromProto(proto);
  EXPECT_EQ(back.width, 4u);
  EXPECT_EQ(back.height, 3u);
  EXPECT_DOUBLE_EQ(back.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(back.origin_y, 2.0);
  EXPECT_DOUBLE_EQ(back.resolution, map.resolution);
  EXPECT_EQ(back.cells, map.cells);
  // A grid of another layout is not misread.
  proto.set_cell_stride(2);
  EXPECT_EQ(msg::fromProto(proto).width, 0u);
}

}  // namespace
}  // namespace attendant
