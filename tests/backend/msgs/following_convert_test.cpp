// Round trip of the following state through its protobuf schema: the goal
// (where the robot is trying to get to) and the steer point are separate
// fields.
#include "backend/msgs/following_convert.h"

#include <gtest/gtest.h>

namespace attendant::msg {
namespace {

TEST(FollowingConvertTest, FollowStateKeepsTheGoalAndTheSteerPointApart) {
  FollowState state;
  state.header.stamp = Stamp::fromSeconds(12.5);
  state.state = FollowState::State::kFollowing;
  state.target_track_id = 4;
  state.goal_x = 1.2;
  state.goal_y = -0.4;
  state.steer_x = 2.9;
  state.steer_y = -0.1;
  state.target_x = 3.0;
  state.target_y = 0.0;
  state.search_phase = "";
  ::attendant::FollowState proto;
  toProto(state, &proto);
  ::attendant::FollowState parsed;
  ASSERT_TRUE(parsed.ParseFromString(proto.SerializeAsString()));
  const FollowState back = fromProto(parsed);
  EXPECT_EQ(back.header.stamp, state.header.stamp);
  EXPECT_EQ(back.state, FollowState::State::kFollowing);
  EXPECT_DOUBLE_EQ(back.goal_x, 1.2);
  EXPECT_DOUBLE_EQ(back.goal_y, -0.4);
  EXPECT_DOUBLE_EQ(back.steer_x, 2.9);
  EXPECT_DOUBLE_EQ(back.steer_y, -0.1);
  EXPECT_DOUBLE_EQ(back.target_x, 3.0);
}

}  // namespace
}  // namespace attendant::msg
