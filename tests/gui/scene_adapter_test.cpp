// Backend messages -> 3D scene data: the thinned depth cloud, laser points,
// people colouring and trails.
#include "gui/scene_adapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace attendant::gui {
namespace {

msg::RawImage flatDepth(int width, int height, std::uint16_t mm) {
  msg::RawImage image;
  image.width = width;
  image.height = height;
  image.encoding = "16UC1";
  image.step = 2 * width;
  image.data.resize(static_cast<std::size_t>(image.step) * height);
  for (int i = 0; i < width * height; ++i) std::memcpy(image.data.data() + 2 * i, &mm, 2);
  return image;
}

TEST(SceneAdapterTest, DepthCloudIsThinnedToTheLimitAndPlacedByTheMount) {
  const msg::RawImage depth = flatDepth(640, 480, 2000);  // a wall 2 m ahead
  DepthCloudOptions options;
  // A level camera 1 m up at the base centre.
  options.base_from_optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  options.base_from_optical.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  options.max_points = 20000;
  const widgets::SceneCloud cloud = depthCloud(depth, nullptr, options);
  EXPECT_LE(cloud.size(), 20000u);
  // Stride 4 on 640 x 480: 160 x 120 samples.
  EXPECT_EQ(depthStride(640, 480, 20000), 4);
  EXPECT_EQ(cloud.size(), 160u * 120u);
  ASSERT_EQ(cloud.rgb.size(), cloud.xyz.size());
  double min_y = 1e9, max_y = -1e9, min_z = 1e9, max_z = -1e9;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_NEAR(cloud.xyz[3 * i], 2.0, 1e-4);  // forward = optical z
    min_y = std::min<double>(min_y, cloud.xyz[3 * i + 1]);
    max_y = std::max<double>(max_y, cloud.xyz[3 * i + 1]);
    min_z = std::min<double>(min_z, cloud.xyz[3 * i + 2]);
    max_z = std::max<double>(max_z, cloud.xyz[3 * i + 2]);
  }
  // Kinect v1 (fx 525): half width 320 px -> 1.22 m at 2 m; half height 0.91 m.
  EXPECT_NEAR(max_y, 319.5 / 525.0 * 2.0, 0.01);
  EXPECT_NEAR(min_y, -316.5 / 525.0 * 2.0, 0.02);
  EXPECT_NEAR(max_z, 1.0 + 239.5 / 525.0 * 2.0, 0.01);
  EXPECT_LT(min_z, 1.0 - 0.85);

  DepthCloudOptions small = options;
  small.max_points = 1000;
  EXPECT_LE(depthCloud(depth, nullptr, small).size(), 1000u);
}

TEST(SceneAdapterTest, DepthCloudDropsMissingAndOutOfRangeDepthAndUsesRegisteredColour) {
  msg::RawImage depth = flatDepth(4, 2, 0);
  const std::uint16_t values[8] = {0, 1500, 100, 9000, 1200, 1200, 0, 1200};
  std::memcpy(depth.data.data(), values, sizeof(values));
  msg::RawImage color;
  color.width = 4;
  color.height = 2;
  color.encoding = "rgb8";
  color.step = 12;
  color.data.assign(24, 0);
  color.data[3] = 200;  // pixel (1, 0) red
  const widgets::SceneCloud cloud = depthCloud(depth, &color, DepthCloudOptions{});
  // Valid: 1500 at (1,0) and the three 1200s; 0, 100 (too near) and 9000 (too far) dropped.
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_EQ(cloud.rgb[0], 200);
  EXPECT_EQ(cloud.rgb[1], 0);
  EXPECT_TRUE(depthCloud(depth, nullptr, DepthCloudOptions{}).size() == 4u);
  msg::RawImage wrong = depth;
  wrong.encoding = "32FC1";
  EXPECT_EQ(depthCloud(wrong, nullptr, DepthCloudOptions{}).size(), 0u);
}

TEST(SceneAdapterTest, LaserPointsSkipBeamsWithoutReturnAndUseTheSensorPose) {
  msg::LaserScan scan;
  scan.start_angle = -0.5 * M_PI;
  scan.end_angle = 0.5 * M_PI;
  scan.ranges = {1.0, 0.0, 2.0, std::nan(""), 50.0};
  scan.sensor_pose = Eigen::Isometry3d::Identity();
  scan.sensor_pose.translation() = Eigen::Vector3d(0.2, 0.0, 0.3);
  const std::vector<float> xyz = laserPoints(scan);
  ASSERT_EQ(xyz.size(), 6u);       // beams 0 and 2
  EXPECT_NEAR(xyz[0], 0.2, 1e-6);  // -90 deg: to the right
  EXPECT_NEAR(xyz[1], -1.0, 1e-6);
  EXPECT_NEAR(xyz[2], 0.3, 1e-6);
  EXPECT_NEAR(xyz[3], 2.2, 1e-6);  // 0 deg: ahead
  EXPECT_NEAR(xyz[4], 0.0, 1e-6);
}

TEST(SceneAdapterTest, PeopleAreColouredByUserAndKeepTrails) {
  PeopleTrails trails(10.0, 3.0);
  msg::PeopleTracks tracks;
  tracks.user_track_id = 7;
  tracks.people.resize(2);
  tracks.people[0].id = 7;
  tracks.people[1].id = 8;
  std::vector<widgets::ScenePerson> people;
  for (int i = 0; i < 5; ++i) {
    tracks.header.stamp = Stamp::fromSeconds(i * 1.0);
    tracks.people[0].x = i * 0.5;
    people = trails.update(tracks);
  }
  ASSERT_EQ(people.size(), 2u);
  EXPECT_TRUE(people[0].is_user);
  EXPECT_EQ(people[0].color, kUserColor);
  EXPECT_FALSE(people[1].is_user);
  EXPECT_EQ(people[1].color, kOtherPersonColor);
  // Others dark, with a light outline; the user needs none.
  EXPECT_LT(kOtherPersonColor.value(), 100);
  EXPECT_EQ(people[1].outline, kOtherPersonOutline);
  EXPECT_GT(kOtherPersonOutline.value(), 2 * kOtherPersonColor.value());
  EXPECT_FALSE(people[0].outline.isValid());
  ASSERT_EQ(people[0].trail.size(), 5);
  EXPECT_DOUBLE_EQ(people[0].trail.front().x(), 0.0);
  EXPECT_DOUBLE_EQ(people[0].trail.back().x(), 2.0);
  // Old points leave the trail after trail_seconds.
  tracks.header.stamp = Stamp::fromSeconds(12.5);
  people = trails.update(tracks);
  EXPECT_EQ(people[0].trail.size(), 3);  // stamps 3, 4 and 12.5
}

TEST(SceneAdapterTest, MapFromOdomIsPoseTimesInverseOdometry) {
  msg::MapPose pose;
  pose.pose = {2.0, 1.0, 0.5 * M_PI};        // base in the map
  pose.odometry = {1.0, -1.0, 0.25 * M_PI};  // base in odom at the same scan
  const Pose2D map_from_odom = mapFromOdom(pose);
  // map <- odom applied to the base's odom pose gives its map pose.
  const Pose2D base_in_map = map_from_odom.compose(pose.odometry);
  EXPECT_NEAR(base_in_map.x, 2.0, 1e-9);
  EXPECT_NEAR(base_in_map.y, 1.0, 1e-9);
  EXPECT_NEAR(base_in_map.yaw, 0.5 * M_PI, 1e-9);
  EXPECT_NEAR(map_from_odom.yaw, 0.25 * M_PI, 1e-9);

  // The scene (odom) <- map places the base's map position where odometry has it,
  // and a point 1 m ahead of the base in the map 1 m ahead of it in odom.
  const widgets::ScenePose scene = sceneFromMap(pose);
  const Pose2D odom_from_map{scene.x, scene.y, scene.yaw};
  const Eigen::Vector2d base = odom_from_map.transformPoint({2.0, 1.0});
  EXPECT_NEAR(base.x(), 1.0, 1e-9);
  EXPECT_NEAR(base.y(), -1.0, 1e-9);
  // 1 m ahead of the base in the map is +y there (yaw 90 deg); in odom the base
  // heads 45 deg.
  const Eigen::Vector2d ahead = odom_from_map.transformPoint({2.0, 2.0});
  EXPECT_NEAR(ahead.x(), 1.0 + std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(ahead.y(), -1.0 + std::sqrt(0.5), 1e-9);
}

TEST(SceneAdapterTest, MapFromOdomIsIdentityWhileTheMapMatchesTheOdometry) {
  msg::MapPose pose;
  pose.pose = {3.0, -2.0, 1.0};
  pose.odometry = pose.pose;
  const widgets::ScenePose scene = sceneFromMap(pose);
  EXPECT_NEAR(scene.x, 0.0, 1e-9);
  EXPECT_NEAR(scene.y, 0.0, 1e-9);
  EXPECT_NEAR(scene.yaw, 0.0, 1e-9);
}

TEST(SceneAdapterTest, OccupancyGridKeepsTheCellsAndRejectsInconsistentSizes) {
  msg::OccupancyMap map;
  map.width = 3;
  map.height = 2;
  map.resolution = 0.1;
  map.origin_x = -1.0;
  map.origin_y = 2.0;
  map.cells = {-1, 0, 100, 50, 0, -1};
  const widgets::SceneOccupancyGrid grid = occupancyGrid(map);
  ASSERT_FALSE(grid.empty());
  EXPECT_EQ(grid.width, 3u);
  EXPECT_EQ(grid.height, 2u);
  EXPECT_DOUBLE_EQ(grid.resolution, 0.1);
  EXPECT_DOUBLE_EQ(grid.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(grid.origin_y, 2.0);
  EXPECT_EQ(grid.cells, map.cells);
  map.cells.pop_back();
  EXPECT_TRUE(occupancyGrid(map).empty());
  map.cells.push_back(0);
  map.resolution = 0.0;
  EXPECT_TRUE(occupancyGrid(map).empty());
}

TEST(SceneAdapterTest, BarParticlesKeepTheirHeadingsForPoseArrows) {
  msg::ParticleSet set;
  set.filter = "wheelchair_bar";
  set.has_yaw = true;
  set.particles.resize(2);
  set.particles[0].position = {0.4, 0.1, 0.95};
  set.particles[0].yaw = 0.3;
  set.particles[1].yaw = -0.2;
  widgets::SceneParticles points = particlePoints(set);
  ASSERT_EQ(points.yaw.size(), 2u);
  EXPECT_FLOAT_EQ(points.yaw[0], 0.3f);
  EXPECT_FLOAT_EQ(points.yaw[1], -0.2f);
  set.filter = "face";
  set.has_yaw = false;
  points = particlePoints(set);
  EXPECT_TRUE(points.yaw.empty());
  EXPECT_EQ(points.xyz.size(), 6u);
}

}  // namespace
}  // namespace attendant::gui
