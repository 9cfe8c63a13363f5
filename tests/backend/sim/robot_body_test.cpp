#include "backend/sim/robot_body.h"

#include <gtest/gtest.h>

namespace attendant::sim {
namespace {

TEST(RobotBodyTest, RespectsAccelerationAndSpeedLimits) {
  Scenario scenario;
  scenario.robot.max_linear_speed = 1.0;
  scenario.robot.max_linear_accel = 0.5;
  const World world(scenario);
  RobotBody body(scenario.robot, world);
  for (int i = 1; i <= 100; ++i) {
    body.command(5.0, 0.0, 0.01 * i);
    body.step(0.01 * i, 0.01, 0.015, 0.0);
  }
  EXPECT_NEAR(body.linearVelocity(), 0.5, 1e-9);  // 0.5 m/s^2 for 1 s
  for (int i = 101; i <= 400; ++i) {
    body.command(5.0, 0.0, 0.01 * i);
    body.step(0.01 * i, 0.01, 0.015, 0.0);
  }
  EXPECT_NEAR(body.linearVelocity(), 1.0, 1e-9);  // capped at the maximum speed
}

TEST(RobotBodyTest, BrakesWhenCommandsStop) {
  Scenario scenario;
  const World world(scenario);
  RobotBody body(scenario.robot, world);
  double t = 0;
  for (int i = 0; i < 200; ++i) {
    t += 0.01;
    if (i < 100) body.command(0.5, 0.0, t);
    body.step(t, 0.01, 0.015, 0.0);
  }
  EXPECT_NEAR(body.linearVelocity(), 0.0, 1e-9);
  EXPECT_GT(body.pose().x, 0.3);
}

TEST(RobotBodyTest, BrakesAtItsDecelerationLimitAndSpeedsUpAtItsAcceleration) {
  Scenario scenario;
  scenario.robot.max_linear_speed = 1.5;
  scenario.robot.max_linear_accel = 1.0;
  scenario.robot.max_linear_decel = 2.0;
  const World world(scenario);
  RobotBody body(scenario.robot, world);
  double t = 0;
  for (int i = 0; i < 100; ++i) {
    t += 0.01;
    body.command(1.5, 0.0, t);
    body.step(t, 0.01, 0.015, 0.0);
  }
  EXPECT_NEAR(body.linearVelocity(), 1.0, 1e-9);  // 1 m/s^2 for 1 s
  for (int i = 0; i < 25; ++i) {
    t += 0.01;
    body.command(0.0, 0.0, t);
    body.step(t, 0.01, 0.015, 0.0);
  }
  EXPECT_NEAR(body.linearVelocity(), 0.5, 1e-9);  // 2 m/s^2 for 0.25 s
}

TEST(RobotBodyTest, WheelchairStopsDeadOnAnObstacleWithAForceSpike) {
  Scenario scenario;
  scenario.robot.type = RobotType::kHumanoidWheelchair;
  scenario.robot.max_linear_speed = 0.3;
  BoxObstacle box;
  box.name = "box_1";
  box.center = {2.5, 0};
  box.size = {0.4, 0.6, 0.4};
  scenario.boxes.push_back(box);
  const World world(scenario);
  RobotBody body(scenario.robot, world);
  std::optional<ContactEvent> contact;
  double min_force = 0.0, cruise_force = 0.0;
  double t = 0;
  for (int i = 0; i < 1000 && !contact; ++i) {
    t += 0.01;
    body.command(0.3, 0.0, t);
    contact = body.step(t, 0.01, 0.015, 0.0);
    if (i == 150) cruise_force = body.pushForce();
    min_force = std::min(min_force, body.pushForce());
  }
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->obstacle, "box_1");
  EXPECT_NEAR(contact->speed_before, 0.3, 1e-9);
  EXPECT_EQ(body.linearVelocity(), 0.0);
  // Rolling resistance while cruising: 0.015 * 95 kg * g = 14 N.
  EXPECT_NEAR(cruise_force, 0.015 * 95 * 9.81, 0.5);
  // Stopping dead from 0.3 m/s in one tick: a large negative force.
  EXPECT_LT(min_force, -1000.0);
  // The chair's front reached the box face: base + push distance + length = 2.3 m.
  const double front = body.pose().x + scenario.robot.push_distance + RobotBody::kWheelchairLength;
  EXPECT_NEAR(front, 2.3, 0.01);
}

}  // namespace
}  // namespace attendant::sim
