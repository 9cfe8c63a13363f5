#include "gui/dock_names.h"

#include <algorithm>
#include <cctype>

namespace attendant::gui {
namespace {

constexpr char kDockSuffix[] = "Dock";

std::string lowered(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string shortName(const std::string& object_name) {
  const std::string suffix = kDockSuffix;
  if (object_name.size() > suffix.size() &&
      object_name.compare(object_name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return object_name.substr(0, object_name.size() - suffix.size());
  }
  return object_name;
}

}  // namespace

const std::vector<DockName>& consoleDocks() {
  static const std::vector<DockName> kDocks{
      {"depthDock", "Depth"},
      {"behaviorDock", "Behaviour"},
      {"parameterDock", "Parameters"},
      {"recognitionDock", "Recognition"},
      {"enrollmentDock", "Enrollment"},
      {"commandDock", "Commands"},
      {"attitudeDock", "Attitude monitor"},
      {"gaitDock", "Gait"},
      {"eventDock", "Events"},
      {"sceneDock", "3D scene"},
  };
  return kDocks;
}

std::optional<std::string> dockObjectName(const std::string& name) {
  const std::string wanted = lowered(name);
  for (const DockName& dock : consoleDocks()) {
    for (const std::string& candidate :
         {dock.object_name, shortName(dock.object_name), dock.title}) {
      if (lowered(candidate) == wanted) return dock.object_name;
    }
  }
  return std::nullopt;
}

std::string dockNameList() {
  std::string out;
  for (const DockName& dock : consoleDocks()) {
    if (!out.empty()) out += ", ";
    const std::string short_name = shortName(dock.object_name);
    out += short_name;
    if (lowered(dock.title) != short_name) out += " (" + dock.title + ")";
  }
  return out;
}

}  // namespace attendant::gui
