#include "gui/console_options.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "gui/dock_names.h"
#include "widgets/scene3d_view.h"

namespace attendant::gui {

std::string defaultScenarioPath() {
  const std::filesystem::path relative = "sessions/scenarios/default.yaml";
  if (std::filesystem::exists(relative)) return relative.string();
  return (std::filesystem::path(ATTENDANT_SOURCE_DIR) / relative).string();
}

std::string defaultScenarioDirectory() {
  return std::filesystem::path(defaultScenarioPath()).parent_path().string();
}

std::optional<int> parseConsoleOptions(int argc, char** argv, ConsoleOptions* options) {
  CLI::App app{"attendant: the operator console with an embedded backend"};
  auto* scenario =
      app.add_option(
             "--scenario", options->scenario,
             "Scenario YAML file for the simulator (default: sessions/scenarios/default.yaml)")
          ->check(CLI::ExistingFile);
  auto* session = app.add_option("--session", options->session,
                                 "Recorded session (MCAP) to review instead of the simulator")
                      ->check(CLI::ExistingFile);
  app.add_option("--replay", options->replay,
                 "How to replay --session: view (recorded outputs, seekable) or rerun "
                 "(the stages run again on the recorded sensors)")
      ->check(CLI::IsMember({"view", "rerun"}))
      ->needs(session);
  app.add_option("--record", options->record,
                 "Record the live run into this MCAP file (File > Record session does it too)")
      ->excludes(session);
  auto* connect =
      app.add_option("--connect", options->connect,
                     "Operate the backend at this endpoint (attendant-backend --listen), "
                     "e.g. tcp://127.0.0.1:7400, instead of embedding one")
          ->excludes(session)
          ->excludes(scenario);
  app.add_option("--keys", options->keys_dir,
                 "With --connect: key folder from `attendant-backend keygen DIR` (console "
                 "certificate and the server's public certificate, CURVE)")
      ->check(CLI::ExistingDirectory)
      ->needs(connect);
  app.add_option("--name", options->console_name,
                 "With --connect: this console's name in the robot's audit log")
      ->needs(connect);
  app.add_option("--seed", options->seed, "Random seed; overrides the scenario's seed")
      ->excludes(connect);
  // With --connect the robot's config is in force; the panel edits it there.
  app.add_option("--config", options->config_files, "Config YAML file(s), applied in order")
      ->check(CLI::ExistingFile)
      ->excludes(connect);
  app.add_option("--set", options->assignments, "key=value config override (repeatable)")
      ->excludes(connect);
  app.add_option("--rate", options->rate, "Simulation speed as a factor of real time")
      ->check(CLI::Range(0.01, 100.0))
      ->excludes(connect);
  app.add_option("--layout", options->layout_file,
                 "INI file the dock layout is restored from and saved to");
  app.add_option("--hide-layer", options->hidden_layers,
                 "3D scene layer to start hidden (repeatable); the Layers menu shows it again")
      ->check(CLI::IsMember(widgets::Scene3dView::layerNames()));
  app.add_option("--raise-dock", options->raised_docks,
                 "Dock to bring to the front of its tab group (repeatable), shown even when the "
                 "behaviour hides it, e.g. gait for a screenshot of the Gait view")
      ->check(CLI::Validator(
          [](std::string& name) {
            return dockObjectName(name)
                       ? std::string()
                       : "'" + name + "' names no dock; allowed, in any case: " + dockNameList() +
                             ", or an object name (gaitDock)";
          },
          "DOCK"));
  app.add_option("--scene-rate", options->scene_rate_hz,
                 "3D scene updates (renders) per second at most, 0 for every refresh (30 Hz); "
                 "a render under Mesa llvmpipe costs more than the rest of a frame")
      ->check(CLI::Range(0.0, 60.0));
  auto* shot = app.add_option("--screenshot", options->screenshot_path,
                              "Save the whole window as PNG to this path, then exit");
  auto* after = app.add_option("--screenshot-after", options->screenshot_after_s,
                               "Simulated seconds to run before the screenshot")
                    ->check(CLI::Range(0.0, 3600.0));
  shot->needs(after);
  after->needs(shot);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  if (options->scenario.empty() && options->session.empty() && options->connect.empty()) {
    options->scenario = defaultScenarioPath();
  }
  return std::nullopt;
}

}  // namespace attendant::gui
