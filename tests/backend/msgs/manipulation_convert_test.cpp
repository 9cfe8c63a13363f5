// Round trips of the arm and object messages through their protobuf schema
// and the topic registry's erased codec.
#include "backend/msgs/manipulation_convert.h"

#include <gtest/gtest.h>

#include "backend/msgs/manipulation_topics.h"

namespace attendant::msg {
namespace {

template <typename T>
T roundTripThroughRegistry(const T& in, std::string_view topic) {
  const TopicInfo* info = findTopic(topic);
  EXPECT_NE(info, nullptr) << topic;
  const std::string bytes = info->encode(&in);
  return *std::static_pointer_cast<const T>(info->decode(bytes));
}

TEST(ManipulationConvertTest, ArmCommandAndStateRoundTrip) {
  ArmCommand command;
  command.header.stamp = Stamp::fromNanoseconds(42);
  command.id = 7;
  command.action = ArmAction::kGraspBar;
  command.target = {0.5, -0.1, 0.1};
  command.bar = {0.63, 0.01, -0.02};
  const ArmCommand c = roundTripThroughRegistry(command, topics::kArmCommand.name);
  EXPECT_EQ(c.header.stamp, command.header.stamp);
  EXPECT_EQ(c.id, 7u);
  EXPECT_EQ(c.action, ArmAction::kGraspBar);
  EXPECT_DOUBLE_EQ(c.target.y(), -0.1);
  EXPECT_DOUBLE_EQ(c.bar.yaw, -0.02);

  ArmState state;
  state.holding_bar = true;
  state.busy = true;
  state.last_command_id = 7;
  state.last_result = "holding the bar";
  const ArmState s = roundTripThroughRegistry(state, topics::kArmState.name);
  EXPECT_TRUE(s.holding_bar);
  EXPECT_FALSE(s.holding_object);
  EXPECT_TRUE(s.busy);
  EXPECT_EQ(s.last_result, "holding the bar");
  EXPECT_EQ(findTopic(topics::kArmState.name)->role, TopicRole::kSensor);
  EXPECT_EQ(findTopic(topics::kArmCommand.name)->role, TopicRole::kActuation);
}

TEST(ManipulationConvertTest, AnUnknownArmActionFromANewerPeerDoesNothing) {
  ::attendant::ArmCommand proto;
  proto.set_action(static_cast<::attendant::ArmCommand_Action>(99));
  EXPECT_EQ(fromProto(proto).action, ArmAction::kNone);
  EXPECT_STREQ(armActionName(ArmAction::kHandOver), "hand_over");
}

TEST(ManipulationConvertTest, DetectedObjectsRoundTrip) {
  DetectedObjects objects;
  objects.header = {Stamp::fromNanoseconds(5), "base_link"};
  objects.objects.push_back({{2.2, -0.3, 0.12}, {0.06, 0.07, 0.2}, 40});
  objects.candidate_points = 900;
  const DetectedObjects o = roundTripThroughRegistry(objects, topics::kObjects.name);
  ASSERT_EQ(o.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(o.objects[0].centroid.x(), 2.2);
  EXPECT_DOUBLE_EQ(o.objects[0].size.z(), 0.2);
  EXPECT_EQ(o.objects[0].points, 40u);
  EXPECT_EQ(o.candidate_points, 900u);
  EXPECT_EQ(o.header.frame_id, "base_link");
}

}  // namespace
}  // namespace attendant::msg
