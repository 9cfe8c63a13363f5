// Where the search for a lost user drives to: through the door she was
// walking into, from the obstacles the laser saw stay put.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "backend/control/following/follow_controller.h"
#include "backend/control/following/recent_obstacles.h"

namespace attendant::control {
namespace {

constexpr double kClearance = 0.35;  // m
constexpr double kSpan = 0.5;        // m
constexpr double kTolerance = 0.6;   // m

// Points every 5 cm along the segment.
void addWall(std::vector<Eigen::Vector2d>* points, Eigen::Vector2d a, Eigen::Vector2d b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
  for (int i = 0; i <= n; ++i) points->push_back(a + (b - a) * (static_cast<double>(i) / n));
}

// A wall along y = 0 from x = -4 to 4 with a 1.8 m door at x 0.5..2.3
// (middle 1.4), the room below it.
std::vector<Eigen::Vector2d> wallWithDoor() {
  std::vector<Eigen::Vector2d> points;
  addWall(&points, {-4.0, 0.0}, {0.5, 0.0});
  addWall(&points, {2.3, 0.0}, {4.0, 0.0});
  return points;
}

// The user came along y = 1.2 towards -x and turned down to the door,
// lost 0.6 m short of the wall, a little left of the door's middle and
// heading slightly away from it (as a lagging track does).
FollowController userLostShortOfTheDoor() {
  FollowController controller;
  for (int i = 0; i <= 20; ++i) controller.addUserPosition({3.5 - 0.1 * i, 1.2});
  for (int i = 1; i <= 6; ++i) controller.addUserPosition({1.5 - 0.02 * i, 1.2 - 0.1 * i});
  return controller;
}

TEST(SearchGoal, GoesOnThroughTheDoorTheUserWasWalkingInto) {
  FollowController controller = userLostShortOfTheDoor();
  ASSERT_NEAR(controller.lastTrailPoint().y(), 0.6, 1e-9);
  const auto door =
      controller.extendTrailThroughOpening(wallWithDoor(), 1.5, kSpan, kClearance, kTolerance);
  ASSERT_TRUE(door.has_value());
  EXPECT_NEAR(door->middle.x(), 1.4, 0.06);
  EXPECT_NEAR(door->middle.y(), 0.0, 1e-9);
  EXPECT_NEAR(door->through.x(), 0.0, 1e-9);
  EXPECT_NEAR(door->through.y(), -1.0, 1e-9);
  // The goal lies goal_tolerance through the door's middle, so the drive,
  // which ends that far short of it, ends in the doorway.
  EXPECT_NEAR(controller.lastTrailPoint().x(), door->middle.x(), 1e-9);
  EXPECT_NEAR(controller.lastTrailPoint().y(), -kTolerance, 1e-9);
}

TEST(SearchGoal, StaysAtTheLastPositionWithoutADoorAhead) {
  // Already through the door: nothing narrows ahead.
  FollowController through;
  for (int i = 0; i <= 12; ++i) through.addUserPosition({1.4, 0.6 - 0.1 * i});
  EXPECT_FALSE(
      through.extendTrailThroughOpening(wallWithDoor(), 1.5, kSpan, kClearance, kTolerance));
  EXPECT_NEAR(through.lastTrailPoint().y(), -0.6, 1e-9);
  // A corridor 2.4 m wide is no door, nor is open space.
  std::vector<Eigen::Vector2d> corridor;
  addWall(&corridor, {-1.2, -5.0}, {-1.2, 5.0});
  addWall(&corridor, {1.2, -5.0}, {1.2, 5.0});
  FollowController along;
  for (int i = 0; i <= 10; ++i) along.addUserPosition({0.0, 0.1 * i});
  EXPECT_FALSE(along.extendTrailThroughOpening(corridor, 1.5, kSpan, kClearance, kTolerance));
  EXPECT_FALSE(along.extendTrailThroughOpening({}, 1.5, kSpan, kClearance, kTolerance));
  EXPECT_NEAR(along.lastTrailPoint().y(), 1.0, 1e-9);
  // The door farther ahead than the lookahead.
  FollowController far = userLostShortOfTheDoor();
  EXPECT_FALSE(far.extendTrailThroughOpening(wallWithDoor(), 0.4, kSpan, kClearance, kTolerance));
}

TEST(SearchGoal, NoExtensionWhenTheWayToTheDoorIsBlocked) {
  std::vector<Eigen::Vector2d> points = wallWithDoor();
  addWall(&points, {0.9, 0.3}, {1.9, 0.3});  // a bench across the way, in front of the door
  FollowController controller = userLostShortOfTheDoor();
  EXPECT_FALSE(controller.extendTrailThroughOpening(points, 1.5, kSpan, kClearance, kTolerance));
  EXPECT_NEAR(controller.lastTrailPoint().y(), 0.6, 1e-9);
}

// The heading at the trail's end also uses the trail the robot has driven
// past: following, little of the trail is left ahead of the robot.
TEST(SearchGoal, HeadingUsesTheTrailBehindTheRobot) {
  FollowController controller;
  for (int i = 0; i <= 30; ++i) controller.addUserPosition({0.1 * i, 0.0});
  Pose2D robot;
  robot.x = 2.6;  // only 0.4 m of trail is left ahead of it
  controller.track(robot, 0.2, 0.0, nullptr, 0.05);
  const auto heading = controller.trailHeading(kSpan);
  ASSERT_TRUE(heading.has_value());
  EXPECT_NEAR(heading->x(), 1.0, 1e-9);
  controller.clearTrail();
  controller.addUserPosition({5.0, 5.0});
  EXPECT_FALSE(controller.trailHeading(kSpan).has_value());
}

msg::LaserScan scanOf(const std::vector<Eigen::Vector2d>& points) {
  // One beam per point, straight at it, from a sensor at the origin.
  msg::LaserScan scan;
  scan.start_angle = -0.5 * kPi;
  scan.end_angle = 0.5 * kPi;
  scan.ranges.assign(361, 0.0);
  for (const Eigen::Vector2d& p : points) {
    const int i =
        static_cast<int>(std::lround((std::atan2(p.y(), p.x()) + 0.5 * kPi) / (kPi / 360)));
    scan.ranges[static_cast<std::size_t>(i)] = p.norm();
  }
  return scan;
}

TEST(RecentObstacles, KeepsWhatStaysPutForgetsPassersAndOldReturns) {
  RecentObstaclesOptions options;
  options.min_persistence = 1.0;
  options.memory = 5.0;
  RecentObstacles obstacles(options);
  // A jamb at (2, 1) seen for 1.2 s, a leg walking past at 1.2 m/s.
  for (int k = 0; k <= 12; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector2d leg(3.0, -1.0 + 1.2 * t);
    obstacles.add(Stamp::fromSeconds(t), {}, scanOf({{2.0, 1.0}, leg}));
  }
  std::vector<Eigen::Vector2d> kept = obstacles.points();
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_NEAR((kept[0] - Eigen::Vector2d(2.0, 1.0)).norm(), 0.0, 0.02);
  // Turned away: the jamb stays known until the memory runs out.
  obstacles.add(Stamp::fromSeconds(5.0), {}, scanOf({}));
  EXPECT_EQ(obstacles.points().size(), 1u);
  obstacles.add(Stamp::fromSeconds(6.3), {}, scanOf({}));
  EXPECT_TRUE(obstacles.points().empty());
}

TEST(RecentObstacles, ReturnsAreMovedIntoOdomWithTheRobotPose) {
  Pose2D robot;
  robot.x = 1.0;
  robot.yaw = 0.5 * kPi;  // facing +y
  const std::vector<Eigen::Vector2d> points = scanReturnsInOdom(robot, scanOf({{2.0, 0.0}}));
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x(), 1.0, 1e-6);
  EXPECT_NEAR(points[0].y(), 2.0, 1e-6);
}

}  // namespace
}  // namespace attendant::control
