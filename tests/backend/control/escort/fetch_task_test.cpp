// The fetch task of experiment VI.A on a kinematic robot: release, back off,
// search along the pointed ray, walk up to the object, pick it, come back,
// step up to the bar when it is out of reach, grasp.
#include "backend/control/escort/fetch_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace attendant::control {
namespace {

constexpr double kDt = 0.01;

// A robot on perfect odometry with a camera that sees floor objects between
// 1.3 m and 3.5 m within 28 deg of straight ahead (the head camera's view).
struct Harness {
  FetchTask task;
  Pose2D pose;
  double t = 0.0;
  EscortState state = EscortState::kWaiting;
  std::vector<Eigen::Vector2d> world_objects;
  msg::ArmState arm;
  std::optional<msg::WheelchairEstimate> bar;  // published every step while set
  std::vector<msg::ArmCommand> arm_commands;

  std::optional<msg::DetectedObjects> camera() const {
    msg::DetectedObjects seen;
    for (const auto& o : world_objects) {
      const Eigen::Vector2d local = pose.inverse().transformPoint(o);
      const double range = local.norm();
      if (range < 1.3 || range > 3.5 || std::abs(std::atan2(local.y(), local.x())) > 0.49) {
        continue;
      }
      seen.objects.push_back({{local.x(), local.y(), 0.11}, {0.07, 0.07, 0.22}, 80});
    }
    return seen;
  }

  // Steps until an event (or `limit_s`); the robot follows the commanded velocity.
  std::optional<EscortEvent> runUntilEvent(double limit_s = 60.0) {
    for (const double end = t + limit_s; t < end;) {
      t += kDt;
      const auto objects = camera();
      std::optional<msg::WheelchairEstimate> estimate = bar;
      if (estimate) estimate->header.stamp = Stamp::fromSeconds(t);
      FetchTask::Inputs in{
          Stamp::fromSeconds(t),          state, pose, &arm, objects ? &*objects : nullptr,
          estimate ? &*estimate : nullptr};
      const FetchTask::Output out = task.update(in);
      if (out.arm) arm_commands.push_back(*out.arm);
      pose.yaw = normalizeAngle(pose.yaw + out.angular * kDt);
      pose.x += out.linear * std::cos(pose.yaw) * kDt;
      pose.y += out.linear * std::sin(pose.yaw) * kDt;
      if (out.event) return out.event;
      if (out.arm) return std::nullopt;  // let the test answer for the arm
    }
    return std::nullopt;
  }
  void armDone(bool succeeded, bool holding_bar, bool holding_object) {
    arm.busy = false;
    arm.last_command_id = arm_commands.back().id;
    arm.last_succeeded = succeeded;
    arm.holding_bar = holding_bar;
    arm.holding_object = holding_object;
  }
  void converged(const Pose2D& pose_of_bar) {
    msg::WheelchairEstimate estimate;
    estimate.pose = pose_of_bar;
    estimate.converged = true;
    bar = estimate;
  }
};

PointedRay pointingRight() {
  PointedRay ray;
  ray.origin = {1.05, -0.75};
  ray.direction = Eigen::Vector2d(0.17, -0.98).normalized();
  return ray;
}

TEST(FetchTaskTest, FetchesThePointedObjectAndComesBackToTheBar) {
  Harness h;
  h.world_objects = {{1.3, -2.2}, {3.0, 0.6}};  // the bottle, and something not pointed at
  h.arm.holding_bar = true;
  h.task.begin(pointingRight(), h.pose);
  h.state = EscortState::kWalkingToObject;

  EXPECT_FALSE(h.runUntilEvent(1.0));
  ASSERT_EQ(h.arm_commands.size(), 1u);
  EXPECT_EQ(h.arm_commands[0].action, msg::ArmAction::kReleaseBar);
  // Standing still until the hands are off the bar.
  EXPECT_FALSE(h.runUntilEvent(1.0));
  EXPECT_EQ(h.pose.x, 0.0);
  h.armDone(true, false, false);

  ASSERT_EQ(h.runUntilEvent(), EscortEvent::kArrivedAtObject);
  ASSERT_TRUE(h.task.objectInOdom());
  EXPECT_NEAR((*h.task.objectInOdom() - Eigen::Vector2d(1.3, -2.2)).norm(), 0.0, 1e-9);
  const Eigen::Vector2d local = h.pose.inverse().transformPoint({1.3, -2.2});
  EXPECT_NEAR(local.x(), FetchOptions{}.reach_distance, 0.03);
  EXPECT_NEAR(local.y(), 0.0, 0.03);

  h.state = EscortState::kPickingUp;
  EXPECT_FALSE(h.runUntilEvent(1.0));
  ASSERT_EQ(h.arm_commands.back().action, msg::ArmAction::kPick);
  EXPECT_NEAR(h.arm_commands.back().target.x(), local.x(), 1e-6);
  h.armDone(true, false, true);
  ASSERT_EQ(h.runUntilEvent(1.0), EscortEvent::kObjectPicked);

  h.state = EscortState::kReturning;
  ASSERT_EQ(h.runUntilEvent(), EscortEvent::kArrivedAtChair);
  EXPECT_NEAR(h.pose.x, 0.0, 0.05);
  EXPECT_NEAR(h.pose.y, 0.0, 0.05);
  EXPECT_NEAR(h.pose.yaw, 0.0, 0.02);

  // The bar is found 12 cm farther than the hands hold it: step up to it.
  h.state = EscortState::kRecognisingBar;
  const Pose2D nominal = FetchOptions{}.bar_nominal;
  h.converged({nominal.x + 0.12, nominal.y, 0.0});
  const Pose2D before = h.pose;
  const double arrived_at = h.t;
  ASSERT_EQ(h.runUntilEvent(5.0), EscortEvent::kBarMisaligned);
  // Estimates within the settling time after arrival do not count.
  EXPECT_GE(h.t - arrived_at, FetchOptions{}.bar_settle_s);
  h.state = EscortState::kReturning;
  h.bar.reset();
  ASSERT_EQ(h.runUntilEvent(), EscortEvent::kArrivedAtChair);
  const Eigen::Vector2d moved = before.inverse().transformPoint(h.pose.position());
  EXPECT_NEAR(moved.x(), 0.12, 0.03);
  EXPECT_NEAR(moved.y(), 0.0, 0.03);

  h.state = EscortState::kRecognisingBar;
  h.converged({nominal.x + 0.01, nominal.y - 0.01, 0.02});  // within reach: grasp there
  ASSERT_EQ(h.runUntilEvent(5.0), EscortEvent::kBarRecognised);
  h.state = EscortState::kGrasping;
  EXPECT_FALSE(h.runUntilEvent(1.0));
  ASSERT_EQ(h.arm_commands.back().action, msg::ArmAction::kGraspBar);
  EXPECT_NEAR(h.arm_commands.back().bar.x, nominal.x + 0.01, 1e-9);
  EXPECT_NEAR(h.arm_commands.back().bar.yaw, 0.02, 1e-9);
  h.armDone(false, false, true);
  ASSERT_EQ(h.runUntilEvent(1.0), EscortEvent::kGraspFailed);
}

TEST(FetchTaskTest, WaitsForSteadyEstimatesBeforeDeciding) {
  Harness h;
  h.task.begin(pointingRight(), h.pose);
  h.state = EscortState::kRecognisingBar;
  const Pose2D nominal = FetchOptions{}.bar_nominal;
  // A filter still creeping in yaw by 0.5 deg per estimate is not steady.
  std::optional<EscortEvent> event;
  for (int i = 0; i < 200 && !event; ++i) {
    h.converged({nominal.x, nominal.y, degToRad(0.5 * i)});
    event = h.runUntilEvent(kDt);
  }
  EXPECT_FALSE(event);
}

TEST(FetchTaskTest, ReportsTheObjectNotFoundAtTheEndOfTheSearch) {
  Harness h;
  h.world_objects = {{3.0, 0.6}};  // only something that was not pointed at
  h.arm.holding_bar = true;
  h.task.begin(pointingRight(), h.pose);
  h.state = EscortState::kWalkingToObject;
  h.runUntilEvent(0.5);
  h.armDone(true, false, false);
  ASSERT_EQ(h.runUntilEvent(), EscortEvent::kObjectNotFound);
  EXPECT_FALSE(h.task.objectInOdom());
  // It stopped where the search ends: 1 m along the ray from the hand.
  const PointedRay ray = pointingRight();
  const Eigen::Vector2d end = ray.origin + 1.0 * ray.direction;
  EXPECT_NEAR((h.pose.position() - end).norm(), 0.0, 0.05);
}

TEST(FetchTaskTest, StandsStillWhileSuspendedAndReturnsOnRequest) {
  Harness h;
  h.world_objects = {{1.3, -2.2}};
  h.arm.holding_bar = true;
  h.task.begin(pointingRight(), h.pose);
  h.state = EscortState::kWalkingToObject;
  h.runUntilEvent(0.5);
  h.armDone(true, false, false);
  h.runUntilEvent(4.0);
  h.state = EscortState::kSuspended;
  const Pose2D stopped = h.pose;
  EXPECT_FALSE(h.runUntilEvent(3.0));
  EXPECT_EQ(h.pose.x, stopped.x);
  EXPECT_EQ(h.pose.yaw, stopped.yaw);
  h.state = EscortState::kReturning;
  ASSERT_EQ(h.runUntilEvent(), EscortEvent::kArrivedAtChair);
  EXPECT_NEAR(h.pose.position().norm(), 0.0, 0.05);
}

}  // namespace
}  // namespace attendant::control
