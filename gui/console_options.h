// The console's command line.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace attendant::gui {

struct ConsoleOptions {
  std::string scenario;  // default: sessions/scenarios/default.yaml of the source tree
  // A recorded session (MCAP) to review instead of running the simulator,
  // and how: "view" (the recorded outputs, seekable) or "rerun".
  std::string session;
  std::string replay = "view";
  std::string record;  // record the live run into this MCAP file from the start
  // A remote backend (`attendant-backend --listen`) to operate instead of
  // embedding one, the CURVE key folder of `keygen`, and this console's name
  // in the robot's audit log.
  std::string connect;
  std::string keys_dir;
  std::string console_name = "console";
  std::optional<std::uint64_t> seed;
  std::vector<std::string> config_files;
  std::vector<std::string> assignments;  // --set key=value
  double rate = 1.0;                     // factor of real time
  std::string layout_file;               // an INI file for the dock layout instead of QSettings
  // 3D scene layers to start hidden (Scene3dView::layerNames()).
  std::vector<std::string> hidden_layers;
  // Docks brought to the front of their tab group (dock_names.h), e.g. for a
  // screenshot of a view that is behind another tab by default.
  std::vector<std::string> raised_docks;
  double scene_rate_hz = 15.0;  // 3D scene updates per second at most; 0: every refresh
  std::string screenshot_path;
  double screenshot_after_s = 0.0;  // simulated seconds
};

// Parses argv. Returns the exit code to end with (0 after --help, 2 for a
// usage error, with the message printed) or nothing to go on.
std::optional<int> parseConsoleOptions(int argc, char** argv, ConsoleOptions* options);

// The scenario used when none is given: found from the working directory or
// the source tree the binary was built from.
std::string defaultScenarioPath();
// The folder of the scenario files (sessions/scenarios), found the same way.
std::string defaultScenarioDirectory();

}  // namespace attendant::gui
