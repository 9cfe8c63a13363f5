// Walking to a pose on odometry: a unicycle driven by the navigator reaches
// position and heading within tolerance, forward or backing up.
#include "backend/control/escort/goal_navigator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace attendant::control {
namespace {

struct Walk {
  Pose2D pose;
  double seconds = 0.0;
  bool arrived = false;
  double min_linear = 0.0;  // most negative speed commanded
  double max_linear = 0.0;
};

// Integrates the commands at 100 Hz until arrival or `limit_s`.
Walk walkTo(const Pose2D& start, const NavigationGoal& goal, double limit_s = 60.0) {
  GoalNavigator navigator;
  Walk walk;
  walk.pose = start;
  const double dt = 0.01;
  for (; walk.seconds < limit_s; walk.seconds += dt) {
    const GoalNavigator::Command c = navigator.update(walk.pose, goal);
    if (c.arrived) {
      walk.arrived = true;
      break;
    }
    walk.min_linear = std::min(walk.min_linear, c.linear);
    walk.max_linear = std::max(walk.max_linear, c.linear);
    walk.pose.yaw = normalizeAngle(walk.pose.yaw + c.angular * dt);
    walk.pose.x += c.linear * std::cos(walk.pose.yaw) * dt;
    walk.pose.y += c.linear * std::sin(walk.pose.yaw) * dt;
  }
  return walk;
}

TEST(GoalNavigatorTest, ReachesAPoseToTheSideAndTurnsToItsHeading) {
  const NavigationGoal goal{{1.0, -2.0, degToRad(90.0)}, true, false};
  const Walk walk = walkTo({0.0, 0.0, 0.0}, goal);
  ASSERT_TRUE(walk.arrived);
  EXPECT_NEAR(walk.pose.x, 1.0, 0.05);  // within three times the tolerance while turning
  EXPECT_NEAR(walk.pose.y, -2.0, 0.05);
  EXPECT_NEAR(normalizeAngle(walk.pose.yaw - goal.pose.yaw), 0.0, 0.02);
  EXPECT_GE(walk.min_linear, 0.0);  // walked forward all the way
  EXPECT_LE(walk.max_linear, NavigatorLimits{}.max_linear + 1e-12);
  // 2.24 m at 0.25 m/s plus the turns: well under half a minute.
  EXPECT_LT(walk.seconds, 25.0);
}

TEST(GoalNavigatorTest, BacksUpToAGoalBehindWithoutTurningRound) {
  const NavigationGoal goal{{-0.45, 0.0, 0.0}, false, true};
  const Walk walk = walkTo({0.0, 0.0, 0.0}, goal);
  ASSERT_TRUE(walk.arrived);
  EXPECT_NEAR(walk.pose.x, -0.45, NavigatorLimits{}.position_tolerance + 1e-9);
  EXPECT_NEAR(walk.pose.yaw, 0.0, 1e-9);
  EXPECT_LT(walk.min_linear, 0.0);
  EXPECT_LE(walk.max_linear, 0.0);
}

TEST(GoalNavigatorTest, WithoutAFinalHeadingItStopsOnArrival) {
  const NavigationGoal goal{{2.0, 0.0, kPi}, false, false};
  const Walk walk = walkTo({0.0, 0.0, 0.0}, goal);
  ASSERT_TRUE(walk.arrived);
  EXPECT_NEAR(walk.pose.yaw, 0.0, 1e-6);  // the goal's yaw is ignored
}

TEST(GoalNavigatorTest, AGoalAlreadyReachedArrivesAtOnce) {
  GoalNavigator navigator;
  const auto c = navigator.update({1.0, 1.0, 0.3}, {{1.005, 1.0, 0.3}, true, false});
  EXPECT_TRUE(c.arrived);
  EXPECT_EQ(c.linear, 0.0);
  EXPECT_EQ(c.angular, 0.0);
}

}  // namespace
}  // namespace attendant::control
