#include "backend/control/following/follow_state_machine.h"

#include <gtest/gtest.h>

namespace attendant::control {
namespace {

using K = FollowStateKind;
constexpr auto kFollowMe = ::attendant::Command_Kind_FOLLOW_ME;
constexpr auto kStopFollowing = ::attendant::Command_Kind_STOP_FOLLOWING;
constexpr auto kSearch = ::attendant::Command_Kind_SEARCH;
constexpr auto kGoForward = ::attendant::Command_Kind_GO_FORWARD;

FollowInputs at(double t, bool bound = false, bool seen = false) {
  FollowInputs in;
  in.t = t;
  in.user_bound = bound;
  in.has_last_seen = seen;
  return in;
}

TEST(FollowStateMachine, FollowMeWaitsForTheUserThenFollows) {
  FollowStateMachine machine;
  auto outcome = machine.handleCommand(kFollowMe, at(1.0));
  EXPECT_TRUE(outcome.accepted);
  EXPECT_EQ(machine.state(), K::kTracking);
  EXPECT_FALSE(machine.update(at(1.5)));
  auto transition = machine.update(at(2.0, true, true));
  ASSERT_TRUE(transition);
  EXPECT_EQ(transition->to, K::kFollowing);
  EXPECT_EQ(machine.state(), K::kFollowing);
}

TEST(FollowStateMachine, FollowMeWithTheUserKnownFollowsAtOnce) {
  FollowStateMachine machine;
  EXPECT_TRUE(machine.handleCommand(kFollowMe, at(0.0, true, true)).accepted);
  EXPECT_EQ(machine.state(), K::kFollowing);
}

TEST(FollowStateMachine, RefusalsNameTheReason) {
  FollowStateMachine machine;
  auto stop = machine.handleCommand(kStopFollowing, at(0.0));
  EXPECT_FALSE(stop.accepted);
  EXPECT_EQ(stop.reason, "not following");
  auto search = machine.handleCommand(kSearch, at(0.0));
  EXPECT_FALSE(search.accepted);
  EXPECT_NE(search.reason.find("FOLLOW_ME"), std::string::npos);
  auto forward = machine.handleCommand(kGoForward, at(0.0));
  EXPECT_FALSE(forward.accepted);
  EXPECT_EQ(forward.reason, "GO_FORWARD is not a following command");
  ASSERT_TRUE(machine.handleCommand(kFollowMe, at(0.0)).accepted);
  auto again = machine.handleCommand(kFollowMe, at(0.1));
  EXPECT_FALSE(again.accepted);
  EXPECT_EQ(again.reason, "already waiting for the user");
  auto unseen = machine.handleCommand(kSearch, at(0.2));
  EXPECT_FALSE(unseen.accepted);
  EXPECT_EQ(unseen.reason, "the user has not been seen yet");
  EXPECT_EQ(machine.state(), K::kTracking);
}

TEST(FollowStateMachine, LostThenSearchThenReacquired) {
  FollowSearchOptions options;
  options.lost_pause = 0.5;
  FollowStateMachine machine(options);
  ASSERT_TRUE(machine.handleCommand(kFollowMe, at(0.0, true, true)).accepted);
  auto lost = machine.update(at(1.0, false, true));
  ASSERT_TRUE(lost);
  EXPECT_EQ(lost->to, K::kLost);
  EXPECT_EQ(lost->speech, "target lost");
  EXPECT_EQ(lost->event, "target_lost");
  EXPECT_FALSE(machine.update(at(1.2, false, true)));
  auto search = machine.update(at(1.6, false, true));
  ASSERT_TRUE(search);
  EXPECT_EQ(search->to, K::kSearching);
  EXPECT_EQ(machine.searchPhase(), SearchPhase::kDrive);
  auto found = machine.update(at(3.0, true, true));
  ASSERT_TRUE(found);
  EXPECT_EQ(found->to, K::kFollowing);
  EXPECT_EQ(found->speech, "found you");
  EXPECT_EQ(found->event, "user_reacquired");
}

TEST(FollowStateMachine, SearchDrivesTurnsWaitsAndGivesUp) {
  FollowSearchOptions options;
  options.lost_pause = 0.0;
  options.turn_angle = 3.0;
  options.wait = 2.0;
  FollowStateMachine machine(options);
  ASSERT_TRUE(machine.handleCommand(kFollowMe, at(0.0, true, true)).accepted);
  ASSERT_TRUE(machine.update(at(1.0, false, true)));  // lost
  ASSERT_TRUE(machine.update(at(1.0, false, true)));  // searching
  FollowInputs in = at(2.0, false, true);
  in.goal_reached = true;
  EXPECT_FALSE(machine.update(in));
  EXPECT_EQ(machine.searchPhase(), SearchPhase::kTurn);
  in.t = 3.0;
  in.turned = 3.1;
  EXPECT_FALSE(machine.update(in));
  EXPECT_EQ(machine.searchPhase(), SearchPhase::kWait);
  in.t = 4.5;
  EXPECT_FALSE(machine.update(in));
  in.t = 5.1;
  auto gave_up = machine.update(in);
  ASSERT_TRUE(gave_up);
  EXPECT_EQ(gave_up->to, K::kTracking);
  EXPECT_EQ(machine.state(), K::kTracking);
}

// The drive to the last position seen must not wait for ever behind a
// safety stop (a door jamb or a person in the way): it turns to look.
TEST(FollowStateMachine, SearchDriveBlockedBySafetyStopTurnsAfterTimeout) {
  FollowSearchOptions options;
  options.lost_pause = 0.0;
  options.blocked_timeout = 2.0;
  FollowStateMachine machine(options);
  ASSERT_TRUE(machine.handleCommand(kFollowMe, at(0.0, true, true)).accepted);
  ASSERT_TRUE(machine.update(at(1.0, false, true)));  // lost
  ASSERT_TRUE(machine.update(at(1.0, false, true)));  // searching
  FollowInputs in = at(2.0, false, true);
  in.drive_blocked = true;
  EXPECT_FALSE(machine.update(in));
  in.t = 3.5;
  in.drive_blocked = false;  // the way cleared for a moment: the blocked time restarts
  EXPECT_FALSE(machine.update(in));
  in.drive_blocked = true;
  in.t = 4.0;
  EXPECT_FALSE(machine.update(in));
  in.t = 5.9;
  EXPECT_FALSE(machine.update(in));
  EXPECT_EQ(machine.searchPhase(), SearchPhase::kDrive);
  in.t = 6.0;
  EXPECT_FALSE(machine.update(in));
  EXPECT_EQ(machine.searchPhase(), SearchPhase::kTurn);
}

TEST(FollowStateMachine, SearchCommandAndStopFollowing) {
  FollowStateMachine machine;
  ASSERT_TRUE(machine.handleCommand(kFollowMe, at(0.0, true, true)).accepted);
  auto search = machine.handleCommand(kSearch, at(1.0, true, true));
  EXPECT_TRUE(search.accepted);
  EXPECT_EQ(machine.state(), K::kSearching);
  EXPECT_FALSE(machine.handleCommand(kSearch, at(1.1, true, true)).accepted);
  auto stop = machine.handleCommand(kStopFollowing, at(1.2, true, true));
  EXPECT_TRUE(stop.accepted);
  EXPECT_EQ(machine.state(), K::kIdle);
  const auto allowed = machine.allowedCommands(at(1.3));
  ASSERT_FALSE(allowed.empty());
  EXPECT_EQ(allowed.front(), kFollowMe);
}

}  // namespace
}  // namespace attendant::control
