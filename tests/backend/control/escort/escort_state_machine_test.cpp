#include "backend/control/escort/escort_state_machine.h"

#include <gtest/gtest.h>

namespace attendant::control {
namespace {

constexpr auto kForward = ::attendant::Command_Kind_GO_FORWARD;
constexpr auto kBackward = ::attendant::Command_Kind_GO_BACKWARD;
constexpr auto kRight = ::attendant::Command_Kind_TURN_RIGHT;
constexpr auto kStop = ::attendant::Command_Kind_STOP;
constexpr auto kEmergency = ::attendant::Command_Kind_EMERGENCY_STOP;
constexpr auto kLeave = ::attendant::Command_Kind_LEAVE_WHEELCHAIR;
constexpr auto kReturn = ::attendant::Command_Kind_RETURN_TO_WHEELCHAIR;
constexpr auto kHandOver = ::attendant::Command_Kind_HAND_OVER;
constexpr auto kFollow = ::attendant::Command_Kind_FOLLOW_ME;

TEST(EscortStateMachineTest, ExperimentVIBSequence) {
  EscortStateMachine machine;
  EXPECT_EQ(machine.state(), EscortState::kWaiting);
  auto go = machine.handleCommand(kForward);
  ASSERT_TRUE(go.accepted);
  ASSERT_TRUE(go.transition);
  EXPECT_EQ(go.transition->speech, "Going forward.");
  EXPECT_TRUE(machine.consumeRelearnRequest());
  EXPECT_GT(machine.motion(0.25, 0.25).linear, 0.0);

  auto rough = machine.handleEvent(EscortEvent::kCollision);
  ASSERT_TRUE(rough);
  EXPECT_EQ(machine.state(), EscortState::kSuspended);
  EXPECT_EQ(machine.motion(0.25, 0.25).linear, 0.0);

  ASSERT_TRUE(machine.handleCommand(kForward).accepted);  // resume on the rough terrain
  EXPECT_TRUE(machine.consumeRelearnRequest());           // ... and learn it as normal
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kObstacleAhead));
  EXPECT_EQ(machine.reason(), "obstacle ahead");
  ASSERT_TRUE(machine.handleCommand(kBackward).accepted);
  EXPECT_LT(machine.motion(0.25, 0.25).linear, 0.0);
  // Backing up, an obstacle ahead does not stop the robot; a raised hand does.
  EXPECT_FALSE(machine.handleEvent(EscortEvent::kObstacleAhead));
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kStopGesture));
  ASSERT_TRUE(machine.handleCommand(kRight).accepted);
  EXPECT_EQ(machine.state(), EscortState::kTurningRight);
  EXPECT_LT(machine.motion(0.25, 0.25).angular, 0.0);
}

TEST(EscortStateMachineTest, RefusesWithAReason) {
  EscortStateMachine machine;
  auto follow = machine.handleCommand(kFollow);
  EXPECT_FALSE(follow.accepted);
  EXPECT_NE(follow.reason.find("following instruction"), std::string::npos);
  auto hand = machine.handleCommand(kHandOver);
  EXPECT_FALSE(hand.accepted);
  EXPECT_NE(hand.reason.find("waiting_for_instruction"), std::string::npos);
  ASSERT_TRUE(machine.handleCommand(kForward).accepted);
  EXPECT_FALSE(machine.handleCommand(kLeave).accepted);  // only when stopped
  const auto again = machine.handleCommand(kForward);
  EXPECT_TRUE(again.accepted);
  EXPECT_FALSE(again.transition);  // already going forward
}

TEST(EscortStateMachineTest, StopsAreAlwaysAccepted) {
  EscortStateMachine machine;
  ASSERT_TRUE(machine.handleCommand(kLeave).accepted);
  EXPECT_TRUE(machine.holdingBar());  // still at the bar until the user points
  ASSERT_TRUE(machine.handleCommand(kRight).accepted);
  EXPECT_FALSE(machine.holdingBar());
  EXPECT_TRUE(machine.handleCommand(kEmergency).accepted);
  EXPECT_EQ(machine.state(), EscortState::kSuspended);
  // Away from the chair and stopped: pushing makes no sense, returning does.
  EXPECT_FALSE(machine.handleCommand(kForward).accepted);
  EXPECT_TRUE(machine.handleCommand(kReturn).accepted);
  EXPECT_TRUE(machine.handleCommand(kStop).accepted);
}

TEST(EscortStateMachineTest, ExperimentVIAPickAndHandOver) {
  EscortStateMachine machine;
  ASSERT_TRUE(machine.handleCommand(kLeave).accepted);
  EXPECT_EQ(machine.state(), EscortState::kWaitingForPointing);
  // While waiting for the pointing, a pointing direction is the answer, not a turn.
  ASSERT_TRUE(machine.handleCommand(kRight).accepted);
  EXPECT_EQ(machine.state(), EscortState::kWalkingToObject);
  EXPECT_EQ(machine.reason(), "pointed TURN_RIGHT");
  EXPECT_FALSE(machine.handleEvent(EscortEvent::kGrasped));  // not in this state
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kArrivedAtObject));
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kObjectPicked));
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kArrivedAtChair));
  EXPECT_EQ(machine.state(), EscortState::kRecognisingBar);
  // Found, but out of the hands' reach: step up to it and look again.
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kBarMisaligned));
  EXPECT_EQ(machine.state(), EscortState::kReturning);
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kArrivedAtChair));
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kBarRecognised));
  // A missed grasp looks at the bar again.
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kGraspFailed));
  EXPECT_EQ(machine.state(), EscortState::kRecognisingBar);
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kBarRecognised));
  auto grasped = machine.handleEvent(EscortEvent::kGrasped);
  ASSERT_TRUE(grasped);
  EXPECT_EQ(machine.state(), EscortState::kWaitingForFace);
  EXPECT_TRUE(machine.holdingBar());
  auto handed = machine.handleEvent(EscortEvent::kFaceFound);
  ASSERT_TRUE(handed);
  EXPECT_EQ(handed->speech, "Here you are.");
  EXPECT_EQ(machine.state(), EscortState::kWaiting);
  EXPECT_TRUE(machine.handleCommand(kLeave).accepted);  // free hands again
}

TEST(EscortStateMachineTest, FetchingCanBeCancelledOrFailWithAReason) {
  EscortStateMachine machine;
  ASSERT_TRUE(machine.handleCommand(kLeave).accepted);
  // Nothing pointed at yet: Return cancels, the hands never left the bar.
  ASSERT_TRUE(machine.handleCommand(::attendant::Command_Kind_RETURN_TO_WHEELCHAIR).accepted);
  EXPECT_EQ(machine.state(), EscortState::kWaiting);
  EXPECT_EQ(machine.reason(), "fetch cancelled");

  ASSERT_TRUE(machine.handleCommand(kLeave).accepted);
  ASSERT_TRUE(machine.handleCommand(kForward).accepted);
  auto lost = machine.handleEvent(EscortEvent::kObjectNotFound);
  ASSERT_TRUE(lost);
  EXPECT_EQ(machine.state(), EscortState::kSuspended);
  EXPECT_EQ(machine.reason(), "object not found");
  EXPECT_FALSE(machine.handleCommand(kForward).accepted);  // away: no pushing
  ASSERT_TRUE(machine.handleCommand(::attendant::Command_Kind_RETURN_TO_WHEELCHAIR).accepted);
  EXPECT_EQ(machine.state(), EscortState::kReturning);

  // Three missed grasps in a row: the robot asks for help.
  ASSERT_TRUE(machine.handleEvent(EscortEvent::kArrivedAtChair));
  for (int attempt = 1; attempt <= kMaxGraspAttempts; ++attempt) {
    ASSERT_TRUE(machine.handleEvent(EscortEvent::kBarRecognised));
    ASSERT_TRUE(machine.handleEvent(EscortEvent::kGraspFailed));
  }
  EXPECT_EQ(machine.state(), EscortState::kSuspended);
  EXPECT_EQ(machine.reason(), "could not grasp the grip bar");
}

TEST(EscortStateMachineTest, AllowedCommandsMatchWhatIsAccepted) {
  EscortStateMachine machine;
  for (int k = 1; k <= 12; ++k) {
    EscortStateMachine probe = machine;
    const auto kind = static_cast<msg::CommandKind>(k);
    const auto allowed = machine.allowedCommands();
    const bool listed = std::find(allowed.begin(), allowed.end(), kind) != allowed.end();
    EXPECT_EQ(probe.handleCommand(kind).accepted, listed) << msg::commandKindName(kind);
  }
}

}  // namespace
}  // namespace attendant::control
