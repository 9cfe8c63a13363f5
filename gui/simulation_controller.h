// Simulation > Restart, Step and the simulation tool bar: restarts the
// embedded simulator on the chosen scenario and seed through the Backend
// facade, steps it while paused, and says why these are unavailable for a
// remote robot or a recorded session. The new run is built on a worker
// thread (Backend::prepareRestart: a following scenario trains its user
// model for a second or more), so the console stays responsive; meanwhile
// the old run is stopped and the simulation controls and commands are
// disabled. A scenario that fails to load is reported in the tool bar and
// the event log; the run in progress goes on.
#pragma once

#include <QObject>
#include <QString>
#include <QVector>
#include <thread>

#include "backend/core/status.h"
#include "backend/runtime/backend.h"
#include "widgets/simulation_controls.h"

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
  // Waits for a restart under way (its outcome is dropped).
  ~SimulationController() override;

  // Where the scenario box's files come from (and Browse opens).
  void setScenarioDirectory(const QString& directory);
  // Restart and Step work only on the embedded simulator.
  void setMode(Mode mode);
  // A recording holds one run: Restart is refused while it records.
  void setRecorder(const ConsoleRecorder* recorder) { recorder_ = recorder; }

  // As if the operator pressed Restart / Step; the outcome is also shown.
  // restart() answers at once: a refusal, or ok when the new run is being
  // built; restartFinished tells how that ended (lastRestart()).
  Status restart(const widgets::RestartRequest& request);
  Status step();
  bool restarting() const { return worker_.joinable(); }
  const Status& lastRestart() const { return last_restart_; }

 signals:
  void restartFinished(bool ok);

 private:
  void report(const Status& status, const QString& done);
  // Back on the GUI thread with the worker's plan (or its error).
  void finishRestart(Result<Backend::RestartPlan> plan, const QString& scenario_path);
  void setRestarting(bool restarting);

  Backend& backend_;
  ConsoleController& controller_;
  MainWindow& window_;
  const ConsoleRecorder* recorder_ = nullptr;
  Mode mode_ = Mode::kSimulator;
  std::thread worker_;
  bool was_running_ = false;
  bool pause_was_enabled_ = false;
  bool closing_ = false;  // the destructor waits: the plan is dropped
  Status last_restart_ = Status::ok();
};

}  // namespace attendant::gui
