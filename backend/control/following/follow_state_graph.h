// The following machine's transitions, found by exploring the machine
// itself (every command and every kind of observation from every reachable
// state and search phase), so the console's diagram cannot drift from the
// code.
#pragma once

#include "backend/control/state_edge.h"

namespace attendant::control {

// Distinct (from, to, trigger) edges in discovery order; the trigger is the
// command name or the machine's reason for a perception- or time-driven
// change ("user recognised"). Self-loops are left out.
StateGraph followStateGraph();

}  // namespace attendant::control
