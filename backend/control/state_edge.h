// One transition of a behaviour's state machine, as the console draws it:
// the state names of the machine and what triggers the change (a command
// name such as "GO_FORWARD" or an event/condition such as "collision").
#pragma once

#include <string>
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

}  // namespace attendant::control
