#include "gui/command_catalog.h"

#include "backend/control/escort/escort_state_graph.h"
#include "backend/control/escort/escort_state_machine.h"
#include "backend/control/following/follow_state_graph.h"
#include "backend/msgs/following_msgs.h"

namespace attendant::gui {
namespace {

QVector<widgets::StateDiagramEdge> toDiagram(const control::StateGraph& graph) {
  QVector<widgets::StateDiagramEdge> edges;
  for (const control::StateEdge& e : graph) {
    edges.append({QString::fromStdString(e.from), QString::fromStdString(e.to),
                  QString::fromStdString(e.trigger)});
  }
  return edges;
}

}  // namespace

QVector<widgets::CommandButtonSpec> consoleCommands() {
  using K = msg::CommandKind;
  struct Row {
    K kind;
    const char* label;
    const char* group;
  };
  static const Row kRows[] = {
      {::attendant::Command_Kind_GO_FORWARD, "Go Forward", "Motion"},
      {::attendant::Command_Kind_GO_BACKWARD, "Go Backward", "Motion"},
      {::attendant::Command_Kind_TURN_LEFT, "Turn Left", "Motion"},
      {::attendant::Command_Kind_TURN_RIGHT, "Turn Right", "Motion"},
      {::attendant::Command_Kind_STOP, "Stop", "Motion"},
      {::attendant::Command_Kind_FOLLOW_ME, "Follow me", "Following"},
      {::attendant::Command_Kind_STOP_FOLLOWING, "Stop following", "Following"},
      {::attendant::Command_Kind_SEARCH, "Search", "Following"},
      {::attendant::Command_Kind_LEAVE_WHEELCHAIR, "Leave wheelchair", "Escort"},
      {::attendant::Command_Kind_RETURN_TO_WHEELCHAIR, "Return", "Escort"},
      {::attendant::Command_Kind_HAND_OVER, "Hand over", "Escort"},
  };
  QVector<widgets::CommandButtonSpec> specs;
  for (const Row& row : kRows) {
    specs.append({QString::fromStdString(msg::commandKindName(row.kind)), row.label, row.group});
  }
  return specs;
}

bool commandKindFromName(const QString& name, msg::CommandKind* kind) {
  return msg::parseCommandKind(name.toStdString(), kind);
}

QStringList behaviorStates(const QString& behavior) {
  QStringList states;
  if (behavior == "escort") {
    for (int s = static_cast<int>(control::EscortState::kWaiting);
         s <= static_cast<int>(control::EscortState::kWaitingForFace); ++s) {
      states.append(control::escortStateName(static_cast<control::EscortState>(s)));
    }
  } else if (behavior == "following") {
    using S = msg::FollowState::State;
    for (int s = static_cast<int>(S::kIdle); s <= static_cast<int>(S::kSearching); ++s) {
      states.append(msg::followStateName(static_cast<S>(s)));
    }
  }
  return states;
}

QVector<widgets::StateDiagramEdge> behaviorEdges(const QString& behavior) {
  // Explored once per behaviour: the machines do not change while running.
  static const QVector<widgets::StateDiagramEdge> kEscort = toDiagram(control::escortStateGraph());
  static const QVector<widgets::StateDiagramEdge> kFollowing =
      toDiagram(control::followStateGraph());
  if (behavior == "escort") return kEscort;
  if (behavior == "following") return kFollowing;
  return {};
}

}  // namespace attendant::gui
