// The console's docks by name, for the command line (--raise-dock): a dock
// is named by its object name ("gaitDock"), its short name (the object name
// without "Dock": "gait") or its title ("Gait"), in any case. The table is
// checked against MainWindow's docks by a test, so a new or renamed dock
// that is not added here fails it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace attendant::gui {

struct DockName {
  std::string object_name;  // QObject::objectName of the QDockWidget
  std::string title;        // its (untranslated) window title
};

// Every dock of the View menu, in the menu's order.
const std::vector<DockName>& consoleDocks();
// The object name of the dock `name` names, or nothing.
std::optional<std::string> dockObjectName(const std::string& name);
// "depth, behavior (Behaviour), ...": the short names with the titles that
// differ from them, for a usage message.
std::string dockNameList();

}  // namespace attendant::gui
