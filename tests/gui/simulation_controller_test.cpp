// The simulation tool bar on a deterministic embedded backend: Restart with a
// scenario and seed, a scenario that fails to load, Step, and the modes in
// which none of it is offered.
#include "gui/simulation_controller.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <fstream>
#include <memory>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/console_recorder.h"
#include "gui/main_window.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/behavior_view.h"
#include "widgets/event_log_view.h"
#include "widgets/simulation_controls.h"

namespace attendant::gui {
namespace {

QString scenarioPath(const char* name) {
  return QString::fromStdString(attendant::testing::sourceDir() + "/sessions/scenarios/") + name;
}

class SimulationControllerTest : public ::testing::Test {
 protected:
  void open(const char* scenario) {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    BackendOptions options;
    options.scenario_path = scenarioPath(scenario).toStdString();
    auto created = Backend::create(std::move(options));
    ASSERT_TRUE(created.isOk()) << created.status().message();
    backend_ = std::move(created.value());
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*backend_, *window_, "test");
    simulation_ = std::make_unique<SimulationController>(*backend_, *controller_, *window_);
    simulation_->setScenarioDirectory(scenarioPath(""));
    window_->show();
  }
  void TearDown() override {
    simulation_.reset();
    controller_.reset();
    window_.reset();
    backend_.reset();
  }
  void runFor(double seconds) {
    backend_->runUntil(backend_->now() + Duration::seconds(seconds));
    controller_->refresh();
    QApplication::processEvents();
  }
  int rowsOfKind(const QString& kind) {
    widgets::EventLogView* log = window_->eventLog();
    log->setKindFilter(kind);
    const int rows = log->visibleRowCount();
    log->setKindFilter(QString());
    return rows;
  }
  void saveScreenshot(const QString& name) {
    QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
    EXPECT_TRUE(window_->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/" + name + ".png"));
  }
  widgets::SimulationControls* controls() { return window_->simulationControls(); }
  // The new run is built on a worker thread: wait until it is in force.
  void waitForRestart() {
    for (int i = 0; i < 6000 && simulation_->restarting(); ++i) QTest::qWait(10);
    ASSERT_FALSE(simulation_->restarting()) << "the restart did not finish within 60 s";
    QApplication::processEvents();
  }
  Status restartAndWait(const widgets::RestartRequest& request) {
    const Status started = simulation_->restart(request);
    if (!started.isOk()) return started;
    waitForRestart();
    return simulation_->lastRestart();
  }

  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<SimulationController> simulation_;
};

TEST_F(SimulationControllerTest, RestartRunsTheScenarioAgainWithTheTypedSeed) {
  open("wheelchair_gestures.yaml");
  EXPECT_GE(controls()->scenarioBox()->count(), 5) << "the files of sessions/scenarios";
  EXPECT_EQ(controls()->scenarioBox()->currentText(), "wheelchair_gestures");
  runFor(1.0);
  ASSERT_FALSE(window_->behaviorView()->currentState().isEmpty());

  controls()->seedEdit()->setText("99");
  QTest::mouseClick(controls()->restartButton(), Qt::LeftButton);
  waitForRestart();
  EXPECT_EQ(backend_->now().ns(), 0);
  EXPECT_EQ(backend_->seed(), 99u);
  EXPECT_FALSE(controls()->messageIsError()) << controls()->messageText().toStdString();
  EXPECT_TRUE(controls()->messageText().contains("seed 99"));
  EXPECT_EQ(rowsOfKind("simulation"), 1);
  EXPECT_TRUE(window_->behaviorView()->currentState().isEmpty()) << "views start afresh";
  runFor(0.5);
  EXPECT_FALSE(window_->behaviorView()->currentState().isEmpty()) << "and follow the new run";
  saveScreenshot("simulation_restarted");
}

TEST_F(SimulationControllerTest, AScenarioThatFailsToLoadIsReportedAndTheRunGoesOn) {
  open("wheelchair_gestures.yaml");
  runFor(0.5);
  QTemporaryDir dir;
  const QString broken = dir.filePath("broken.yaml");
  std::ofstream(broken.toStdString()) << "name: broken\nduration: soon\n";
  controls()->setFilePicker([&broken](const QString&) { return broken; });
  QTest::mouseClick(controls()->browseButton(), Qt::LeftButton);
  ASSERT_EQ(controls()->selectedScenario(), broken);
  window_->restartAction()->trigger();  // F5
  waitForRestart();
  EXPECT_TRUE(controls()->messageIsError());
  const std::string message = controls()->messageText().toStdString();
  EXPECT_NE(message.find("broken.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("the current run goes on"), std::string::npos) << message;
  EXPECT_EQ(rowsOfKind("warning"), 1);
  EXPECT_NEAR(backend_->now().toSeconds(), 0.5, 1e-9);
  EXPECT_EQ(backend_->scenarioPath(), scenarioPath("wheelchair_gestures.yaml").toStdString());
  runFor(0.5);
  EXPECT_NEAR(backend_->now().toSeconds(), 1.0, 1e-9);
  saveScreenshot("simulation_restart_error");
}

TEST_F(SimulationControllerTest, RestartOnTheOtherBehaviourShowsItsViews) {
  open("wheelchair_gestures.yaml");
  runFor(0.3);
  EXPECT_TRUE(window_->findChild<QDockWidget*>("attitudeDock")->isVisible());
  controls()->setCurrentScenario(scenarioPath("follow_short.yaml"));
  ASSERT_TRUE(restartAndWait({controls()->selectedScenario(), std::nullopt}).isOk());
  EXPECT_EQ(window_->behaviorView()->behavior(), "following");
  EXPECT_TRUE(window_->findChild<QDockWidget*>("attitudeDock")->isHidden());
  EXPECT_TRUE(window_->findChild<QDockWidget*>("recognitionDock")->isVisible());
  EXPECT_TRUE(window_->windowTitle().contains("follow_short.yaml"));
  runFor(0.5);
  EXPECT_FALSE(window_->behaviorView()->currentState().isEmpty());
}

// A following scenario trains its user model for a second or more: the
// console goes on painting and answering meanwhile, with the controls that
// would run the old run disabled.
TEST_F(SimulationControllerTest, RestartBuildsTheNewRunWithoutBlockingTheConsole) {
  open("wheelchair_gestures.yaml");
  runFor(0.3);
  int ticks = 0;
  QTimer ticker;
  QObject::connect(&ticker, &QTimer::timeout, [&ticks] { ++ticks; });
  ticker.start(10);
  int ticks_when_done = -1;
  QObject::connect(simulation_.get(), &SimulationController::restartFinished,
                   [&](bool) { ticks_when_done = ticks; });
  ASSERT_TRUE(simulation_->restart({scenarioPath("follow_short.yaml"), std::nullopt}).isOk());
  EXPECT_TRUE(simulation_->restarting());
  EXPECT_FALSE(controls()->restartButton()->isEnabled());
  EXPECT_FALSE(window_->stepAction()->isEnabled());
  EXPECT_EQ(simulation_->restart({scenarioPath("follow_short.yaml"), 1}).code(),
            StatusCode::kFailedPrecondition)
      << "one restart at a time";
  waitForRestart();
  EXPECT_TRUE(simulation_->lastRestart().isOk()) << simulation_->lastRestart().message();
  EXPECT_GT(ticks_when_done, 5) << "the event loop ran while the new run was built";
  EXPECT_EQ(window_->behaviorView()->behavior(), "following");
  EXPECT_TRUE(controls()->restartButton()->isEnabled());
  EXPECT_TRUE(window_->stepAction()->isEnabled());
  EXPECT_EQ(backend_->now().ns(), 0);
}

TEST_F(SimulationControllerTest, StepAdvancesOneTick) {
  open("wheelchair_gestures.yaml");
  runFor(0.2);
  const Stamp before = backend_->now();
  window_->stepAction()->trigger();  // F6
  EXPECT_EQ(backend_->now(), before + backend_->tick());
  ASSERT_TRUE(simulation_->step().isOk());
  EXPECT_EQ(backend_->now(), before + backend_->tick() + backend_->tick());
  EXPECT_TRUE(controls()->messageText().contains("stepped to t = 0.22"))
      << controls()->messageText().toStdString();
}

TEST_F(SimulationControllerTest, InRealTimeARestartKeepsRunningOrStaysPaused) {
  open("wheelchair_gestures.yaml");
  controller_->setRealtimeRate(2.0);
  backend_->start(2.0);
  QTest::qWait(300);
  ASSERT_TRUE(restartAndWait({scenarioPath("wheelchair_gestures.yaml"), 4}).isOk());
  EXPECT_TRUE(backend_->running());
  QTest::qWait(200);
  controller_->refresh();
  EXPECT_GT(backend_->now().toSeconds(), 0.0);

  window_->pauseAction()->setChecked(true);
  EXPECT_FALSE(backend_->running());
  EXPECT_EQ(controls()->pauseButton()->text(), "Resume");
  ASSERT_TRUE(restartAndWait({scenarioPath("wheelchair_gestures.yaml"), 4}).isOk());
  EXPECT_FALSE(backend_->running()) << "a paused simulation stays paused";
  EXPECT_TRUE(controls()->messageText().contains("paused at t = 0"));
  ASSERT_TRUE(controls()->stepButton()->isEnabled());
  QTest::mouseClick(controls()->stepButton(), Qt::LeftButton);
  EXPECT_EQ(backend_->now(), Stamp() + backend_->tick());
  QTest::mouseClick(controls()->pauseButton(), Qt::LeftButton);  // Resume
  EXPECT_FALSE(window_->pauseAction()->isChecked());
  EXPECT_TRUE(backend_->running());
  backend_->stop();
}

TEST_F(SimulationControllerTest, RestartIsRefusedWhileRecording) {
  open("wheelchair_gestures.yaml");
  ConsoleRecorder recorder(*backend_, *window_, backend_->scenarioPath());
  simulation_->setRecorder(&recorder);
  QTemporaryDir dir;
  ASSERT_TRUE(recorder.start(dir.filePath("run.mcap"), true).isOk());
  runFor(0.2);
  const Status refused = simulation_->restart({scenarioPath("wheelchair_gestures.yaml"), 3});
  EXPECT_EQ(refused.code(), StatusCode::kFailedPrecondition);
  EXPECT_TRUE(controls()->messageText().contains("recording"));
  EXPECT_NEAR(backend_->now().toSeconds(), 0.2, 1e-9);
  ASSERT_TRUE(recorder.stop().isOk());
  EXPECT_TRUE(restartAndWait({scenarioPath("wheelchair_gestures.yaml"), 3}).isOk());
}

TEST_F(SimulationControllerTest, RemoteAndReviewModesSayWhyNothingIsOffered) {
  open("wheelchair_gestures.yaml");
  simulation_->setMode(SimulationController::Mode::kReview);
  EXPECT_FALSE(controls()->restartButton()->isEnabled());
  EXPECT_TRUE(controls()->restartButton()->toolTip().contains("timeline"));
  EXPECT_FALSE(window_->restartAction()->isEnabled());
  EXPECT_FALSE(window_->stepAction()->isEnabled());
  EXPECT_FALSE(simulation_->restart({scenarioPath("wheelchair_gestures.yaml"), 1}).isOk());
  EXPECT_FALSE(simulation_->step().isOk());
  EXPECT_EQ(backend_->now().ns(), 0);

  simulation_->setMode(SimulationController::Mode::kRemote);
  EXPECT_FALSE(controls()->seedEdit()->isEnabled());
  EXPECT_TRUE(controls()->seedEdit()->toolTip().contains("remote robot"));
  simulation_->setMode(SimulationController::Mode::kSimulator);
  EXPECT_TRUE(controls()->restartButton()->isEnabled());
}

}  // namespace
}  // namespace attendant::gui
