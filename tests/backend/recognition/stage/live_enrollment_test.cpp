// ENROLL_START / ENROLL_CANCEL / ENROLL_DELETE through the same /command
// queue the consoles use, answered by the recognition stage: the capture's
// status progression, exactly one reply per command, the user in the store
// and recognition with the new model from its swap point on; a cancelled
// capture stores nothing; unknown ids and a missing store are refused with
// a reason. The training worker and the face path have tests of their own
// (live_enrollment_training_test.cpp, live_enrollment_face_test.cpp).
#include "backend/recognition/stage/live_enrollment.h"

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <vector>

#include "backend/recognition/enrollment/enrollment_store.h"
#include "tests/backend/recognition/stage/enrollment_run.h"

namespace attendant::recognition {
namespace {

using State = msg::EnrollmentStatus::State;
using ::attendant::testing::scratchDir;
using testing::EnrollmentRun;
using testing::expectOneReplyEach;
using testing::personsScored;

constexpr auto kStart = ::attendant::Command_Kind_ENROLL_START;
constexpr auto kCancel = ::attendant::Command_Kind_ENROLL_CANCEL;
constexpr auto kDelete = ::attendant::Command_Kind_ENROLL_DELETE;
constexpr int kCaptureFrames = 30;
// Source time from the capture's end to the model swap: short, since
// follow_short's user walks off while nobody is recognised.
constexpr double kSwapDelay = 0.5;

EnrollmentRun followShort(const std::string& store_path) {
  return EnrollmentRun("follow_short.yaml", store_path,
                       {"enrollment.capture_frames=" + std::to_string(kCaptureFrames),
                        "enrollment.model_swap_delay=" + std::to_string(kSwapDelay)});
}

TEST(LiveEnrollment, EnrollsTheUserInFrontOfTheCameraStoresAndRecognisesHer) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  const std::string store_path = scratchDir("live_enrollment_enroll") + "/users.db";
  EnrollmentRun run = followShort(store_path);
  ASSERT_TRUE(run.backend) << run.error;
  run.stepUntil(0.5, [] { return false; });
  // The store is empty: no model, no modality scores yet.
  EXPECT_EQ(personsScored(run.rec.scores), 0);

  const std::uint64_t start = run.send(kStart, "  carol ");
  ASSERT_TRUE(run.stepUntil(8.0, [&] { return run.settled(); }))
      << "no DONE/FAILED; last state " << msg::enrollmentStateName(run.lastState());
  const auto& status = run.rec.status;
  ASSERT_EQ(run.lastState(), State::kDone) << status.back().detail;

  ASSERT_EQ(run.rec.replies.count(start), 1u);
  const msg::CommandReply& reply = run.rec.replies.at(start).front();
  EXPECT_TRUE(reply.accepted) << reply.reason;
  EXPECT_EQ(reply.state_after, "CAPTURING");

  // CAPTURING for each frame (seen counting up), then TRAINING, then DONE.
  ASSERT_GE(status.size(), static_cast<std::size_t>(kCaptureFrames) + 2);
  EXPECT_EQ(status.front().state, State::kCapturing);
  EXPECT_EQ(status.front().frames_seen, 0);
  EXPECT_EQ(status.front().command_id, start);
  EXPECT_EQ(status.front().person, "carol");
  int seen = 0;
  for (std::size_t i = 0; i + 2 < status.size(); ++i) {
    EXPECT_EQ(status[i].state, State::kCapturing) << i;
    EXPECT_GE(status[i].frames_seen, seen) << i;
    seen = status[i].frames_seen;
  }
  const msg::EnrollmentStatus& training = status[status.size() - 2];
  const msg::EnrollmentStatus& done = status.back();
  EXPECT_EQ(training.state, State::kTraining);
  EXPECT_EQ(training.frames_seen, kCaptureFrames);
  // Trained off the stage's thread, swapped in at the first step at or
  // after the capture's end + the swap delay, whatever the training took.
  const double swap_after = (done.header.stamp - training.header.stamp).toSeconds();
  EXPECT_GE(swap_after, kSwapDelay);
  EXPECT_LT(swap_after, kSwapDelay + run.backend->tick().toSeconds() + 1e-9);
  EXPECT_EQ(done.frames_seen, kCaptureFrames);
  EXPECT_NE(done.body_id, 0u);
  // follow_short's user stands with her back to the robot (she is to be
  // followed): no face samples, the body and the dress carry the model.
  EXPECT_EQ(done.face_samples, 0) << done.detail;
  EXPECT_GT(done.skeleton_samples, kCaptureFrames / 2) << done.detail;
  EXPECT_LT(done.frames_rejected, kCaptureFrames / 2) << done.last_rejection;
  EXPECT_GT(done.user_id, 0);
  EXPECT_LE(done.body_far, 0.1) << done.detail;
  std::cout << "enrollment: " << done.detail << " at t=" << done.header.stamp.toSeconds() << " s\n";

  {
    auto store = EnrollmentStore::open(store_path);
    ASSERT_TRUE(store.isOk()) << store.status().toString();
    auto users = store.value()->listUsers();
    ASSERT_TRUE(users.isOk());
    ASSERT_EQ(users.value().size(), 1u);
    EXPECT_EQ(users.value()[0].name, "carol");
    EXPECT_EQ(users.value()[0].id, done.user_id);
    EXPECT_EQ(users.value()[0].face_samples, done.face_samples);
    EXPECT_EQ(users.value()[0].skeleton_samples, done.skeleton_samples);
    EXPECT_TRUE(users.value()[0].consent);
    auto models = store.value()->loadModels("carol");
    ASSERT_TRUE(models.isOk());
    ASSERT_EQ(models.value().size(), 1u);
    EXPECT_FALSE(models.value()[0].blob.empty());
  }

  // Recognition scores with the new model from the swap: the enrolled body is accepted
  // within a second.
  const std::size_t fusion_before = run.rec.fusion.size();
  run.stepUntil(1.0, [] { return false; });
  int accepted = 0;
  int frames = 0;
  for (std::size_t i = fusion_before; i < run.rec.fusion.size(); ++i) {
    for (const auto& p : run.rec.fusion[i].people) {
      if (p.body_id != done.body_id) continue;
      ++frames;
      accepted += p.accepted ? 1 : 0;
    }
  }
  std::cout << "after enrollment: body " << done.body_id << " accepted in " << accepted << " of "
            << frames << " frames\n";
  EXPECT_GT(personsScored(run.rec.scores), 0);
  EXPECT_GT(frames, 5);
  EXPECT_GT(accepted, frames / 2) << accepted << " of " << frames;

  // Deleting her removes her from the store and from recognition.
  const std::uint64_t remove = run.send(kDelete, std::to_string(done.user_id));
  run.stepUntil(0.2, [] { return false; });
  ASSERT_EQ(run.rec.replies.count(remove), 1u);
  EXPECT_TRUE(run.rec.replies.at(remove).front().accepted)
      << run.rec.replies.at(remove).front().reason;
  const std::size_t scores_after_delete = run.rec.scores.size();
  run.stepUntil(0.3, [] { return false; });
  std::vector<msg::ModalityScores> later(run.rec.scores.begin() + scores_after_delete,
                                         run.rec.scores.end());
  EXPECT_FALSE(later.empty());
  EXPECT_EQ(personsScored(later), 0);
  {
    auto store = EnrollmentStore::open(store_path);
    ASSERT_TRUE(store.isOk());
    EXPECT_TRUE(store.value()->listUsers().value().empty());
  }
  expectOneReplyEach(run.rec);
}

TEST(LiveEnrollment, CancelMidCaptureStoresNothing) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  const std::string store_path = scratchDir("live_enrollment_cancel") + "/users.db";
  EnrollmentRun run = followShort(store_path);
  ASSERT_TRUE(run.backend) << run.error;
  const std::uint64_t start = run.send(kStart, "dave");
  ASSERT_TRUE(run.stepUntil(
      3.0, [&] { return !run.rec.status.empty() && run.rec.status.back().frames_seen >= 5; }));
  const std::uint64_t again = run.send(kStart, "erin");
  const std::uint64_t cancel = run.send(kCancel, "");
  run.stepUntil(0.2, [] { return false; });
  ASSERT_EQ(run.rec.replies.count(again), 1u);
  const msg::CommandReply& refused = run.rec.replies.at(again).front();
  EXPECT_FALSE(refused.accepted);
  EXPECT_NE(refused.reason.find("already enrolling 'dave'"), std::string::npos) << refused.reason;
  ASSERT_EQ(run.rec.replies.count(cancel), 1u);
  EXPECT_TRUE(run.rec.replies.at(cancel).front().accepted);
  EXPECT_EQ(run.rec.replies.at(cancel).front().state_after, "IDLE");
  EXPECT_EQ(run.lastState(), State::kIdle);

  // Nothing more is captured, nothing trained, nothing stored.
  const std::size_t count = run.rec.status.size();
  run.stepUntil(3.0, [] { return false; });
  EXPECT_EQ(run.rec.status.size(), count);
  EXPECT_EQ(personsScored(run.rec.scores), 0);
  const std::uint64_t cancel_again = run.send(kCancel, "");
  run.stepUntil(0.1, [] { return false; });
  ASSERT_EQ(run.rec.replies.count(cancel_again), 1u);
  EXPECT_FALSE(run.rec.replies.at(cancel_again).front().accepted);
  auto store = EnrollmentStore::open(store_path);
  ASSERT_TRUE(store.isOk());
  EXPECT_TRUE(store.value()->listUsers().value().empty());
  EXPECT_EQ(run.rec.replies.count(start), 1u);
  expectOneReplyEach(run.rec);
}

TEST(LiveEnrollment, DeleteOfAnUnknownIdIsRefusedWithAReason) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  EnrollmentRun run = followShort(scratchDir("live_enrollment_delete") + "/users.db");
  ASSERT_TRUE(run.backend) << run.error;
  const std::uint64_t unknown = run.send(kDelete, "42");
  const std::uint64_t empty = run.send(kDelete, "");
  const std::uint64_t nameless = run.send(kStart, "");
  run.stepUntil(0.2, [] { return false; });
  for (std::uint64_t id : {unknown, empty, nameless}) {
    ASSERT_EQ(run.rec.replies.count(id), 1u) << id;
    EXPECT_FALSE(run.rec.replies.at(id).front().accepted);
  }
  EXPECT_NE(run.rec.replies.at(unknown).front().reason.find("no user '42'"), std::string::npos)
      << run.rec.replies.at(unknown).front().reason;
  EXPECT_NE(run.rec.replies.at(empty).front().reason.find("needs the user's id"),
            std::string::npos);
  EXPECT_NE(run.rec.replies.at(nameless).front().reason.find("needs the person's name"),
            std::string::npos);
  expectOneReplyEach(run.rec);
}

// The console's click on a person sends NAME|body=ID: that skeleton is
// captured, not the one nearest the camera's axis; a bad id is refused.
TEST(LiveEnrollment, EnrollsThePickedBodyAndRefusesABadBodyId) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  EnrollmentRun run = followShort(scratchDir("live_enrollment_pick") + "/users.db");
  ASSERT_TRUE(run.backend) << run.error;
  const std::uint64_t letters = run.send(kStart, "gail|body=abc");
  const std::uint64_t zero = run.send(kStart, "gail|body=0");
  const std::uint64_t bar = run.send(kStart, "ga|il");
  run.stepUntil(0.2, [] { return false; });
  for (std::uint64_t id : {letters, zero, bar}) {
    ASSERT_EQ(run.rec.replies.count(id), 1u) << id;
    EXPECT_FALSE(run.rec.replies.at(id).front().accepted);
  }
  EXPECT_NE(run.rec.replies.at(letters).front().reason.find("'abc' is no body id"),
            std::string::npos)
      << run.rec.replies.at(letters).front().reason;
  EXPECT_NE(run.rec.replies.at(zero).front().reason.find("NAME|body=ID"), std::string::npos);
  EXPECT_NE(run.rec.replies.at(bar).front().reason.find("has a '|'"), std::string::npos);

  // A body that is not in view: accepted, and every frame says so.
  const std::uint64_t picked = run.send(kStart, "gail |body= 999");
  ASSERT_TRUE(run.stepUntil(
      1.0, [&] { return !run.rec.status.empty() && run.rec.status.back().frames_seen >= 3; }));
  ASSERT_EQ(run.rec.replies.count(picked), 1u);
  const msg::CommandReply& reply = run.rec.replies.at(picked).front();
  EXPECT_TRUE(reply.accepted) << reply.reason;
  EXPECT_NE(reply.reason.find("enrolling 'gail' (body 999)"), std::string::npos) << reply.reason;
  EXPECT_EQ(run.rec.status.back().face_samples, 0);
  EXPECT_EQ(run.rec.status.back().last_rejection, "body 999 is not in view");
  expectOneReplyEach(run.rec);
}

// Without a store or the camera tools, on a bare bus: refusals only.
TEST(LiveEnrollment, RefusesWithoutStoreOrDetector) {
  Bus bus;
  std::vector<msg::CommandReply> replies;
  std::vector<msg::EnrollmentStatus> status;
  auto s1 = bus.subscribe(
      topics::kCommandReply,
      [&](const std::shared_ptr<const msg::CommandReply>& r) { replies.push_back(*r); });
  auto s2 = bus.subscribe(
      topics::kEnrollmentStatus,
      [&](const std::shared_ptr<const msg::EnrollmentStatus>& s) { status.push_back(*s); });
  LiveEnrollment enrollment(bus, LiveEnrollmentOptions{}, Rng(1));
  msg::Command command;
  command.id = 7;
  command.kind = kDelete;
  command.argument = "1";
  EXPECT_FALSE(enrollment.handle(Stamp(), command).has_value());
  command.id = 8;
  command.kind = kStart;
  command.argument = "frank";
  enrollment.handle(Stamp(), command);
  command.id = 9;
  command.argument = std::string("fr\nank");
  enrollment.handle(Stamp(), command);
  command.id = 10;
  command.kind = ::attendant::Command_Kind_GO_FORWARD;
  enrollment.handle(Stamp(), command);  // not an enrollment command: no reply
  ASSERT_EQ(replies.size(), 3u);
  EXPECT_EQ(replies[0].command_id, 7u);
  EXPECT_FALSE(replies[0].accepted);
  EXPECT_NE(replies[0].reason.find("enrollment.store_path"), std::string::npos)
      << replies[0].reason;
  EXPECT_EQ(replies[1].command_id, 8u);
  EXPECT_FALSE(replies[1].accepted);
  EXPECT_NE(replies[1].reason.find("no face detector"), std::string::npos) << replies[1].reason;
  EXPECT_NE(replies[2].reason.find("control characters"), std::string::npos) << replies[2].reason;
  EXPECT_TRUE(status.empty());
  EXPECT_FALSE(enrollment.capturing());
}

}  // namespace
}  // namespace attendant::recognition
