#include "backend/control/escort/escort_state_graph.h"

#include <deque>
#include <set>
#include <string>

#include "backend/control/escort/escort_state_machine.h"

namespace attendant::control {
namespace {

constexpr EscortEvent kEvents[] = {
    EscortEvent::kObstacleAhead,   EscortEvent::kCollision,    EscortEvent::kStopGesture,
    EscortEvent::kArrivedAtObject, EscortEvent::kObjectPicked, EscortEvent::kArrivedAtChair,
    EscortEvent::kBarRecognised,   EscortEvent::kGrasped,      EscortEvent::kFaceFound,
    EscortEvent::kObjectNotFound,  EscortEvent::kPickFailed,   EscortEvent::kBarMisaligned,
    EscortEvent::kGraspFailed,
};

// The machine keeps flags besides its state (hands off the bar, carrying an
// object): configurations that differ in them lead to different edges
// later (grasping with the object waits for the user's face).
std::string configurationKey(const EscortStateMachine& machine) {
  std::string key = escortStateName(machine.state());
  key += machine.holdingBar() ? "|bar" : "|free";
  key += machine.carryingObject() ? "|object" : "|empty";
  for (msg::CommandKind kind : machine.allowedCommands()) key += "|" + msg::commandKindName(kind);
  return key;
}

StateEdge edgeOf(const Transition& transition, const std::string& trigger) {
  return {escortStateName(transition.from), escortStateName(transition.to), trigger};
}

}  // namespace

StateGraph escortStateGraph() {
  StateGraph graph;
  std::set<std::string> seen;
  std::deque<EscortStateMachine> frontier{EscortStateMachine{}};
  seen.insert(configurationKey(frontier.front()));
  auto visit = [&](const EscortStateMachine& next) {
    if (seen.insert(configurationKey(next)).second) frontier.push_back(next);
  };
  while (!frontier.empty()) {
    const EscortStateMachine current = frontier.front();
    frontier.pop_front();
    for (int k = ::attendant::Command_Kind_GO_FORWARD; k <= ::attendant::Command_Kind_HAND_OVER;
         ++k) {
      const auto kind = static_cast<msg::CommandKind>(k);
      EscortStateMachine next = current;
      const auto outcome = next.handleCommand(kind);
      if (!outcome.accepted || !outcome.transition) continue;
      addEdge(&graph, edgeOf(*outcome.transition, msg::commandKindName(kind)));
      visit(next);
    }
    for (EscortEvent event : kEvents) {
      EscortStateMachine next = current;
      const auto transition = next.handleEvent(event);
      if (!transition) continue;
      addEdge(&graph, edgeOf(*transition, escortEventName(event)));
      visit(next);
    }
  }
  return graph;
}

}  // namespace attendant::control
