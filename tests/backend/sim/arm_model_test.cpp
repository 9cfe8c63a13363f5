// The humanoid's arms in the simulator: actions take their time, and their
// outcome follows the true geometry (a grasp aimed at the wrong bar pose
// misses, a pick at the wrong point closes on air).
#include "backend/sim/arm_model.h"

#include <gtest/gtest.h>

namespace attendant::sim {
namespace {

Scenario humanoidWith(std::vector<PickableObject> objects) {
  Scenario scenario;
  scenario.robot.type = RobotType::kHumanoidWheelchair;
  scenario.objects = std::move(objects);
  return scenario;
}

struct Arms {
  explicit Arms(std::vector<PickableObject> objects = {})
      : scenario(humanoidWith(std::move(objects))),
        world(scenario),
        robot(scenario.robot, world),
        arms(scenario.objects) {}

  Scenario scenario;
  World world;
  RobotBody robot;
  ArmModel arms;
  double t = 0.0;

  // Sends the command and steps until the arm is done (or `seconds` pass).
  msg::ArmState run(msg::ArmCommand command, double seconds = 5.0) {
    static std::uint64_t id = 0;
    command.id = ++id;
    arms.command(command, t);
    const double end = t + seconds;
    while (t < end) {
      t += 0.01;
      arms.step(t, robot);
      if (!arms.state(robot).busy) break;
    }
    return arms.state(robot);
  }
  void walk(double linear, double angular, double seconds) {
    for (double end = t + seconds; t < end;) {
      t += 0.01;
      robot.command(linear, angular, t);
      robot.step(t, 0.01, 0.015, 0.0);
    }
    for (int i = 0; i < 300; ++i) {  // brake to a stand
      t += 0.01;
      robot.step(t, 0.01, 0.015, 0.0);
    }
  }
};

msg::ArmCommand action(msg::ArmAction kind) {
  msg::ArmCommand command;
  command.action = kind;
  return command;
}

TEST(ArmModelTest, ReleaseLeavesTheChairWhereItIsAndTakesItsTime) {
  Arms a;
  ASSERT_TRUE(a.robot.holdingBar());
  const Pose2D chair = a.robot.wheelchairPose();
  a.arms.command(action(msg::ArmAction::kReleaseBar), a.t);
  a.arms.step(a.t + 0.5, a.robot);
  EXPECT_TRUE(a.arms.state(a.robot).busy);  // one second to let go
  EXPECT_TRUE(a.robot.holdingBar());
  msg::ArmCommand meanwhile = action(msg::ArmAction::kPick);
  meanwhile.id = 99;
  a.arms.command(meanwhile, a.t + 0.6);
  msg::ArmState state = a.arms.state(a.robot);
  EXPECT_EQ(state.last_command_id, 99u);
  EXPECT_FALSE(state.last_succeeded);
  EXPECT_EQ(state.last_result, "refused: still doing release_bar");
  a.arms.step(a.t + 1.0, a.robot);
  state = a.arms.state(a.robot);
  EXPECT_FALSE(state.busy);
  EXPECT_TRUE(state.last_succeeded);
  EXPECT_FALSE(a.robot.holdingBar());
  a.walk(-0.2, 0.0, 1.5);
  EXPECT_LT(a.robot.pose().x, -0.2);
  EXPECT_NEAR(a.robot.wheelchairPose().x, chair.x, 1e-12);  // the chair stayed
  EXPECT_NEAR(a.robot.pushForce(), 0.0, 1e-12);
}

TEST(ArmModelTest, GraspSucceedsOnlyWhenAimedAtTheTrueBar) {
  Arms a;
  a.run(action(msg::ArmAction::kReleaseBar));
  a.walk(-0.1, 0.0, 0.5);  // step back a little: the bar is now farther than nominal
  const Pose2D truth = a.robot.barInBaseFrame();
  EXPECT_GT(truth.x, a.robot.nominalBarInBaseFrame().x + 0.02);

  msg::ArmCommand wrong = action(msg::ArmAction::kGraspBar);
  wrong.bar = {truth.x + 0.05, truth.y, truth.yaw};
  msg::ArmState state = a.run(wrong);
  EXPECT_FALSE(state.last_succeeded);
  EXPECT_EQ(state.last_result.rfind("missed the bar by 5.0 cm", 0), 0u) << state.last_result;
  EXPECT_FALSE(state.holding_bar);

  msg::ArmCommand right = action(msg::ArmAction::kGraspBar);
  right.bar = {truth.x + 0.01, truth.y - 0.01, truth.yaw + 0.02};
  state = a.run(right);
  EXPECT_TRUE(state.last_succeeded) << state.last_result;
  EXPECT_TRUE(state.holding_bar);
  // Held where it was grasped: the chair now moves with the robot.
  const double chair_before = a.robot.wheelchairPose().x;
  const double robot_before = a.robot.pose().x;
  a.walk(0.2, 0.0, 1.0);
  EXPECT_GT(a.robot.pose().x - robot_before, 0.1);
  EXPECT_NEAR(a.robot.wheelchairPose().x - chair_before, a.robot.pose().x - robot_before, 1e-9);
  EXPECT_NEAR(a.robot.barInBaseFrame().x, truth.x, 1e-9);
}

TEST(ArmModelTest, GraspFailsWhenTheBarIsOutOfReach) {
  Arms a;
  a.run(action(msg::ArmAction::kReleaseBar));
  a.walk(-0.3, 0.0, 1.0);  // well behind the chair
  msg::ArmCommand grasp = action(msg::ArmAction::kGraspBar);
  grasp.bar = a.robot.barInBaseFrame();  // even aimed perfectly
  const msg::ArmState state = a.run(grasp);
  EXPECT_FALSE(state.last_succeeded);
  EXPECT_EQ(state.last_result.rfind("the bar is out of reach", 0), 0u) << state.last_result;
}

TEST(ArmModelTest, PicksTheObjectAtTheCommandedPointAndHandsItOverAtTheChair) {
  PickableObject bottle;
  bottle.name = "bottle";
  bottle.position = {0.5, -0.05, 0.0};
  Arms a({bottle});
  a.run(action(msg::ArmAction::kReleaseBar));

  msg::ArmCommand miss = action(msg::ArmAction::kPick);
  miss.target = {0.5, 0.15, 0.0};  // 20 cm off
  msg::ArmState state = a.run(miss);
  EXPECT_FALSE(state.last_succeeded);
  EXPECT_FALSE(state.holding_object);

  msg::ArmCommand pick = action(msg::ArmAction::kPick);
  pick.target = {0.47, -0.02, 0.1};
  state = a.run(pick);
  EXPECT_TRUE(state.last_succeeded) << state.last_result;
  EXPECT_TRUE(state.holding_object);
  EXPECT_EQ(a.arms.objects()[0].holder, ObjectPlacement::Holder::kRobot);

  // The user cannot take it while the robot is away from the chair.
  state = a.run(action(msg::ArmAction::kHandOver));
  EXPECT_FALSE(state.last_succeeded);
  EXPECT_EQ(state.last_result, "the user is out of reach");
  msg::ArmCommand grasp = action(msg::ArmAction::kGraspBar);
  grasp.bar = a.robot.barInBaseFrame();
  ASSERT_TRUE(a.run(grasp).holding_bar);
  state = a.run(action(msg::ArmAction::kHandOver));
  EXPECT_TRUE(state.last_succeeded);
  EXPECT_EQ(state.last_result, "handed bottle over");
  EXPECT_FALSE(state.holding_object);
  EXPECT_EQ(a.arms.objects()[0].holder, ObjectPlacement::Holder::kUser);
}

TEST(ArmModelTest, AnObjectTooFarAwayIsOutOfReach) {
  PickableObject bottle;
  bottle.name = "bottle";
  bottle.position = {1.2, 0.0, 0.0};
  Arms a({bottle});
  msg::ArmCommand pick = action(msg::ArmAction::kPick);
  pick.target = {1.2, 0.0, 0.0};
  const msg::ArmState state = a.run(pick);
  EXPECT_FALSE(state.last_succeeded);
  EXPECT_EQ(state.last_result.rfind("the object is out of reach", 0), 0u) << state.last_result;
}

TEST(RobotBodyTest, TheLeftChairIsAnObstacleForTheWalkingHumanoid) {
  Scenario scenario;
  scenario.robot.type = RobotType::kHumanoidWheelchair;
  const World world(scenario);
  RobotBody robot(scenario.robot, world);
  robot.releaseBar();
  double t = 0.0;
  bool hit = false;
  for (int i = 0; i < 600 && !hit; ++i) {
    t += 0.01;
    robot.command(0.3, 0.0, t);
    hit = robot.step(t, 0.01, 0.015, 0.0).has_value();
  }
  ASSERT_TRUE(hit);
  EXPECT_EQ(robot.contactObstacle(), "wheelchair");
  // The humanoid's front (radius 0.25 m) touches the chair's back (push_distance ahead).
  EXPECT_NEAR(robot.pose().x, scenario.robot.push_distance - RobotBody::kHumanoidRadius, 0.02);
}

}  // namespace
}  // namespace attendant::sim
