#include "gui/simulation_controller.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QStatusBar>
#include <memory>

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

SimulationController::~SimulationController() {
  closing_ = true;
  if (worker_.joinable()) worker_.join();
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
  if (restarting()) {
    const Status refused = failedPrecondition("a restart is under way");
    report(refused, QString());
    return refused;
  }
  was_running_ = backend_.running();
  backend_.stop();
  controller_.discardPending();
  window_.statusBar()->showMessage(tr("restarting %1\u2026").arg(request.scenario_path));
  setRestarting(true);
  const std::string path = request.scenario_path.toStdString();
  const std::optional<std::uint64_t> seed = request.seed;
  const QString scenario_path = request.scenario_path;
  worker_ = std::thread([this, path, seed, scenario_path] {
    auto plan = std::make_shared<Result<Backend::RestartPlan>>(backend_.prepareRestart(path, seed));
    QMetaObject::invokeMethod(
        this,
        [this, plan, scenario_path] {
          if (!closing_) finishRestart(std::move(*plan), scenario_path);
        },
        Qt::QueuedConnection);
  });
  return Status::ok();
}

void SimulationController::finishRestart(Result<Backend::RestartPlan> plan,
                                         const QString& scenario_path) {
  worker_.join();
  setRestarting(false);
  Status status = plan.isOk() ? backend_.commitRestart(std::move(plan).value()) : plan.status();
  if (!status.isOk()) {
    // The old run is untouched: it goes on as it was.
    if (was_running_) backend_.start(controller_.realtimeRate());
    last_restart_ = status;
    report(
        Status(status.code(), "Cannot restart: " + status.message() + " (the current run goes on)"),
        QString());
    emit restartFinished(false);
    return;
  }
  controller_.backendRestarted(sourceTitle(backend_));
  widgets::SimulationControls* controls = window_.simulationControls();
  controls->setCurrentScenario(qs(backend_.scenarioPath()));
  controls->setSeedInForce(backend_.seed());
  if (was_running_) backend_.start(controller_.realtimeRate());
  last_restart_ = Status::ok();
  report(Status::ok(), tr("restarted %1 with seed %2%3")
                           .arg(QFileInfo(scenario_path).completeBaseName())
                           .arg(backend_.seed())
                           .arg(controller_.paused() ? tr(" (paused at t = 0)") : QString()));
  emit restartFinished(true);
}

void SimulationController::setRestarting(bool restarting) {
  // The old run must not step or run while the new one is built: its
  // stages are on the bus already.
  const QString reason = restarting ? tr("restarting: the new run is being built") : QString();
  window_.simulationControls()->setAvailable(!restarting && mode_ == Mode::kSimulator, reason);
  window_.stepAction()->setEnabled(!restarting && mode_ == Mode::kSimulator);
  window_.restartAction()->setEnabled(!restarting && mode_ == Mode::kSimulator);
  if (restarting) {
    pause_was_enabled_ = window_.pauseAction()->isEnabled();
    window_.pauseAction()->setEnabled(false);
    QApplication::setOverrideCursor(Qt::BusyCursor);
  } else {
    window_.pauseAction()->setEnabled(pause_was_enabled_);
    QApplication::restoreOverrideCursor();
  }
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
