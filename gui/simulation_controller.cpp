#include "gui/simulation_controller.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QStatusBar>

#include "backend/runtime/backend.h"
#include "gui/console_controller.h"
#include "gui/console_recorder.h"
#include "gui/main_window.h"
#include "gui/qt_text.h"
#include "widgets/event_log_view.h"

namespace attendant::gui {
namespace {

constexpr int kStatusMs = 5000;

QString sourceTitle(const Backend& backend) {
  return qs(backend.sourceInfo().kind + ": " + backend.scenarioPath());
}

}  // namespace

QVector<widgets::ScenarioChoice> scenarioChoicesIn(const QString& directory) {
  QVector<widgets::ScenarioChoice> choices;
  const QDir dir(directory);
  for (const QFileInfo& file :
       dir.entryInfoList({"*.yaml", "*.yml"}, QDir::Files | QDir::Readable, QDir::Name)) {
    choices.append({file.completeBaseName(), file.filePath()});
  }
  return choices;
}

SimulationController::SimulationController(Backend& backend, ConsoleController& controller,
                                           MainWindow& window, QObject* parent)
    : QObject(parent), backend_(backend), controller_(controller), window_(window) {
  widgets::SimulationControls* controls = window_.simulationControls();
  controls->setCurrentScenario(qs(backend_.scenarioPath()));
  controls->setSeedInForce(backend_.seed());
  connect(controls, &widgets::SimulationControls::restartRequested, this,
          [this](const widgets::RestartRequest& request) { restart(request); });
  connect(controls, &widgets::SimulationControls::stepRequested, this, [this] { step(); });
}

void SimulationController::setScenarioDirectory(const QString& directory) {
  widgets::SimulationControls* controls = window_.simulationControls();
  controls->setScenarioDirectory(directory);
  controls->setScenarios(scenarioChoicesIn(directory));
  controls->setCurrentScenario(qs(backend_.scenarioPath()));
}

void SimulationController::setMode(Mode mode) {
  mode_ = mode;
  const QString reason =
      mode == Mode::kRemote
          ? tr("The remote robot's simulation runs where its backend runs (attendant-backend); "
               "this console cannot restart or step it")
      : mode == Mode::kReview
          ? tr("A recorded session is played from the timeline (play, step, seek), not restarted")
          : QString();
  window_.simulationControls()->setAvailable(mode == Mode::kSimulator, reason);
  window_.stepAction()->setEnabled(mode == Mode::kSimulator);
  window_.restartAction()->setEnabled(mode == Mode::kSimulator);
  window_.stepAction()->setToolTip(reason);
  window_.restartAction()->setToolTip(reason);
}

Status SimulationController::restart(const widgets::RestartRequest& request) {
  if (mode_ != Mode::kSimulator) {
    const Status refused = failedPrecondition("restart is unavailable here");
    report(refused, QString());
    return refused;
  }
  if (recorder_ != nullptr && recorder_->recording()) {
    const Status refused = failedPrecondition(
        "stop the recording first (File > Record session): a session holds one run");
    report(refused, QString());
    return refused;
  }
  const bool was_running = backend_.running();
  backend_.stop();
  controller_.discardPending();
  window_.statusBar()->showMessage(tr("restarting %1\u2026").arg(request.scenario_path));
  QApplication::setOverrideCursor(Qt::WaitCursor);
  QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);  // shows the message
  // Training a following scenario's user model takes a second or two; the
  // backend is stopped meanwhile, so nothing falls behind.
  const Status status = backend_.restart(request.scenario_path.toStdString(), request.seed);
  QApplication::restoreOverrideCursor();
  if (!status.isOk()) {
    // The old run is untouched: it goes on as it was.
    if (was_running) backend_.start(controller_.realtimeRate());
    report(
        Status(status.code(), "Cannot restart: " + status.message() + " (the current run goes on)"),
        QString());
    return status;
  }
  controller_.backendRestarted(sourceTitle(backend_));
  widgets::SimulationControls* controls = window_.simulationControls();
  controls->setCurrentScenario(qs(backend_.scenarioPath()));
  controls->setSeedInForce(backend_.seed());
  if (was_running) backend_.start(controller_.realtimeRate());
  report(Status::ok(), tr("restarted %1 with seed %2%3")
                           .arg(QFileInfo(request.scenario_path).completeBaseName())
                           .arg(backend_.seed())
                           .arg(controller_.paused() ? tr(" (paused at t = 0)") : QString()));
  return Status::ok();
}

Status SimulationController::step() {
  Status status = Status::ok();
  if (mode_ != Mode::kSimulator) {
    status = failedPrecondition("stepping is unavailable here");
  } else if (backend_.running()) {
    status = failedPrecondition("pause the simulation to step it (Simulation > Pause)");
  } else if (!backend_.step()) {
    status = failedPrecondition("the scenario has ended; Restart runs it again");
  }
  controller_.refresh();
  report(status, tr("stepped to t = %1 s").arg(backend_.now().toSeconds(), 0, 'f', 2));
  return status;
}

void SimulationController::report(const Status& status, const QString& done) {
  widgets::SimulationControls* controls = window_.simulationControls();
  if (status.isOk()) {
    controls->showMessage(done, false);
    window_.statusBar()->showMessage(done, kStatusMs);
    return;
  }
  const QString text = qs(status.message());
  controls->showMessage(text, true);
  window_.statusBar()->showMessage(text, kStatusMs);
  window_.eventLog()->append({backend_.now().toSeconds(), "warning", "console", text});
}

}  // namespace attendant::gui
