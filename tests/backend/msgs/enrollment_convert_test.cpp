// Round trips of the enrollment status and of a command's argument through
// their protobuf schema; an out-of-range state is rejected by the registry's
// erased codec.
#include "backend/msgs/enrollment_convert.h"

#include <gtest/gtest.h>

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

TEST(EnrollmentConvertTest, StatusRoundTrips) {
  EnrollmentStatus in;
  in.header.stamp = Stamp::fromSeconds(2.5);
  in.state = EnrollmentStatus::State::kDone;
  in.command_id = 12;
  in.person = "carol";
  in.body_id = 3;
  in.frames_seen = 30;
  in.frames_target = 30;
  in.frames_rejected = 4;
  in.last_rejection = "hip at 3.80 m, outside the distance band";
  in.face_samples = 9;
  in.skeleton_samples = 26;
  in.face_far = 0.01;
  in.face_frr = 0.25;
  in.body_far = 0.02;
  in.body_frr = 0.125;
  in.user_id = 5;
  in.detail = "enrolled";
  const EnrollmentStatus out = roundTrip(in);
  EXPECT_EQ(out.header.stamp, in.header.stamp);
  EXPECT_EQ(out.state, in.state);
  EXPECT_EQ(out.command_id, 12u);
  EXPECT_EQ(out.person, "carol");
  EXPECT_EQ(out.body_id, 3u);
  EXPECT_EQ(out.frames_seen, 30);
  EXPECT_EQ(out.frames_target, 30);
  EXPECT_EQ(out.frames_rejected, 4);
  EXPECT_EQ(out.last_rejection, in.last_rejection);
  EXPECT_EQ(out.face_samples, 9);
  EXPECT_EQ(out.skeleton_samples, 26);
  EXPECT_DOUBLE_EQ(out.face_far, 0.01);
  EXPECT_DOUBLE_EQ(out.face_frr, 0.25);
  EXPECT_DOUBLE_EQ(out.body_far, 0.02);
  EXPECT_DOUBLE_EQ(out.body_frr, 0.125);
  EXPECT_EQ(out.user_id, 5);
  EXPECT_EQ(out.detail, "enrolled");
  EXPECT_STREQ(enrollmentStateName(out.state), "DONE");
}

TEST(EnrollmentConvertTest, ValidationScoresRoundTrip) {
  EnrollmentStatus in;
  in.state = EnrollmentStatus::State::kDone;
  in.face_scores.genuine = {0.12, 0.3, 0.41};
  in.face_scores.impostor = {0.55, 0.7};
  in.face_scores.threshold = 0.42;
  in.face_scores.accept_below = true;
  in.body_scores.genuine = {0.9};
  for (int i = 0; i < static_cast<int>(ValidationScores::kMaxValidationScores); ++i) {
    in.body_scores.impostor.push_back(i / 256.0);
  }
  in.body_scores.threshold = 0.5;
  const EnrollmentStatus out = roundTrip(in);
  EXPECT_EQ(out.face_scores.genuine, in.face_scores.genuine);
  EXPECT_EQ(out.face_scores.impostor, in.face_scores.impostor);
  EXPECT_DOUBLE_EQ(out.face_scores.threshold, 0.42);
  EXPECT_TRUE(out.face_scores.accept_below);
  EXPECT_EQ(out.body_scores.genuine, in.body_scores.genuine);
  EXPECT_EQ(out.body_scores.impostor, in.body_scores.impostor);
  EXPECT_DOUBLE_EQ(out.body_scores.threshold, 0.5);
  EXPECT_FALSE(out.body_scores.accept_below);
  // A status without scores (capturing) stays without.
  EXPECT_TRUE(roundTrip(EnrollmentStatus{}).face_scores.genuine.empty());
}

TEST(EnrollmentConvertTest, UnknownStateIsRejectedByTheRegistryCodec) {
  ::attendant::EnrollmentStatus proto;
  proto.set_state(static_cast<::attendant::EnrollmentStatus_State>(9));
  const TopicInfo* info = findTopic(topics::kEnrollmentStatus.name);
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->decode(proto.SerializeAsString()), nullptr);
  proto.set_state(::attendant::EnrollmentStatus_State_CAPTURING);
  EXPECT_NE(info->decode(proto.SerializeAsString()), nullptr);
}

TEST(EnrollmentConvertTest, CommandArgumentRoundTripsAndEnrollmentKindsAreNamed) {
  CommandKind kind;
  ASSERT_TRUE(parseCommandKind("ENROLL_START", &kind));
  EXPECT_TRUE(isEnrollmentCommand(kind));
  EXPECT_FALSE(isEnrollmentCommand(::attendant::Command_Kind_FOLLOW_ME));
  Command command{3,      Stamp::fromSeconds(1), kind, ::attendant::Command_Source_REMOTE, "remote",
                  "carol"};
  const Command back = roundTrip(command);
  EXPECT_EQ(back.kind, ::attendant::Command_Kind_ENROLL_START);
  EXPECT_EQ(back.argument, "carol");
  EXPECT_EQ(commandKindName(::attendant::Command_Kind_ENROLL_DELETE), "ENROLL_DELETE");
}

}  // namespace
}  // namespace attendant::msg
