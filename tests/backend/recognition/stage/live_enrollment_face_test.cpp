// The face path of a live enrollment, end to end through the backend
// commands (enroll_live_face.yaml): the user (alice, ORL face 1) walks
// slowly towards the robot facing it; ENROLL_START captures her face from
// the rendered camera images over the default 150 frames, the model trains
// on the worker, and from the swap on her face is recognised by Fisherfaces
// when she faces the camera again, while the faces of frank and gina (ORL
// faces the model never saw) are not. Who is who comes from /ground_truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "backend/recognition/enrollment/enrollment_store.h"
#include "tests/backend/recognition/stage/enrollment_run.h"
#include "tests/support/test_paths.h"

namespace attendant::recognition {
namespace {

using State = msg::EnrollmentStatus::State;
using ::attendant::testing::scratchDir;
using testing::EnrollmentRun;

constexpr int kCaptureFrames = 150;  // the default: 5 s at 30 Hz, while she walks up

struct FaceCounts {
  std::vector<double> distances;  // normalised face distance of each person-frame with a face
  int matched = 0;                // ... at or below the face accept distance
  int frames = 0;                 // person-frames
  int accepted = 0;               // fused decision: the user

  int scored() const { return static_cast<int>(distances.size()); }
  double median() const {
    std::vector<double> d = distances;
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return d[d.size() / 2];
  }
};

TEST(LiveEnrollmentFace, EnrolledFromTheCameraTheUserIsRecognisedByHerFace) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  ATTENDANT_REQUIRE_DATA(bodies, "skeletons/utkinect");
  const std::string store_path = scratchDir("live_enrollment_face") + "/users.db";
  EnrollmentRun run("enroll_live_face.yaml", store_path, {});
  ASSERT_TRUE(run.backend) << run.error;
  const double accept_distance =
      run.backend->config().getDouble("recognition.face.accept_distance");
  run.stepFor(0.1);
  run.send(::attendant::Command_Kind_ENROLL_START, "alice");
  ASSERT_TRUE(run.stepUntil(10.0, [&] { return run.settled(); }));
  const msg::EnrollmentStatus done = run.rec.status.back();
  ASSERT_EQ(done.state, State::kDone) << done.detail;
  std::cout << "enrollment: " << done.detail << " at t=" << done.header.stamp.toSeconds() << " s\n";
  // She faced the camera during the capture: face samples, and a face model
  // validated on held-out samples.
  EXPECT_GE(done.face_samples, 30) << done.detail;  // at most enrollment.max_face_samples (60)
  EXPECT_LE(done.face_frr, 0.2) << done.detail;
  EXPECT_LE(done.face_far, 0.05) << done.detail;
  // The validation distances the rates were counted from travel with them.
  const msg::ValidationScores& scores = done.face_scores;
  ASSERT_FALSE(scores.genuine.empty());
  ASSERT_FALSE(scores.impostor.empty());
  EXPECT_LE(scores.impostor.size(), msg::ValidationScores::kMaxValidationScores);
  EXPECT_TRUE(scores.accept_below);
  EXPECT_DOUBLE_EQ(scores.threshold, accept_distance);
  const auto accepted = std::count_if(scores.impostor.begin(), scores.impostor.end(),
                                      [&](double d) { return d <= scores.threshold; });
  EXPECT_NEAR(static_cast<double>(accepted) / scores.impostor.size(), done.face_far, 1e-9);
  {
    auto store = EnrollmentStore::open(store_path);
    ASSERT_TRUE(store.isOk()) << store.status().toString();
    auto users = store.value()->listUsers();
    ASSERT_TRUE(users.isOk());
    ASSERT_EQ(users.value().size(), 1u);
    EXPECT_EQ(users.value()[0].face_samples, done.face_samples);
  }

  // She leaves; frank and gina stand facing the robot (t = 11-16 s); she
  // comes back facing it and waits (t = 17-30 s).
  const std::size_t first = run.rec.scores.size();
  run.stepFor(30.0);
  FaceCounts user;
  FaceCounts others;
  for (std::size_t i = first; i < run.rec.scores.size(); ++i) {
    const auto& names = run.rec.names[i];
    for (std::size_t k = 0; k < run.rec.scores[i].people.size(); ++k) {
      const msg::PersonModalityScores& p = run.rec.scores[i].people[k];
      const auto name = names.find(p.body_id);
      if (name == names.end()) continue;  // a body id nobody carried
      FaceCounts& counts = name->second == "alice" ? user : others;
      ++counts.frames;
      counts.accepted += run.rec.fusion[i].people[k].accepted ? 1 : 0;
      if (!p.has_face) continue;
      counts.distances.push_back(p.face_distance);
      counts.matched += p.face_distance <= accept_distance ? 1 : 0;
    }
  }
  ASSERT_GE(user.scored(), 30);
  ASSERT_GE(others.scored(), 30);
  std::cout << "alice: " << user.matched << " of " << user.scored()
            << " face scores match (median distance " << user.median() << "), " << user.accepted
            << " of " << user.frames << " frames accepted; others: " << others.matched << " of "
            << others.scored() << " match (median " << others.median() << "), " << others.accepted
            << " of " << others.frames << " accepted\n";
  // Her face is recognised (the misses are while she walks up at an angle)...
  EXPECT_LE(user.median(), accept_distance);
  EXPECT_GE(user.matched, user.scored() / 2);
  // ...and the others' faces are found but not taken for hers (the few
  // matches: gina's 28 px face at 3 m, one detection held for face_hold).
  EXPECT_GE(others.median(), accept_distance + 0.1);
  EXPECT_LE(others.matched, others.scored() / 10);
  // The fused decision follows.
  EXPECT_GE(user.accepted, user.frames * 8 / 10);
  EXPECT_LE(others.accepted, others.frames / 100);
}

}  // namespace
}  // namespace attendant::recognition
