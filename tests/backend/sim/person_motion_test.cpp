#include "backend/sim/person_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace attendant::sim {
namespace {

TEST(PersonMotionTest, WalksToTheTargetAtTheScriptedSpeedThenWaits) {
  PersonSpec spec;
  spec.accel = 1.0;  // 1 s from standing to 1 m/s and back
  ScriptStep walk;
  walk.action = ActionType::kWalkTo;
  walk.target = {4, 0};
  walk.speed = 1.0;
  walk.at = 1.0;
  ScriptStep point;
  point.action = ActionType::kPoint;
  point.direction = PointDirection::kRight;
  point.duration = 2.0;
  spec.script = {walk, point};
  PersonMotion motion(spec, {0, 0, 0});
  double t = 0;
  const double dt = 0.01;
  for (; t < 1.0 - 1e-9; t += dt) motion.step(t + dt, dt);
  EXPECT_LE(motion.pose().x, 0.011);  // waits for `at` (starts on the step reaching it)
  for (int i = 0; i < 200; ++i, t += dt) motion.step(t + dt, dt);
  // 0.5 m speeding up over 1 s, then 1 m/s for 1 s.
  EXPECT_NEAR(motion.pose().x, 1.5, 0.02);
  EXPECT_NEAR(motion.activity().speed, 1.0, 1e-6);
  EXPECT_TRUE(motion.activity().walking);
  // 4 m take 5 s: 1 s speeding up, 3 s at 1 m/s, 1 s braking to stand.
  for (int i = 0; i < 350; ++i, t += dt) motion.step(t + dt, dt);
  EXPECT_NEAR(motion.pose().x, 4.0, 0.05);
  EXPECT_TRUE(motion.activity().pointing);
  EXPECT_EQ(motion.activity().point_direction, PointDirection::kRight);
  for (int i = 0; i < 200; ++i, t += dt) motion.step(t + dt, dt);
  EXPECT_FALSE(motion.activity().pointing);
  EXPECT_TRUE(motion.scriptDone());
}

// Real people do not stop dead from walking speed: they brake over about
// one step and stand at the target; through a waypoint they walk on.
TEST(PersonMotionTest, SpeedChangesWithBoundedAccelerationAndBrakesAtTheTarget) {
  PersonSpec spec;
  spec.accel = 1.5;
  ScriptStep walk;
  walk.action = ActionType::kWalkTo;
  walk.target = {3, 0};
  walk.speed = 1.2;
  ScriptStep on = walk;
  on.target = {6, 0};
  spec.script = {walk, on};
  PersonMotion motion(spec, {0, 0, 0});
  const double dt = 0.01;
  double previous_speed = 0.0;
  double speed_at_waypoint = 0.0;
  double speed_before_end = 0.0;
  for (int i = 0; i < 800; ++i) {
    motion.step(dt * (i + 1), dt);
    const double speed = motion.activity().speed;
    if (motion.activity().walking) {
      EXPECT_LE(std::abs(speed - previous_speed), 1.5 * dt + 1e-6) << "at step " << i;
    } else {
      // Standing at the end: the last walking step was nearly at rest (the
      // braking curve reaches 0 within the 5 cm arrival radius).
      EXPECT_LT(previous_speed, 0.2) << "at step " << i;
    }
    previous_speed = speed;
    const double x = motion.pose().x;
    if (std::abs(x - 3.0) < 0.02) speed_at_waypoint = speed;
    if (x < 5.8) speed_before_end = speed;
  }
  EXPECT_NEAR(speed_at_waypoint, 1.2, 1e-6);
  // 0.2 m before the end: v = sqrt(2 a d) = 0.77 m/s at most.
  EXPECT_LT(speed_before_end, 0.8);
  EXPECT_GT(speed_before_end, 0.6);
  EXPECT_NEAR(motion.pose().x, 6.0, 0.05);
  EXPECT_TRUE(motion.scriptDone());
}

TEST(PersonMotionTest, GaitPhaseAdvancesWithDistance) {
  PersonSpec spec;
  ScriptStep walk;
  walk.action = ActionType::kWalkTo;
  walk.target = {10, 0};
  walk.speed = 1.4;
  spec.script = {walk};
  PersonMotion motion(spec, {0, 0, 0});
  double previous = 0;
  int wraps = 0;
  for (int i = 0; i < 500; ++i) {  // 5 s at 1.4 m/s = 7 m = 5 strides of 1.4 m
    motion.step(0.01 * (i + 1), 0.01);
    if (motion.activity().gait_phase < previous) ++wraps;
    previous = motion.activity().gait_phase;
  }
  EXPECT_GE(wraps, 4);
  EXPECT_LE(wraps, 5);
}

TEST(PersonMotionTest, TurningBackWithAZeroStrideKeepsTheGaitPhaseFinite) {
  PersonSpec spec;
  ScriptStep walk;
  walk.action = ActionType::kWalkTo;
  walk.target = {-3, 0};  // behind: the first steps turn on the spot at speed 0
  walk.speed = 1.0;
  spec.script = {walk};
  // The body model's stride is 0 at speed 0.
  PersonMotion motion(spec, {0, 0, 0},
                      [](double speed) { return speed > 0.0 ? 1.2 * speed : 0.0; });
  for (int i = 0; i < 400; ++i) {
    motion.step(0.01 * (i + 1), 0.01);
    ASSERT_TRUE(std::isfinite(motion.activity().gait_phase)) << "step " << i;
  }
  EXPECT_LT(motion.pose().x, -1.0);
}

TEST(PersonMotionTest, SeatedPeopleDoNotWalk) {
  PersonSpec spec;
  spec.role = PersonRole::kWheelchairUser;
  ScriptStep walk;
  walk.action = ActionType::kWalkTo;
  walk.target = {3, 0};
  spec.script = {walk};
  PersonMotion motion(spec, {0, 0, 0});
  for (int i = 0; i < 100; ++i) motion.step(0.01 * (i + 1), 0.01);
  EXPECT_TRUE(motion.activity().sitting);
  EXPECT_NEAR(motion.pose().x, 0.0, 1e-12);
}

}  // namespace
}  // namespace attendant::sim
