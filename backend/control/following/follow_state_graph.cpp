#include "backend/control/following/follow_state_graph.h"

#include <deque>
#include <set>
#include <string>
#include <utility>

#include "backend/control/following/follow_state_machine.h"

namespace attendant::control {
namespace {

constexpr msg::CommandKind kCommands[] = {
    ::attendant::Command_Kind_FOLLOW_ME,      ::attendant::Command_Kind_STOP_FOLLOWING,
    ::attendant::Command_Kind_SEARCH,         ::attendant::Command_Kind_STOP,
    ::attendant::Command_Kind_EMERGENCY_STOP,
};

// Each step jumps far enough in time for every timeout to expire, so one
// exploration step can take each timed branch.
constexpr double kStep = 1000.0;  // s

struct Node {
  FollowStateMachine machine;
  double t = 0.0;
};

// What a step may observe: the user recognised or not, and, while
// searching, the goal reached and the turn completed.
std::vector<FollowInputs> observations(double t) {
  std::vector<FollowInputs> out;
  for (bool user : {false, true}) {
    FollowInputs inputs;
    inputs.t = t;
    inputs.user_bound = user;
    inputs.has_last_seen = true;
    inputs.goal_reached = true;
    inputs.turned = 1e3;
    out.push_back(inputs);
  }
  return out;
}

std::string key(const FollowStateMachine& machine) {
  return std::string(msg::followStateName(machine.state())) + "|" +
         searchPhaseName(machine.searchPhase());
}

StateEdge edgeOf(const FollowTransition& transition, std::string trigger) {
  return {msg::followStateName(transition.from), msg::followStateName(transition.to),
          std::move(trigger)};
}

}  // namespace

StateGraph followStateGraph() {
  StateGraph graph;
  std::set<std::string> seen;
  std::deque<Node> frontier{Node{}};
  seen.insert(key(frontier.front().machine));
  auto visit = [&](Node next) {
    if (seen.insert(key(next.machine)).second) frontier.push_back(std::move(next));
  };
  while (!frontier.empty()) {
    const Node current = frontier.front();
    frontier.pop_front();
    const double t = current.t + kStep;
    for (const FollowInputs& inputs : observations(t)) {
      for (msg::CommandKind kind : kCommands) {
        Node next{current.machine, t};
        const auto outcome = next.machine.handleCommand(kind, inputs);
        if (!outcome.accepted) continue;
        if (outcome.transition)
          addEdge(&graph, edgeOf(*outcome.transition, msg::commandKindName(kind)));
        visit(std::move(next));
      }
      Node next{current.machine, t};
      if (const auto transition = next.machine.update(inputs)) {
        addEdge(&graph, edgeOf(*transition, transition->reason));
      }
      visit(std::move(next));
    }
  }
  return graph;
}

}  // namespace attendant::control
