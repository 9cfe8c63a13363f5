// The operator's command buttons and the behaviours' state lists, taken
// from the backend's vocabulary so names cannot drift.
#pragma once

#include <QString>
#include <QStringList>
#include <QVector>

#include "backend/msgs/operation_msgs.h"
#include "widgets/command_pad.h"
#include "widgets/state_diagram.h"

namespace attendant::gui {

// Go Forward .. Hand over, grouped as the pad shows them (not the emergency stop).
QVector<widgets::CommandButtonSpec> consoleCommands();
// "GO_FORWARD" -> the kind; false for an unknown name.
bool commandKindFromName(const QString& name, msg::CommandKind* kind);
// The states of a behaviour's machine in display order; empty if unknown
// (the behaviour view then lists states as they are reported).
QStringList behaviorStates(const QString& behavior);
// The machine's transitions, explored from the backend's own state machine
// (control/*/..._state_graph.h); empty if unknown.
QVector<widgets::StateDiagramEdge> behaviorEdges(const QString& behavior);

}  // namespace attendant::gui
