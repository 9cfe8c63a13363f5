// One transition of a behaviour's state machine, as the console draws it:
// the state names of the machine and what triggers the change (a command
// name such as "GO_FORWARD" or an event/condition such as "collision").
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace attendant::control {

struct StateEdge {
  std::string from;
  std::string to;
  std::string trigger;

  bool operator==(const StateEdge& other) const {
    return from == other.from && to == other.to && trigger == other.trigger;
  }
};

using StateGraph = std::vector<StateEdge>;

inline bool hasEdge(const StateGraph& graph, const StateEdge& edge) {
  return std::find(graph.begin(), graph.end(), edge) != graph.end();
}

// Appends `edge` unless it is a self-loop or already in the graph.
inline void addEdge(StateGraph* graph, StateEdge edge) {
  if (edge.from == edge.to || hasEdge(*graph, edge)) return;
  graph->push_back(std::move(edge));
}

}  // namespace attendant::control
