// The escort machine's transitions, found by exploring the machine itself
// (every command and every event from every reachable configuration), so
// the console's diagram cannot drift from the code.
#pragma once

#include "backend/control/state_edge.h"

namespace attendant::control {

// Distinct (from, to, trigger) edges, in discovery order (breadth first from
// the start state). Self-loops (accepted commands that keep the state) are
// left out.
StateGraph escortStateGraph();

}  // namespace attendant::control
