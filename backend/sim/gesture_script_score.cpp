#include "backend/sim/gesture_script_score.h"

namespace attendant::sim {
namespace {

bool instructionOf(const ScriptStep& step, msg::CommandKind* kind) {
  switch (step.action) {
    case ActionType::kPoint:
      *kind = step.direction == PointDirection::kLeft    ? ::attendant::Command_Kind_TURN_LEFT
              : step.direction == PointDirection::kRight ? ::attendant::Command_Kind_TURN_RIGHT
                                                         : ::attendant::Command_Kind_GO_FORWARD;
      return true;
    case ActionType::kRaiseHand:
      *kind = ::attendant::Command_Kind_EMERGENCY_STOP;
      return true;
    case ActionType::kLookBack:
      *kind = ::attendant::Command_Kind_GO_BACKWARD;
      return true;
    default:
      return false;
  }
}

}  // namespace

std::vector<ScriptedInstruction> scriptedInstructions(const Scenario& scenario) {
  const PersonSpec* user = nullptr;
  for (const PersonSpec& person : scenario.people) {
    if (person.role == PersonRole::kWheelchairUser) {
      user = &person;
      break;
    }
  }
  if (user == nullptr && !scenario.people.empty()) user = &scenario.people.front();
  std::vector<ScriptedInstruction> out;
  if (user == nullptr) return out;
  for (const ScriptStep& step : user->script) {
    msg::CommandKind kind;
    if (instructionOf(step, &kind)) out.push_back({step.at, kind});
  }
  return out;
}

int GestureScore::recognised() const {
  int n = 0;
  for (const Match& m : matches) n += m.latency_s >= 0.0 ? 1 : 0;
  return n;
}

double GestureScore::accuracy() const {
  return matches.empty() ? 1.0 : static_cast<double>(recognised()) / matches.size();
}

GestureScore scoreGestures(const std::vector<ScriptedInstruction>& scripted,
                           const std::vector<msg::Command>& commands, double window_s) {
  GestureScore score;
  std::vector<bool> used(commands.size(), false);
  for (const ScriptedInstruction& instruction : scripted) {
    GestureScore::Match match{instruction, -1.0};
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const msg::Command& c = commands[i];
      const double t = c.stamp.toSeconds();
      if (used[i] || c.source != ::attendant::Command_Source_GESTURE ||
          c.kind != instruction.kind || t < instruction.at_s || t >= instruction.at_s + window_s) {
        continue;
      }
      used[i] = true;
      match.latency_s = t - instruction.at_s;
      break;
    }
    score.matches.push_back(match);
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!used[i] && commands[i].source == ::attendant::Command_Source_GESTURE) {
      score.spurious.push_back(commands[i]);
    }
  }
  return score;
}

}  // namespace attendant::sim
