// Simulation > Restart, Step and the simulation tool bar: restarts the
// embedded simulator on the chosen scenario and seed through the Backend
// facade (Backend::restart), steps it while paused, and says why these are
// unavailable for a remote robot or a recorded session. A scenario that
// fails to load is reported in the tool bar and the event log; the run in
// progress goes on.
#pragma once

#include <QObject>
#include <QString>
#include <QVector>

#include "backend/core/status.h"
#include "widgets/simulation_controls.h"

namespace attendant {
class Backend;
}

namespace attendant::gui {

class ConsoleController;
class ConsoleRecorder;
class MainWindow;

// The scenario files (*.yaml) of `directory`, by name.
QVector<widgets::ScenarioChoice> scenarioChoicesIn(const QString& directory);

// GUI thread only. `backend`, `controller` and `window` must outlive it.
class SimulationController : public QObject {
  Q_OBJECT

 public:
  enum class Mode { kSimulator, kRemote, kReview };

  SimulationController(Backend& backend, ConsoleController& controller, MainWindow& window,
                       QObject* parent = nullptr);

  // Where the scenario box's files come from (and Browse opens).
  void setScenarioDirectory(const QString& directory);
  // Restart and Step work only on the embedded simulator.
  void setMode(Mode mode);
  // A recording holds one run: Restart is refused while it records.
  void setRecorder(const ConsoleRecorder* recorder) { recorder_ = recorder; }

  // As if the operator pressed Restart / Step; the outcome is also shown.
  Status restart(const widgets::RestartRequest& request);
  Status step();

 private:
  void report(const Status& status, const QString& done);

  Backend& backend_;
  ConsoleController& controller_;
  MainWindow& window_;
  const ConsoleRecorder* recorder_ = nullptr;
  Mode mode_ = Mode::kSimulator;
};

}  // namespace attendant::gui
