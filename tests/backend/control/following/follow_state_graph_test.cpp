#include "backend/control/following/follow_state_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace attendant::control {
namespace {

bool has(const StateGraph& graph, const std::string& from, const std::string& to,
         const std::string& trigger) {
  return hasEdge(graph, {from, to, trigger});
}

// Thesis figure 3-2 with the operator commands (follow_state_machine.h).
TEST(FollowStateGraph, HasTheRetrackingCycleAndTheCommands) {
  const StateGraph graph = followStateGraph();
  EXPECT_TRUE(has(graph, "IDLE", "TRACKING", "FOLLOW_ME"));
  EXPECT_TRUE(has(graph, "IDLE", "FOLLOWING", "FOLLOW_ME"));
  EXPECT_TRUE(has(graph, "TRACKING", "FOLLOWING", "user recognised"));
  EXPECT_TRUE(has(graph, "FOLLOWING", "LOST", "user lost by laser and camera"));
  EXPECT_TRUE(has(graph, "LOST", "SEARCHING", "searching at the last position seen"));
  EXPECT_TRUE(has(graph, "LOST", "FOLLOWING", "user reacquired"));
  EXPECT_TRUE(has(graph, "SEARCHING", "FOLLOWING", "user reacquired"));
  EXPECT_TRUE(has(graph, "SEARCHING", "TRACKING", "user not found; waiting for the user"));
  EXPECT_TRUE(has(graph, "FOLLOWING", "IDLE", "STOP_FOLLOWING"));
  EXPECT_TRUE(has(graph, "SEARCHING", "IDLE", "EMERGENCY_STOP"));
  EXPECT_TRUE(has(graph, "FOLLOWING", "SEARCHING", "SEARCH"));
  // Refused commands are no edges: nothing stops an idle robot's following.
  EXPECT_FALSE(has(graph, "IDLE", "SEARCHING", "SEARCH"));
}

TEST(FollowStateGraph, NoSelfLoopsNoDuplicates) {
  const StateGraph graph = followStateGraph();
  std::set<std::string> states;
  for (const StateEdge& edge : graph) {
    EXPECT_NE(edge.from, edge.to);
    EXPECT_EQ(std::count(graph.begin(), graph.end(), edge), 1);
    states.insert(edge.from);
    states.insert(edge.to);
  }
  EXPECT_EQ(states.size(), 5u);
}

}  // namespace
}  // namespace attendant::control
