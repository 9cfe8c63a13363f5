#include "backend/control/escort/escort_state_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "backend/control/escort/escort_state_machine.h"

namespace attendant::control {
namespace {

bool has(const StateGraph& graph, const std::string& from, const std::string& to,
         const std::string& trigger) {
  return hasEdge(graph, {from, to, trigger});
}

TEST(EscortStateGraph, HasTheCommandAndEventEdgesOfTheMachine) {
  const StateGraph graph = escortStateGraph();
  EXPECT_TRUE(has(graph, "waiting_for_instruction", "pushing_forward", "GO_FORWARD"));
  EXPECT_TRUE(has(graph, "pushing_forward", "suspended", "collision"));
  EXPECT_TRUE(has(graph, "pushing_forward", "suspended", "obstacle_ahead"));
  EXPECT_TRUE(has(graph, "recognising_bar", "grasping", "bar_recognised"));
  EXPECT_TRUE(has(graph, "walking_to_object", "picking_up", "arrived_at_object"));
  EXPECT_TRUE(has(graph, "waiting_for_instruction", "waiting_for_pointing", "LEAVE_WHEELCHAIR"));
  EXPECT_TRUE(has(graph, "waiting_for_pointing", "walking_to_object", "TURN_RIGHT"));
  EXPECT_TRUE(has(graph, "recognising_bar", "returning", "bar_misaligned"));
  EXPECT_TRUE(has(graph, "grasping", "recognising_bar", "grasp_failed"));
  // A refused command is no edge: pushing backward cannot leave the chair.
  EXPECT_FALSE(has(graph, "pushing_backward", "walking_to_object", "LEAVE_WHEELCHAIR"));
}

TEST(EscortStateGraph, ReachesEveryStateAndHasNoSelfLoopsOrDuplicates) {
  const StateGraph graph = escortStateGraph();
  std::set<std::string> reached{"waiting_for_instruction"};
  for (const StateEdge& edge : graph) {
    EXPECT_NE(edge.from, edge.to);
    reached.insert(edge.to);
    EXPECT_EQ(std::count(graph.begin(), graph.end(), edge), 1) << edge.from << "->" << edge.to;
  }
  for (int s = static_cast<int>(EscortState::kWaiting);
       s <= static_cast<int>(EscortState::kWaitingForFace); ++s) {
    EXPECT_TRUE(reached.count(escortStateName(static_cast<EscortState>(s))))
        << escortStateName(static_cast<EscortState>(s));
  }
}

}  // namespace
}  // namespace attendant::control
