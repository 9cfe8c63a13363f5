// Outcome tests of the following behaviour on the simulator (issue 6
// targets, with margin): the robot follows the enrolled user at 1.8 m,
// never comes closer than 0.8 m, follows nobody else, and finds the user
// again after losing them behind a corner.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/backend/control/following/follow_run.h"
#include "tests/support/test_paths.h"

namespace attendant::testing {
namespace {

void printEvents(const FollowMetrics& m) {
  for (const auto& e : m.events) std::cout << "  " << e << "\n";
}

TEST(FollowingScenario, LobbyFollowsTheUserAtTheFollowDistance) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  FollowMetrics m = runFollowScenario({"follow_lobby.yaml", std::nullopt, 40.0, {}});
  ASSERT_TRUE(m.created) << m.error;
  writeTraceIfRequested(m, "follow_lobby");
  std::cout << "follow_lobby: " << m.enrollment << "\n  " << m.summary() << "\n";
  printEvents(m);
  ASSERT_GT(m.following_samples, 0) << "never followed";
  EXPECT_GT(m.following_frac, 0.85);
  EXPECT_NEAR(m.user_distance_mean, 1.8, 0.3);
  EXPECT_GT(m.user_distance_min, 0.8);
  // Issue 6: at least 90 % of the time in the 1.5-2.1 m band (0.93 here;
  // seeds 11-16 give 0.85-0.98).
  EXPECT_GT(m.time_in_band_frac, 0.9);
  EXPECT_EQ(m.wrong_person_events, 0);
  if (HasFailure()) printEvents(m);
}

TEST(FollowingScenario, CrowdedFollowsNobodyElse) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  FollowMetrics m = runFollowScenario({"follow_crowded.yaml", std::nullopt, 45.0, {}});
  ASSERT_TRUE(m.created) << m.error;
  writeTraceIfRequested(m, "follow_crowded");
  std::cout << "follow_crowded: " << m.enrollment << "\n  " << m.summary() << "\n";
  ASSERT_GT(m.following_samples, 0) << "never followed";
  EXPECT_EQ(m.wrong_person_events, 0);
  EXPECT_EQ(m.user_id_switches, 0);
  EXPECT_GT(m.user_distance_min, 0.8);
  EXPECT_LT(m.far(), 0.01);
  EXPECT_GT(m.accuracy(), 0.8);
  if (HasFailure()) printEvents(m);
}

// Issue 6: a stranger steps between robot and user at the first shop, the
// user stops twice and turns back at the end: nobody else is followed and
// the user's track keeps its id.
TEST(FollowingScenario, ShoppingTripKeepsTheUser) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  FollowMetrics m = runFollowScenario({"shopping_trip.yaml", std::nullopt, 0.0, {}});
  ASSERT_TRUE(m.created) << m.error;
  writeTraceIfRequested(m, "shopping_trip");
  std::cout << "shopping_trip: " << m.enrollment << "\n  " << m.summary() << "\n";
  ASSERT_GT(m.following_samples, 0) << "never followed";
  EXPECT_EQ(m.wrong_person_events, 0);
  EXPECT_EQ(m.user_id_switches, 0);
  EXPECT_GT(m.user_distance_min, 0.8);
  if (HasFailure()) printEvents(m);
}

class FollowingCorner : public ::testing::TestWithParam<std::uint64_t> {};

// Issue 6: the user is reacquired after the corner in every seed tried.
TEST_P(FollowingCorner, SearchesAndReacquires) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  FollowMetrics m = runFollowScenario({"follow_corner.yaml", GetParam(), 0.0, {}});
  ASSERT_TRUE(m.created) << m.error;
  writeTraceIfRequested(m, "follow_corner_" + std::to_string(GetParam()));
  std::cout << "follow_corner seed " << GetParam() << ": " << m.enrollment << "\n  " << m.summary()
            << "\n";
  printEvents(m);
  ASSERT_GT(m.following_samples, 0) << "never followed";
  EXPECT_EQ(m.wrong_person_events, 0);
  EXPECT_GT(m.user_distance_min, 0.8);
  // The user hides behind the second corner: the track dies, the robot
  // searches and finds her again, once, and follows her (not anyone else)
  // to the end.
  const std::vector<std::string> expected = {"target_lost", "search_started", "user_reacquired"};
  EXPECT_EQ(m.retracking, expected);
  EXPECT_LT(m.reacquire_time_max, 10.0);
  ASSERT_GT(m.after_reacquire_samples, 100);
  EXPECT_GT(static_cast<double>(m.after_reacquire_on_user) / m.after_reacquire_samples, 0.9);
}

INSTANTIATE_TEST_SUITE_P(Seeds, FollowingCorner, ::testing::Values(41, 42, 43, 44, 45, 46));

}  // namespace
}  // namespace attendant::testing
