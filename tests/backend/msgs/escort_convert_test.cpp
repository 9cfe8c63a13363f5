// Round trips of the escort messages through their protobuf schema and the
// topic registry's erased codec.
#include "backend/msgs/escort_convert.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "backend/msgs/topics.h"

namespace attendant::msg {
namespace {

template <typename T>
T roundTrip(const T& in) {
  typename ProtoOf<T>::type proto;
  toProto(in, &proto);
  typename ProtoOf<T>::type parsed;
  EXPECT_TRUE(parsed.ParseFromString(proto.SerializeAsString()));
  return fromProto(parsed);
}

TEST(EscortConvertTest, ParticleSetRoundTripsAndKeepsYawOnlyWhenGiven) {
  ParticleSet bar;
  bar.header = {Stamp::fromNanoseconds(123456789), "base_link"};
  bar.filter = "wheelchair_bar";
  bar.has_yaw = true;
  bar.particles = {{{0.6, -0.01, 0.0}, 0.05, 0.25}, {{0.62, 0.02, 0.0}, -0.1, 0.75}};
  bar.estimate = makeTransform({0.61, 0.0, 0.0}, 0.0, 0.0, 0.02);
  const ParticleSet out = roundTrip(bar);
  EXPECT_EQ(out.header.stamp, bar.header.stamp);
  EXPECT_EQ(out.filter, "wheelchair_bar");
  ASSERT_EQ(out.particles.size(), 2u);
  EXPECT_TRUE(out.has_yaw);
  EXPECT_NEAR(out.particles[1].yaw, -0.1, 1e-6);  // float on the wire
  EXPECT_NEAR(out.particles[1].weight, 0.75, 1e-6);
  EXPECT_NEAR(yawOf(out.estimate), 0.02, 1e-9);

  ParticleSet face = bar;
  face.has_yaw = false;
  face.particles[0].yaw = 0.0;
  face.particles[1].yaw = 0.0;
  EXPECT_FALSE(roundTrip(face).has_yaw);
}

TEST(EscortConvertTest, MismatchedParticleArraysAreRejectedByTheRegistryCodec) {
  ::attendant::ParticleSet proto;
  proto.add_x(1.0f);
  proto.add_y(1.0f);  // no z, no weight
  const TopicInfo* info = findTopic(topics::kFaceParticles.name);
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->decode(proto.SerializeAsString()), nullptr);
}

TEST(EscortConvertTest, GestureAndEstimatesRoundTrip) {
  Gesture g;
  g.kind = GestureKind::kTurnRight;
  g.raw = GestureKind::kRaiseHand;
  g.phi_deg = 97.5;
  g.hand = {1.1, -0.6, 1.2};
  g.points = {{1.0f, 0.1f, 1.2f}, {1.2f, -0.3f, 1.0f}};
  const Gesture gout = roundTrip(g);
  EXPECT_EQ(gout.kind, GestureKind::kTurnRight);
  EXPECT_EQ(gout.raw, GestureKind::kRaiseHand);
  EXPECT_DOUBLE_EQ(gout.phi_deg, 97.5);
  EXPECT_EQ(gout.hand, g.hand);
  ASSERT_EQ(gout.points.size(), 2u);
  EXPECT_EQ(gout.points[1], g.points[1]);
  EXPECT_STREQ(gestureKindName(GestureKind::kRaiseHand), "raise_hand");

  ObstacleEstimate o;
  o.found = o.stop = true;
  o.nearest = {2.1, 0.05, 0.3};
  o.distance = 0.5;
  o.points = 42;
  o.stop_distance = 0.6;
  const ObstacleEstimate oout = roundTrip(o);
  EXPECT_TRUE(oout.stop);
  EXPECT_EQ(oout.nearest, o.nearest);
  EXPECT_EQ(oout.points, 42u);

  WheelchairEstimate w;
  w.pose = {0.63, -0.01, 0.03};
  w.grip_bar = makeTransform({0.63, -0.01, 0.92}, 0, 0, 0.03);
  w.converged = true;
  w.confidence = 0.4;
  w.lines = 70;
  w.edges = {{{212.0f, 250.0f}, {431.0f, 253.0f}}, {{215.5f, 255.0f}, {216.0f, 330.25f}}};
  const WheelchairEstimate wout = roundTrip(w);
  EXPECT_DOUBLE_EQ(wout.pose.yaw, 0.03);
  EXPECT_NEAR(wout.grip_bar.translation().z(), 0.92, 1e-12);
  EXPECT_TRUE(wout.converged);
  EXPECT_EQ(wout.lines, 70u);
  ASSERT_EQ(wout.edges.size(), 2u);
  EXPECT_EQ(wout.edges[0].from, Eigen::Vector2f(212.0f, 250.0f));
  EXPECT_EQ(wout.edges[0].to, Eigen::Vector2f(431.0f, 253.0f));
  EXPECT_EQ(wout.edges[1].from, Eigen::Vector2f(215.5f, 255.0f));
  EXPECT_EQ(wout.edges[1].to, Eigen::Vector2f(216.0f, 330.25f));
  // Without edges (a recording from before they were published): none.
  w.edges.clear();
  EXPECT_TRUE(roundTrip(w).edges.empty());
  // Arrays of different lengths are rejected.
  ::attendant::WheelchairEstimate broken;
  toProto(w, &broken);
  broken.add_edge_u0(1.0f);
  EXPECT_THROW(fromProto(broken), std::invalid_argument);

  FaceEstimate f;
  f.found = true;
  f.looking_back = true;
  f.position = {1.0, 0.1, 1.25};
  f.weight_sum = 75.0;
  const FaceEstimate fout = roundTrip(f);
  EXPECT_TRUE(fout.looking_back);
  EXPECT_DOUBLE_EQ(fout.weight_sum, 75.0);
}

TEST(EscortConvertTest, GaitStateRoundTrips) {
  GaitState s;
  s.header.frame_id = "odom";
  s.walking = true;
  s.single_support = true;
  s.support = GaitState::Support::kRight;
  s.step_index = 7;
  s.left_foot = {true, {0.3, 0.095, 0.0}, -1};
  s.footsteps = {{true, {0.7, 0.095, 0.0}, 8}, {false, {0.9, -0.095, 0.0}, 9}};
  s.zmp_reference = {0.5, -0.09};
  s.push_offset = {0.047, 0.0};
  s.hand_force = 30.0;
  s.motion = "forward";
  s.commanded_linear = 0.25;
  const GaitState out = roundTrip(s);
  EXPECT_TRUE(out.single_support);
  EXPECT_EQ(out.support, GaitState::Support::kRight);
  EXPECT_EQ(out.step_index, 7);
  ASSERT_EQ(out.footsteps.size(), 2u);
  EXPECT_FALSE(out.footsteps[1].left);
  EXPECT_EQ(out.footsteps[1].index, 9);
  EXPECT_DOUBLE_EQ(out.footsteps[1].pose.x, 0.9);
  EXPECT_EQ(out.zmp_reference, s.zmp_reference);
  EXPECT_EQ(out.motion, "forward");
  EXPECT_EQ(findTopic(topics::kGaitState.name)->schema_name, "attendant.GaitState");
  EXPECT_FALSE(findTopic(topics::kWheelchairParticles.name)->heavy);
}

}  // namespace
}  // namespace attendant::msg
