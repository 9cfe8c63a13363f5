#include "backend/perception/people/people_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "backend/core/rng.h"

namespace attendant::perception {
namespace {

constexpr double kDt = 0.1;  // s, a 10 Hz laser

Stamp at(int step) { return Stamp::fromSeconds(100.0 + kDt * step); }

const PersonTrack* find(const PeopleTracker& tracker, std::uint32_t id) {
  for (const PersonTrack& t : tracker.tracks()) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

TEST(PeopleTracker, TrackIsConfirmedAfterMHits) {
  PeopleTrackerOptions options;
  options.confirm_hits = 3;
  PeopleTracker tracker(options);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(tracker.update(at(k), {Eigen::Vector2d(2.0, 0.5)}));
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_EQ(tracker.tracks()[0].id, 1u);
    EXPECT_EQ(tracker.tracks()[0].confirmed, k == 2) << k;
    EXPECT_EQ(tracker.tracks()[0].hits, k + 1);
    EXPECT_EQ(tracker.detectionTrackIds(), (std::vector<std::uint32_t>{1}));
  }
}

TEST(PeopleTracker, TheCameraPullsATrackToTheSkeletonOnlyWhenItsSigmaIsSet) {
  for (const double sigma : {0.0, 0.15}) {
    PeopleTrackerOptions options;
    options.camera_sigma = sigma;
    PeopleTracker tracker(options);
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(tracker.update(at(k), {Eigen::Vector2d(2.0, 0.5)}));
    ASSERT_EQ(tracker.tracks().size(), 1u);
    const std::uint32_t id = tracker.tracks()[0].id;
    // The legs drifted onto the wall behind her; the skeleton says 0.4 m nearer.
    for (int k = 5; k < 10; ++k) {
      ASSERT_TRUE(tracker.update(at(k), {Eigen::Vector2d(2.0, 0.5)}));
      tracker.correctByCamera(id, at(k), Eigen::Vector2d(1.6, 0.5));
    }
    const PersonTrack* track = find(tracker, id);
    ASSERT_NE(track, nullptr);
    if (sigma == 0.0) {
      EXPECT_NEAR(track->position().x(), 2.0, 1e-6);
    } else {
      // Camera (0.15 m) and legs (0.2 m) weighted by their variances.
      EXPECT_LT(track->position().x(), 1.85);
      EXPECT_GT(track->position().x(), 1.6);
    }
    EXPECT_EQ(track->last_strong, at(9));
  }
}

TEST(PeopleTracker, TentativeTrackDiesQuicklyConfirmedOneCoasts) {
  PeopleTrackerOptions options;
  options.tentative_max_coast = 0.25;
  options.confirmed_max_coast = 2.0;
  PeopleTracker tracker(options);
  // Track 1 confirmed at (2, 0); a one-off clutter detection at (5, 5).
  for (int k = 0; k < 5; ++k) {
    std::vector<Eigen::Vector2d> dets = {Eigen::Vector2d(2.0, 0.0)};
    if (k == 4) dets.push_back(Eigen::Vector2d(5.0, 5.0));
    tracker.update(at(k), dets);
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  const std::uint32_t clutter = tracker.tracks()[1].id;
  EXPECT_FALSE(tracker.tracks()[1].confirmed);
  // Nothing detected from step 5 on.
  for (int k = 5; k <= 7; ++k) tracker.update(at(k), {});
  EXPECT_EQ(find(tracker, clutter), nullptr) << "clutter survived 0.3 s unseen";
  ASSERT_NE(find(tracker, 1), nullptr);
  EXPECT_TRUE(find(tracker, 1)->coasting());
  // Last seen at step 4; still alive 2.0 s later, gone after.
  for (int k = 8; k <= 24; ++k) tracker.update(at(k), {});
  EXPECT_NE(find(tracker, 1), nullptr);
  tracker.update(at(25), {});
  EXPECT_EQ(find(tracker, 1), nullptr);
  // Ids are never reused.
  tracker.update(at(26), {Eigen::Vector2d(2.0, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, 3u);
}

// Weak legs alone keep a track for weak_max_duration; a skeleton the camera
// sees on it keeps it longer (a person standing with the feet together),
// clutter with no one on it does not stay.
TEST(PeopleTracker, WeakLegsAloneKeepATrackOnlyWhileTheCameraSeesSomeoneThere) {
  PeopleTrackerOptions options;
  options.weak_max_duration = 1.0;
  PeopleTracker supported(options);
  PeopleTracker clutter(options);
  const Eigen::Vector2d here(2.0, 0.0);
  for (int k = 0; k < 5; ++k) {
    supported.update(at(k), {here});
    clutter.update(at(k), {here});
  }
  ASSERT_TRUE(supported.tracks()[0].confirmed);
  // Weak detections only from step 5 on (last strong at step 4).
  for (int k = 5; k <= 30; ++k) {
    supported.update(at(k), {}, {here});
    clutter.update(at(k), {}, {here});
    supported.supportByCamera(1, at(k));
  }
  EXPECT_NE(find(supported, 1), nullptr) << "in the camera's view: kept";
  EXPECT_EQ(find(clutter, 1), nullptr) << "2.6 s on weak legs alone: dropped";
  supported.supportByCamera(99, at(31));  // an unknown id changes nothing
  EXPECT_EQ(supported.tracks().size(), 1u);
}

// follow_corner seed 45: the user stands still by a wall, seen only as weak
// legs, with a leg-like weak return on the wall 0.5 m from her; a door jamb
// 0.7 m away has just become a confirmed (clutter) track. The user's track
// must keep her legs and the jamb's track coast, not the user's track take
// the wall so that the jamb's can take her.
TEST(PeopleTracker, TrackKeepsItsNearDetectionWhenAnotherTrackCouldOnlyHaveThat) {
  PeopleTracker tracker;
  const Eigen::Vector2d user(2.0, 0.0);
  const Eigen::Vector2d jamb(1.6, 0.57);
  const Eigen::Vector2d wall(2.45, -0.2);
  for (int k = 0; k < 20; ++k) {
    std::vector<Eigen::Vector2d> dets = {user};
    if (k >= 17) dets.push_back(jamb);
    tracker.update(at(k), dets);
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  ASSERT_TRUE(tracker.tracks()[1].confirmed);
  const PersonTrack& jamb_track = tracker.tracks()[1];
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 0.04;
  // The situation needs the user in the jamb track's gate (else any
  // assignment keeps her on her own track).
  ConstantVelocityKalman predicted = jamb_track.filter;
  predicted.predict(kDt, tracker.options().process_noise);
  ASSERT_LT(predicted.mahalanobisSquared(user, r), tracker.options().gate_mahalanobis_sq);
  tracker.update(at(20), {}, {user, wall});
  const PersonTrack* user_track = find(tracker, 1);
  ASSERT_NE(user_track, nullptr);
  EXPECT_TRUE(user_track->weak_update);
  EXPECT_EQ(user_track->detection_index, 0) << "the user's track took the wall clutter";
  EXPECT_LT((user_track->position() - user).norm(), 0.1);
  const PersonTrack* jamb_after = find(tracker, 2);
  ASSERT_NE(jamb_after, nullptr);
  EXPECT_TRUE(jamb_after->coasting());
}

TEST(PeopleTracker, GatingRejectsFarDetections) {
  PeopleTrackerOptions options;
  options.max_gate_distance = 1.0;
  PeopleTracker tracker(options);
  for (int k = 0; k < 5; ++k) tracker.update(at(k), {Eigen::Vector2d(0.0, 0.0)});
  // 1.5 m away: outside the Euclidean cap, so it starts track 2 and track 1 coasts.
  tracker.update(at(5), {Eigen::Vector2d(1.5, 0.0)});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_TRUE(tracker.tracks()[0].coasting());
  EXPECT_EQ(tracker.detectionTrackIds(), (std::vector<std::uint32_t>{2}));
  // 0.2 m away: inside both gates, associated with track 1.
  tracker.update(at(6), {Eigen::Vector2d(0.2, 0.0), Eigen::Vector2d(1.5, 0.0)});
  EXPECT_EQ(tracker.detectionTrackIds(), (std::vector<std::uint32_t>{1, 2}));
}

TEST(PeopleTracker, NearestConfirmedTrackBindsAPosition) {
  PeopleTracker tracker;
  for (int k = 0; k < 4; ++k) {
    std::vector<Eigen::Vector2d> dets = {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(3.0, 0.0)};
    if (k == 3) dets.push_back(Eigen::Vector2d(2.0, 2.0));  // tentative, never bound
    tracker.update(at(k), dets);
  }
  EXPECT_EQ(tracker.nearestConfirmedTrack(Eigen::Vector2d(2.8, 0.3), 0.5), 2u);
  EXPECT_EQ(tracker.nearestConfirmedTrack(Eigen::Vector2d(1.1, 0.0), 0.5), 1u);
  EXPECT_EQ(tracker.nearestConfirmedTrack(Eigen::Vector2d(2.0, 2.0), 0.5), 0u);
  EXPECT_EQ(tracker.nearestConfirmedTrack(Eigen::Vector2d(2.0, 0.0), 0.5), 0u);
}

TEST(PeopleTracker, OlderStampIsIgnored) {
  PeopleTracker tracker;
  EXPECT_TRUE(tracker.update(at(5), {Eigen::Vector2d(1.0, 1.0)}));
  EXPECT_FALSE(tracker.update(at(4), {Eigen::Vector2d(9.0, 9.0)}));
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

// The user stands 2.5 m ahead; a passer-by walks across at 1.2 m/s 0.6 m in
// front of the user, hiding the user from the laser for about 0.7 s.
struct Crossing {
  std::map<std::uint32_t, std::set<std::uint32_t>> ids_per_person;  // person -> track ids
  std::vector<std::vector<std::uint32_t>> history;
  std::size_t max_tracks = 0;
};

Crossing runCrossing(std::uint64_t seed) {
  Rng rng(seed);
  PeopleTracker tracker;
  Crossing out;
  const Eigen::Vector2d user(2.5, 0.0);
  for (int k = 0; k < 60; ++k) {
    const double t = kDt * k;
    const Eigen::Vector2d passer(1.9, -2.4 + 1.2 * t);
    // Hidden while the passer covers the user's bearing (0.45 m wide body).
    const double bearing_gap = std::abs(std::atan2(passer.y(), passer.x()));
    const bool user_hidden = bearing_gap < std::atan2(0.45, passer.x()) * 1.5;
    std::vector<Eigen::Vector2d> dets;
    std::vector<std::uint32_t> person_of;
    auto noisy = [&](const Eigen::Vector2d& p) {
      return Eigen::Vector2d(p.x() + rng.normal(0, 0.04), p.y() + rng.normal(0, 0.04));
    };
    dets.push_back(noisy(passer));
    person_of.push_back(2);
    if (!user_hidden) {
      dets.push_back(noisy(user));
      person_of.push_back(1);
    }
    tracker.update(at(k), dets);
    for (std::size_t j = 0; j < dets.size(); ++j) {
      const std::uint32_t id = tracker.detectionTrackIds()[j];
      if (k >= 3 && id != 0) out.ids_per_person[person_of[j]].insert(id);
    }
    std::vector<std::uint32_t> ids;
    for (const PersonTrack& tr : tracker.tracks()) ids.push_back(tr.id);
    out.history.push_back(ids);
    std::size_t confirmed = 0;
    for (const PersonTrack& tr : tracker.tracks()) confirmed += tr.confirmed ? 1 : 0;
    out.max_tracks = std::max(out.max_tracks, confirmed);
  }
  return out;
}

TEST(PeopleTracker, UserKeepsIdWhileSomeonePassesInFront) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const Crossing c = runCrossing(seed);
    ASSERT_EQ(c.ids_per_person.count(1), 1u);
    EXPECT_EQ(c.ids_per_person.at(1).size(), 1u) << "user fragmented, seed " << seed;
    EXPECT_EQ(c.ids_per_person.at(2).size(), 1u) << "passer fragmented, seed " << seed;
    EXPECT_NE(*c.ids_per_person.at(1).begin(), *c.ids_per_person.at(2).begin());
    EXPECT_LE(c.max_tracks, 2u);
  }
}

TEST(PeopleTracker, OpposingWalkersDoNotSwapIds) {
  PeopleTracker tracker;
  Rng rng(11);
  std::set<std::uint32_t> ids_a;
  std::set<std::uint32_t> ids_b;
  for (int k = 0; k < 50; ++k) {
    const double t = kDt * k;
    // Two people walking towards each other on lines 0.5 m apart.
    const Eigen::Vector2d a(-2.5 + 1.0 * t, 0.25 + rng.normal(0, 0.03));
    const Eigen::Vector2d b(2.5 - 1.0 * t, -0.25 + rng.normal(0, 0.03));
    tracker.update(at(k), {a, b});
    if (k >= 3) {
      ids_a.insert(tracker.detectionTrackIds()[0]);
      ids_b.insert(tracker.detectionTrackIds()[1]);
    }
  }
  EXPECT_EQ(ids_a.size(), 1u);
  EXPECT_EQ(ids_b.size(), 1u);
  EXPECT_NE(*ids_a.begin(), *ids_b.begin());
}

TEST(PeopleTracker, SameInputsGiveSameTracks) {
  const Crossing a = runCrossing(9);
  const Crossing b = runCrossing(9);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.ids_per_person, b.ids_per_person);
}

}  // namespace
}  // namespace attendant::perception
