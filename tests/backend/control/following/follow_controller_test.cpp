#include "backend/control/following/follow_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "backend/control/following/recent_obstacles.h"
#include "backend/control/following/user_identity.h"

namespace attendant::control {
namespace {

msg::LaserScan wallAhead(double distance) {
  msg::LaserScan scan;
  scan.start_angle = -0.5 * kPi;
  scan.end_angle = 0.5 * kPi;
  scan.ranges.assign(361, 0.0);
  for (int i = 0; i < 361; ++i) {
    const double a = scan.start_angle + i * kPi / 360.0;
    if (std::cos(a) > 0.05) scan.ranges[i] = distance / std::cos(a);
  }
  return scan;
}

TEST(FollowController, StopsAndWaitsWhenCloserThanTheFollowDistance) {
  FollowController controller;
  controller.addUserPosition({1.5, 0.0});
  const FollowOutput out = controller.track({}, 1.8, 0.0, nullptr, 0.05);
  EXPECT_NEAR(out.path_distance, 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(out.command.linear, 0.0);
}

TEST(FollowController, KeepsTheStandingDistanceUntilTheUserWalks) {
  FollowControllerOptions options;
  options.follow_distance = 1.8;
  options.standing_distance = 1.6;
  options.walking_speed = 1.0;
  FollowController controller(options);
  EXPECT_DOUBLE_EQ(controller.keepDistance(0.0), 1.6);
  EXPECT_DOUBLE_EQ(controller.keepDistance(-0.7), 1.6);  // coming towards the robot
  EXPECT_NEAR(controller.keepDistance(0.5), 1.7, 1e-12);
  EXPECT_DOUBLE_EQ(controller.keepDistance(1.0), 1.8);
  EXPECT_DOUBLE_EQ(controller.keepDistance(1.6), 1.8);
}

TEST(FollowController, SpeedGrowsWithDistanceAndUserSpeedWithinLimits) {
  FollowControllerOptions options;
  options.max_linear_accel = 100.0;  // no ramp: look at the wanted speed
  FollowController slow(options);
  slow.addUserPosition({2.1, 0.0});
  const double v_slow = slow.track({}, 1.8, 0.0, nullptr, 0.1).command.linear;
  EXPECT_NEAR(v_slow, options.distance_gain * 0.3, 1e-9);
  FollowController fast(options);
  fast.addUserPosition({2.1, 0.0});
  const double v_fast = fast.track({}, 1.8, 0.5, nullptr, 0.1).command.linear;
  EXPECT_NEAR(v_fast, v_slow + options.speed_feedforward * 0.5, 1e-9);
  FollowController far(options);
  far.addUserPosition({8.0, 0.0});
  EXPECT_DOUBLE_EQ(far.track({}, 1.8, 1.0, nullptr, 0.1).command.linear, options.max_linear);
}

TEST(FollowController, AccelerationIsLimited) {
  FollowControllerOptions options;
  options.max_linear_accel = 0.5;
  FollowController controller(options);
  controller.addUserPosition({5.0, 0.0});
  EXPECT_NEAR(controller.track({}, 1.8, 0.0, nullptr, 0.1).command.linear, 0.05, 1e-9);
  EXPECT_NEAR(controller.track({}, 1.8, 0.0, nullptr, 0.1).command.linear, 0.10, 1e-9);
}

TEST(FollowController, BrakesHarderThanItAccelerates) {
  FollowControllerOptions options;
  options.max_linear_accel = 0.5;
  options.max_linear_decel = 2.0;
  FollowController controller(options);
  controller.addUserPosition({8.0, 0.0});
  for (int i = 0; i < 40; ++i) controller.track({}, 1.8, 1.0, nullptr, 0.1);
  const double cruising = controller.last().linear;
  ASSERT_NEAR(cruising, options.max_linear, 1e-9);
  EXPECT_NEAR(controller.stop(0.1).linear, cruising - 0.2, 1e-9);
}

// The speed is capped so the robot can brake to stand min_distance short of
// the user; braking as hard as she does and reacting at once:
// v <= sqrt(u^2 + 2 a_brake (d - min_distance)).
TEST(FollowController, SpeedIsCappedByTheStoppingDistanceToTheUser) {
  FollowControllerOptions options;
  options.max_linear_accel = 100.0;  // no ramp: look at the wanted speed
  options.max_linear_decel = 2.0;
  options.user_decel = 2.0;  // she brakes as hard as the robot, which reacts at once
  options.reaction_time = 0.0;
  options.min_distance = 1.5;
  options.distance_gain = 10.0;  // the distance law alone would want 1.0 m/s
  FollowController standing(options);
  standing.addUserPosition({1.7, 0.0});
  FollowOutput out = standing.track({}, 1.6, 0.0, nullptr, 0.1);
  EXPECT_NEAR(out.speed_cap, std::sqrt(2.0 * 2.0 * 0.2), 1e-9);
  EXPECT_NEAR(out.command.linear, out.speed_cap, 1e-9);
  // The user walking away at 0.5 m/s raises the cap to sqrt(0.25 + 0.8).
  FollowController walking(options);
  walking.addUserPosition({1.7, 0.0});
  out = walking.track({}, 1.6, 0.5, nullptr, 0.1);
  EXPECT_NEAR(out.speed_cap, std::sqrt(1.05), 1e-9);
  EXPECT_NEAR(out.command.linear, out.speed_cap, 1e-9);
  // Driving to a goal (keep distance 0) it brakes to stand at the goal.
  FollowController goal(options);
  goal.addUserPosition({0.5, 0.0});
  EXPECT_NEAR(goal.track({}, 0.0, 0.0, nullptr, 0.1).speed_cap, std::sqrt(2.0), 1e-9);
}

// A robot that brakes softer than the user and reacts late must follow
// farther back the faster she walks: at the cap's speed it stops exactly
// min_distance short of her, wherever she started braking.
TEST(FollowController, StoppingCapAllowsForSofterBrakingAndTheReactionTime) {
  FollowControllerOptions options;
  options.max_linear_accel = 100.0;
  options.max_linear_decel = 1.0;
  options.user_decel = 1.5;
  options.reaction_time = 0.2;
  options.min_distance = 1.5;
  options.distance_gain = 10.0;
  options.max_linear = 5.0;
  for (double u : {0.0, 0.8, 1.2}) {
    FollowController controller(options);
    controller.addUserPosition({2.0, 0.0});
    const double v = controller.track({}, 1.8, u, nullptr, 0.1).speed_cap;
    // Where each stands when she brakes now: robot after t + v^2 / 2a, user
    // after u^2 / 2b.
    const double robot_stops = v * 0.2 + v * v / 2.0;
    const double user_stops = 2.0 + u * u / 3.0;
    EXPECT_NEAR(user_stops - robot_stops, 1.5, 1e-9) << "u " << u;
  }
  // At 1.2 m/s the robot cannot keep up closer than 1.98 m: the cap is
  // below her speed at 1.9 m and above it at 2.1 m.
  FollowController near;
  near.setOptions(options);
  near.addUserPosition({1.9, 0.0});
  EXPECT_LT(near.track({}, 1.8, 1.2, nullptr, 0.1).speed_cap, 1.2);
  FollowController far(options);
  far.addUserPosition({2.1, 0.0});
  EXPECT_GT(far.track({}, 1.8, 1.2, nullptr, 0.1).speed_cap, 1.2);
}

// The search goal must be a place the base fits at: trail points at a wall
// (where a track slid onto the wall's end) are dropped from the newest end.
TEST(FollowController, TrimsTrailPointsAtWallsFromTheNewestEnd) {
  FollowController controller;
  for (double x : {0.5, 1.0, 1.5, 1.8, 1.95}) controller.addUserPosition({x, 0.0});
  const std::vector<Eigen::Vector2d> wall = scanReturnsInOdom({}, wallAhead(2.0));
  EXPECT_EQ(controller.trimTrailToClearance(wall, 0.35), 2u);
  EXPECT_NEAR(controller.lastTrailPoint().x(), 1.5, 1e-9);
  EXPECT_EQ(controller.trimTrailToClearance({}, 0.35), 0u);
  EXPECT_EQ(controller.trimTrailToClearance(wall, 0.35), 0u);
}

TEST(FollowController, FollowsTheTrailRoundACorner) {
  FollowController controller;
  // The user walked 3 m along x, then turned left: the robot at the origin
  // steers along x (where the user walked), not straight at the user.
  for (int i = 0; i <= 30; ++i) controller.addUserPosition({0.1 * i, 0.0});
  for (int i = 1; i <= 20; ++i) controller.addUserPosition({3.0, 0.1 * i});
  const FollowOutput out = controller.track({}, 1.8, 0.0, nullptr, 0.05);
  EXPECT_NEAR(out.heading_error, 0.0, 0.05);
  EXPECT_NEAR(out.path_distance, 5.0, 0.11);
}

// The goal reported is follow_distance behind the user measured along her
// trail: round the corner it lies on the trail's second leg, not on the
// straight line from the user to the robot; the command still steers at the
// lookahead point.
TEST(FollowController, GoalLiesTheFollowDistanceBehindTheUserAlongTheTrail) {
  const double keep = FollowControllerOptions{}.follow_distance;
  FollowController controller;
  // 3 m along x, then 2 m to the left; the robot at the origin facing x.
  // (Steps of 0.25 m: exact in binary, so no point merges with the last.)
  for (int i = 0; i <= 12; ++i) controller.addUserPosition({0.25 * i, 0.0});
  for (int i = 1; i <= 8; ++i) controller.addUserPosition({3.0, 0.25 * i});
  const FollowOutput out = controller.track({}, keep, 0.0, nullptr, 0.05);
  EXPECT_NEAR(out.goal.x(), 3.0, 1e-9);
  EXPECT_NEAR(out.goal.y(), 2.0 - keep, 1e-9);
  EXPECT_NEAR(out.steer_point.y(), 0.0, 1e-9) << "steers along the first leg";
  EXPECT_FALSE(out.goal.isApprox(out.steer_point));

  // Past the corner: the goal is on the first leg, `keep` back in all.
  FollowController turned;
  for (int i = 0; i <= 12; ++i) turned.addUserPosition({0.25 * i, 0.0});
  for (int i = 1; i <= 2; ++i) turned.addUserPosition({3.0, 0.25 * i});
  const Eigen::Vector2d goal = turned.track({}, keep, 0.0, nullptr, 0.05).goal;
  EXPECT_NEAR(goal.x(), 3.0 - (keep - 0.5), 1e-9);
  EXPECT_NEAR(goal.y(), 0.0, 1e-9);

  // Straight ahead, the user walking: keep behind her, whatever the speed.
  FollowController straight;
  for (int i = 0; i <= 16; ++i) straight.addUserPosition({0.25 * i, 0.0});
  const FollowOutput walking = straight.track({}, keep, 1.0, nullptr, 0.05);
  EXPECT_NEAR((walking.goal - Eigen::Vector2d(4.0, 0.0)).norm(), keep, 1e-9);
  EXPECT_NEAR(walking.goal.x(), 4.0 - keep, 1e-9);

  // Closer than that along the trail: the robot is where it should be.
  FollowController near;
  near.addUserPosition({1.2, 0.0});
  const Pose2D robot{0.1, 0.2, 0.0};
  EXPECT_TRUE(near.track(robot, keep, 0.0, nullptr, 0.05).goal.isApprox(robot.position()));
  // Driving to a goal (keep distance 0): the trail's end itself.
  FollowController search;
  for (int i = 0; i <= 12; ++i) search.addUserPosition({0.25 * i, 0.0});
  search.addUserPosition({3.0, 0.5});
  EXPECT_TRUE(search.track({}, 0.0, 0.0, nullptr, 0.05).goal.isApprox(Eigen::Vector2d(3.0, 0.5)));
}

TEST(FollowController, KeepsTheStraightLineDistanceWhenTheUserTurned) {
  FollowController controller;
  // The user walked 1.5 m along x and 1.2 m to the left: 2.7 m along the
  // trail but only 1.92 m away. Closer than 1.8 m straight-line the robot
  // waits, whatever the path length.
  for (int i = 0; i <= 15; ++i) controller.addUserPosition({0.1 * i, 0.0});
  for (int i = 1; i <= 12; ++i) controller.addUserPosition({1.5, 0.1 * i});
  FollowOutput out = controller.track({}, 1.8, 0.0, nullptr, 0.05);
  EXPECT_NEAR(out.path_distance, 2.7, 0.11);
  EXPECT_NEAR(out.direct_distance, std::hypot(1.5, 1.2), 1e-9);
  EXPECT_GT(out.command.linear, 0.0);
  FollowController waiting;
  for (int i = 0; i <= 12; ++i) waiting.addUserPosition({0.1 * i, 0.0});
  for (int i = 1; i <= 12; ++i) waiting.addUserPosition({1.2, 0.1 * i});
  out = waiting.track({}, 1.8, 0.0, nullptr, 0.05);
  EXPECT_GT(out.path_distance, 1.8);
  EXPECT_LT(out.direct_distance, 1.8);
  EXPECT_DOUBLE_EQ(out.command.linear, 0.0);
}

TEST(FollowController, LaserSafetySlowsAndStops) {
  FollowController controller;
  EXPECT_DOUBLE_EQ(controller.safetyScale(nullptr), 1.0);
  const msg::LaserScan far = wallAhead(3.0);
  EXPECT_DOUBLE_EQ(controller.safetyScale(&far), 1.0);
  const msg::LaserScan mid = wallAhead(0.25 + 0.725);  // free 0.725 m: halfway
  EXPECT_NEAR(controller.safetyScale(&mid), 0.5, 1e-6);
  const msg::LaserScan near = wallAhead(0.5);
  EXPECT_DOUBLE_EQ(controller.safetyScale(&near), 0.0);
  controller.addUserPosition({4.0, 0.0});
  EXPECT_DOUBLE_EQ(controller.track({}, 1.8, 1.0, &near, 0.1).command.linear, 0.0);
}

msg::PeopleTracks tracks(std::initializer_list<std::uint32_t> ids) {
  msg::PeopleTracks out;
  for (auto id : ids) {
    msg::TrackedPerson p;
    p.id = id;
    out.people.push_back(p);
  }
  return out;
}

msg::FusionResult fusion(double t, std::uint32_t body, std::uint32_t track, double score,
                         bool accepted) {
  msg::FusionResult out;
  out.header.stamp = Stamp::fromSeconds(t);
  msg::PersonFusion p;
  p.body_id = body;
  p.track_id = track;
  p.score = score;
  p.accepted = accepted;
  p.rule_block = "without_face";
  out.people.push_back(p);
  return out;
}

TEST(UserIdentity, BindsAfterRepeatedAcceptsAndKeepsTheIdWithTheTrack) {
  UserIdentityOptions options;
  options.min_accepts = 3;
  UserIdentity identity(options);
  identity.onTracks(tracks({4, 7}));
  identity.onFusion(fusion(0.0, 1, 4, 0.8, true));
  identity.onFusion(fusion(0.1, 1, 4, 0.8, true));
  EXPECT_EQ(identity.userTrack(), 0u);
  identity.onFusion(fusion(0.2, 1, 4, 0.8, true));
  EXPECT_EQ(identity.userTrack(), 4u);
  // Another person accepted meanwhile cannot take the id.
  for (int k = 0; k < 5; ++k) identity.onFusion(fusion(0.3 + 0.1 * k, 2, 7, 0.9, true));
  EXPECT_EQ(identity.userTrack(), 4u);
  // The track dies: the id goes with it.
  identity.onTracks(tracks({7}));
  EXPECT_EQ(identity.userTrack(), 0u);
}

// Two laser tracks swap as the user brushes past someone: her skeleton,
// recognised on her track before, is recognised on the other track now,
// and the id moves there at once, without waiting for the rejections of
// the other person on her old track.
TEST(UserIdentity, TheUsersRecognisedSkeletonTakesTheIdToTheTrackItIsOnNow) {
  UserIdentityOptions options;
  options.min_accepts = 3;
  options.max_rejects = 20;
  UserIdentity identity(options);
  identity.onTracks(tracks({4, 7}));
  for (int k = 0; k < 3; ++k) identity.onFusion(fusion(0.1 * k, 1, 4, 0.8, true));
  ASSERT_EQ(identity.userTrack(), 4u);
  // After the swap: someone else (body 2) on track 4, the user on track 7.
  identity.onFusion(fusion(1.0, 2, 4, 0.3, false));
  identity.onFusion(fusion(1.0, 1, 7, 0.8, true));
  identity.onFusion(fusion(1.1, 2, 4, 0.3, false));
  identity.onFusion(fusion(1.1, 1, 7, 0.8, true));
  EXPECT_EQ(identity.userTrack(), 4u) << "two frames are not enough";
  identity.onFusion(fusion(1.2, 1, 7, 0.8, true));
  EXPECT_EQ(identity.userTrack(), 7u);
  EXPECT_EQ(identity.switches(), 1);
  // Another, newly seen skeleton recognised on track 4 cannot take it back.
  for (int k = 0; k < 5; ++k) identity.onFusion(fusion(1.3 + 0.1 * k, 3, 4, 0.8, true));
  EXPECT_EQ(identity.userTrack(), 7u);
}

// A second laser track on the user (her legs seen apart) that her skeleton
// moves to is no swap: nobody else is on her track, the id stays.
TEST(UserIdentity, HerSkeletonOnASecondTrackWithNobodyElseOnHersKeepsTheId) {
  UserIdentityOptions options;
  options.min_accepts = 3;
  UserIdentity identity(options);
  identity.onTracks(tracks({4, 7}));
  for (int k = 0; k < 3; ++k) identity.onFusion(fusion(0.1 * k, 1, 4, 0.8, true));
  ASSERT_EQ(identity.userTrack(), 4u);
  for (int k = 0; k < 6; ++k) identity.onFusion(fusion(1.0 + 0.1 * k, 1, 7, 0.8, true));
  EXPECT_EQ(identity.userTrack(), 4u);
  EXPECT_EQ(identity.switches(), 0);
}

TEST(UserIdentity, ClearRejectionsOnTheUsersTrackReleaseTheId) {
  UserIdentityOptions options;
  options.min_accepts = 1;
  options.max_rejects = 3;
  UserIdentity identity(options);
  identity.onTracks(tracks({4}));
  identity.onFusion(fusion(0.0, 1, 4, 0.8, true));
  ASSERT_EQ(identity.userTrack(), 4u);
  identity.onFusion(fusion(0.1, 5, 4, 0.3, false));
  identity.onFusion(fusion(0.2, 5, 4, 0.3, false));
  EXPECT_EQ(identity.userTrack(), 4u);
  identity.onFusion(fusion(0.3, 5, 4, 0.3, false));
  EXPECT_EQ(identity.userTrack(), 0u);
}

}  // namespace
}  // namespace attendant::control
