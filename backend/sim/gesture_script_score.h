// Evaluation of the escort's gesture recognition against the scenario's
// script: which scripted instruction (point, raise hand, look back) produced
// its command, how late, and which gesture commands nobody scripted. Used by
// the escort tests and `attendant-backend --summary-json`.
#pragma once

#include <vector>

#include "backend/msgs/operation_msgs.h"
#include "backend/sim/scenario.h"

namespace attendant::sim {

// A command a scripted action of the wheelchair's user should produce.
struct ScriptedInstruction {
  double at_s = 0.0;  // the action's start
  msg::CommandKind kind = ::attendant::Command_Kind_KIND_UNSPECIFIED;
};

// The instructions in the script of the scenario's wheelchair user (the
// first person when none has that role), in script order.
std::vector<ScriptedInstruction> scriptedInstructions(const Scenario& scenario);

struct GestureScore {
  struct Match {
    ScriptedInstruction scripted;
    double latency_s = -1.0;  // -1: not recognised within the window
  };
  std::vector<Match> matches;
  std::vector<msg::Command> spurious;  // gesture commands matching no instruction
  int recognised() const;
  double accuracy() const;  // recognised / scripted; 1 when nothing was scripted
};

// Each instruction is matched once to the first unmatched GESTURE command of
// its kind stamped within `window_s` after its start; commands from other
// sources are ignored.
GestureScore scoreGestures(const std::vector<ScriptedInstruction>& scripted,
                           const std::vector<msg::Command>& commands, double window_s = 1.0);

}  // namespace attendant::sim
