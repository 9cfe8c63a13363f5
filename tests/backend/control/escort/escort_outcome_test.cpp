// Outcomes of the whole escort pipeline on the simulator (deterministic
// Backend::runUntil): the head camera's frames -> escort perception ->
// gestures as commands -> escort behaviour -> /cmd_vel -> the simulated
// wheelchair, and the gait state of the walk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "backend/sim/robot_body.h"
#include "backend/sim/scenario_loader.h"
#include "tests/backend/control/escort/escort_run.h"
#include "tests/support/test_paths.h"

namespace attendant::control {
namespace {

// The seated user instructs by gesture only; no operator commands.
sim::Scenario gesturesScenario() {
  auto scenario = sim::loadScenarioFile(attendant::testing::sourceDir() +
                                        "/sessions/scenarios/wheelchair_gestures.yaml");
  EXPECT_TRUE(scenario.isOk()) << scenario.status().toString();
  return scenario.value();
}

sim::Scenario parse(const char* yaml) {
  auto scenario = sim::parseScenario(yaml, "escort_outcome_test.yaml");
  EXPECT_TRUE(scenario.isOk()) << scenario.status().toString();
  return scenario.value();
}

TEST(EscortOutcomeTest, PointingGesturesDriveTheWheelchairAndARaisedHandStopsIt) {
  const testing::Run run = testing::runEscortScenario(gesturesScenario(), 15.0);
  // Every scripted gesture is recognised within 1 s of its start, in order,
  // and sent once as the matching command.
  const double forward = run.firstGesture(msg::GestureKind::kGoForward, 1.0);
  const double stop = run.firstGesture(msg::GestureKind::kRaiseHand, 6.0);
  const double left = run.firstGesture(msg::GestureKind::kTurnLeft, 8.5);
  const double right = run.firstGesture(msg::GestureKind::kTurnRight, 12.0);
  std::printf("recognised after: forward %.2f s, raise hand %.2f s, left %.2f s, right %.2f s\n",
              forward - 1.0, stop - 6.0, left - 8.5, right - 12.0);
  EXPECT_GE(forward, 1.0);
  EXPECT_LT(forward, 2.0);
  EXPECT_GE(stop, 6.0);
  EXPECT_LT(stop, 7.0);
  EXPECT_GE(left, 8.5);
  EXPECT_LT(left, 9.5);
  EXPECT_GE(right, 12.0);
  EXPECT_LT(right, 13.0);
  const std::vector<msg::CommandKind> expected{
      ::attendant::Command_Kind_GO_FORWARD, ::attendant::Command_Kind_EMERGENCY_STOP,
      ::attendant::Command_Kind_TURN_LEFT, ::attendant::Command_Kind_TURN_RIGHT};
  EXPECT_EQ(run.gestureCommands(), expected);
  for (const auto& reply : run.replies) EXPECT_TRUE(reply.accepted) << reply.reason;

  // The robot moves accordingly: forward, stopped by the raised hand, then
  // turning left, then right.
  const testing::Run::Pose at_stop = run.poseAt(stop + 0.1);
  const testing::Run::Pose before_left = run.poseAt(left);
  const testing::Run::Pose before_right = run.poseAt(right);
  const testing::Run::Pose end = run.poseAt(15.0);
  std::printf("x at the raised hand %.2f m, yaw before right %.2f rad, at the end %.2f rad\n",
              at_stop.x, before_right.yaw, end.yaw);
  EXPECT_GT(at_stop.x, 0.8);
  EXPECT_LT(before_left.x - at_stop.x, 0.1);  // stopped: at most the braking distance
  EXPECT_GT(before_right.yaw - before_left.yaw, 0.3);
  EXPECT_LT(end.yaw - before_right.yaw, -0.3);
  EXPECT_NEAR(end.x, before_left.x, 0.05);  // turning in place

  // Gait: while walking forward, single supports on alternating feet.
  std::vector<msg::GaitState::Support> supports;
  int last_index = -1;
  for (const auto& s : run.gait) {
    const double t = s.header.stamp.toSeconds();
    if (t < forward || t > stop || !s.single_support || s.step_index == last_index) continue;
    supports.push_back(s.support);
    last_index = s.step_index;
  }
  ASSERT_GE(supports.size(), 4u);
  for (std::size_t i = 1; i < supports.size(); ++i) EXPECT_NE(supports[i], supports[i - 1]);

  const msg::StageLatency* perception = run.latency("escort_perception");
  ASSERT_NE(perception, nullptr);
  std::printf("escort_perception stage: p50 %.2f ms p99 %.2f ms over %llu updates\n",
              perception->p50_ms, perception->p99_ms,
              static_cast<unsigned long long>(perception->count));
}

// An operator starts the walk towards a box; the visual obstacle check stops it.
const char* kObstacle = R"(name: escort_obstacle
seed: 6
duration: 9
robot: {type: humanoid_wheelchair, pose: [1.5, 0, 0], max_linear_speed: 0.3,
        max_linear_accel: 0.3}
map:
  walls:
    - {from: [-3, -2], to: [12, -2]}
    - {from: [-3, 2], to: [12, 2]}
  boxes:
    - {name: box_on_floor, center: [5.0, 0.0], size: [0.4, 0.8, 0.35], color: [170, 120, 60]}
sensors:
  camera: {rate: 10}
people:
  - {name: user, role: wheelchair_user, face: 3, body: 2}
commands:
  - {at: 0.5, command: GO_FORWARD}
  - {at: 7.5, command: GO_FORWARD}
)";

TEST(EscortOutcomeTest, VisualObstacleStopsTheWalkBeforeTheBox) {
  const testing::Run run = testing::runEscortScenario(parse(kObstacle), 9.0);
  // Where the behaviour was suspended, and why.
  double suspended_at = -1.0;
  int suspensions = 0;
  for (const auto& s : run.states) {
    if (s.state != "suspended") continue;
    EXPECT_EQ(s.reason, "obstacle ahead");
    ++suspensions;
    if (suspended_at < 0.0) suspended_at = s.header.stamp.toSeconds();
  }
  ASSERT_GT(suspended_at, 0.0) << "never stopped";
  // The resume at 7.5 s is stopped by the still-visible obstacle at once.
  EXPECT_EQ(suspensions, 2);
  const double box_face = 5.0 - 0.2;
  const testing::Run::Pose end = run.poseAt(9.0);
  // The chair's front (footprint) and the gap left to the box.
  const double chair_front = end.x + 0.55 + sim::RobotBody::kWheelchairLength;
  double stop_distance = 0.0;  // the visual estimate when the stop was raised
  for (const auto& o : run.obstacles) {
    if (o.stop) {
      stop_distance = o.distance;
      break;
    }
  }
  std::printf(
      "stopped at %.2f s: visual distance %.3f m at the stop, chair front %.3f m before "
      "the box at rest\n",
      suspended_at, stop_distance, box_face - chair_front);
  EXPECT_TRUE(run.contacts.empty());
  EXPECT_NEAR(stop_distance, 0.6, 0.04);  // 2.5 cm travelled per 10 Hz frame
  EXPECT_GT(box_face - chair_front, 0.4);
  EXPECT_LT(box_face - chair_front, 1.0);
}

}  // namespace
}  // namespace attendant::control
