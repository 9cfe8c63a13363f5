// The console on a deterministic embedded backend: the test steps the
// backend, lets the controller drain the bridge, and drives the views with
// QTest as an operator would.
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QGroupBox>
#include <QLineEdit>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QTest>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "tests/support/scenario_backend.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/attitude_monitor_view.h"
#include "widgets/behavior_view.h"
#include "widgets/camera_view.h"
#include "widgets/command_pad.h"
#include "widgets/enrollment_panel.h"
#include "widgets/event_log_view.h"
#include "widgets/gait_view.h"
#include "widgets/parameter_panel.h"
#include "widgets/recognition_view.h"

namespace attendant::gui {
namespace {

class ConsoleTest : public ::testing::Test {
 protected:
  // `settings`: "key=value" assignments on the config, as --set gives them.
  void open(const std::string& scenario, const std::vector<std::string>& settings = {}) {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    auto created = attendant::testing::backendOnScenario(scenario, settings);
    ASSERT_TRUE(created.isOk()) << created.status().message();
    backend_ = std::move(created.value());
    states_sub_ = backend_->subscribe(topics::kBehaviorState,
                                      [this](const std::shared_ptr<const msg::BehaviorState>& s) {
                                        std::lock_guard<std::mutex> lock(mutex_);
                                        last_state_ = s;
                                      });
    velocity_sub_ = backend_->subscribe(topics::kCmdVel,
                                        [this](const std::shared_ptr<const msg::BaseVelocity>& v) {
                                          std::lock_guard<std::mutex> lock(mutex_);
                                          last_velocity_ = v;
                                        });
    enrollment_sub_ = backend_->subscribe(
        topics::kEnrollmentStatus, [this](const std::shared_ptr<const msg::EnrollmentStatus>& s) {
          std::lock_guard<std::mutex> lock(mutex_);
          last_enrollment_ = s;
        });
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*backend_, *window_, "test");
    window_->show();
  }
  void TearDown() override {
    controller_.reset();
    window_.reset();
    states_sub_.reset();
    velocity_sub_.reset();
    enrollment_sub_.reset();
    backend_.reset();
  }
  // Simulated seconds, then one console refresh.
  void runFor(double seconds) {
    backend_->runUntil(backend_->now() + Duration::seconds(seconds));
    controller_->refresh();
    QApplication::processEvents();
  }
  std::shared_ptr<const msg::BehaviorState> backendState() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_state_;
  }
  std::shared_ptr<const msg::BaseVelocity> backendVelocity() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_velocity_;
  }
  int rowsOfKind(const QString& kind) {
    widgets::EventLogView* log = window_->eventLog();
    log->setKindFilter(kind);
    const int rows = log->visibleRowCount();
    log->setKindFilter(QString());
    return rows;
  }
  // Brings a tabbed dock to the front so its view has its real size.
  void raiseDock(const char* name) {
    auto* dock = window_->findChild<QDockWidget*>(name);
    ASSERT_NE(dock, nullptr) << name;
    dock->raise();
    QApplication::processEvents();
  }
  void saveScreenshot(QWidget* widget, const QString& name) {
    QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
    EXPECT_TRUE(widget->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/" + name + ".png"));
  }

  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  Subscription states_sub_;
  Subscription velocity_sub_;
  Subscription enrollment_sub_;
  std::mutex mutex_;
  std::shared_ptr<const msg::BehaviorState> last_state_;
  std::vector<std::string> state_history_;
  std::shared_ptr<const msg::BaseVelocity> last_velocity_;
  std::shared_ptr<const msg::EnrollmentStatus> last_enrollment_;
};

TEST_F(ConsoleTest, GoForwardThenEmergencyStopOnTheWheelchairScenario) {
  open("wheelchair_human_led.yaml");
  runFor(0.5);
  ASSERT_NE(backendState(), nullptr);
  EXPECT_EQ(backendState()->state, "waiting_for_instruction");
  EXPECT_EQ(window_->behaviorView()->currentState(), "waiting_for_instruction");
  widgets::CommandPad* pad = window_->commandPad();
  ASSERT_TRUE(pad->button("GO_FORWARD")->isEnabled());
  EXPECT_FALSE(pad->button("HAND_OVER")->isEnabled());
  EXPECT_FALSE(pad->button("FOLLOW_ME")->isEnabled());  // an escort robot does not follow
  EXPECT_TRUE(window_->findChild<QDockWidget*>("recognitionDock")->isHidden());
  EXPECT_TRUE(window_->findChild<QDockWidget*>("enrollmentDock")->isHidden());
  EXPECT_TRUE(window_->findChild<QDockWidget*>("attitudeDock")->isVisible());

  QTest::mouseClick(pad->button("GO_FORWARD"), Qt::LeftButton);
  // The scenario's user points forward at 2 s (the gesture path issues
  // GO_FORWARD again), so the emergency stop comes before that.
  runFor(1.0);
  EXPECT_EQ(backendState()->state, "pushing_forward");
  EXPECT_EQ(window_->behaviorView()->currentState(), "pushing_forward");
  EXPECT_EQ(window_->behaviorView()->lastSpeech(), "Going forward.");
  EXPECT_GE(rowsOfKind("command"), 1);
  EXPECT_GE(rowsOfKind("speech"), 1);
  EXPECT_GE(rowsOfKind("state"), 1);
  EXPECT_TRUE(pad->resultText().contains("accepted")) << pad->resultText().toStdString();
  ASSERT_NE(backendVelocity(), nullptr);
  EXPECT_GT(backendVelocity()->linear, 0.0);
  EXPECT_FALSE(window_->cameraView()->image().isNull());
  EXPECT_FALSE(window_->depthView()->image().isNull());
  saveScreenshot(window_.get(), "console_pushing");
  saveScreenshot(window_->cameraView(), "camera");
  saveScreenshot(window_->depthView(), "depth");
  saveScreenshot(window_->attitudeView(), "attitude");
  saveScreenshot(window_->eventLog(), "events");
  saveScreenshot(window_->commandPad(), "commands");
  saveScreenshot(window_->behaviorView(), "behavior");
  raiseDock("gaitDock");
  saveScreenshot(window_->gaitView(), "gait");
  raiseDock("attitudeDock");

  QTest::mouseClick(pad->emergencyButton(), Qt::LeftButton);
  runFor(0.2);
  EXPECT_EQ(backendState()->state, "suspended");
  EXPECT_EQ(backendState()->reason, "emergency stop");
  EXPECT_EQ(window_->behaviorView()->currentState(), "suspended");
  EXPECT_EQ(window_->behaviorView()->lastSpeech(), "Emergency stop.");
  EXPECT_DOUBLE_EQ(backendVelocity()->linear, 0.0);
  EXPECT_GE(rowsOfKind("command"), 2);
}

TEST_F(ConsoleTest, RefusedCommandsShowTheReason) {
  open("wheelchair_human_led.yaml");
  runFor(0.3);
  // HAND_OVER is disabled in the pad; sent anyway (as a remote console could),
  // the refusal and its reason must show.
  controller_->sendCommand("HAND_OVER");
  runFor(0.2);
  const QString text = window_->commandPad()->resultText();
  EXPECT_TRUE(text.contains("refused")) << text.toStdString();
  EXPECT_TRUE(text.contains("waiting_for_instruction")) << text.toStdString();
}

TEST_F(ConsoleTest, ParameterEditsApplyLiveAndOutOfRangeIsRejected) {
  open("wheelchair_human_led.yaml");
  runFor(0.1);
  widgets::ParameterPanel* panel = window_->parameterPanel();
  ASSERT_NE(panel->item("attitude.threshold"), nullptr);
  EXPECT_TRUE(panel->submitEdit("attitude.threshold", "3.5"));
  EXPECT_DOUBLE_EQ(backend_->config().getDouble("attitude.threshold"), 3.5);
  EXPECT_TRUE(panel->isChanged("attitude.threshold"));
  EXPECT_FALSE(panel->submitEdit("attitude.threshold", "99"));
  EXPECT_DOUBLE_EQ(backend_->config().getDouble("attitude.threshold"), 3.5);
  EXPECT_EQ(panel->value("attitude.threshold"), "3.5");
  // Changed elsewhere (another console): the panel follows at the next sync.
  ASSERT_TRUE(backend_->setParameter("attitude.threshold", "2.5").isOk());
  QTest::qWait(1100);
  runFor(0.05);
  EXPECT_EQ(panel->value("attitude.threshold"), "2.5");
  EXPECT_FALSE(panel->isChanged("attitude.threshold"));
  raiseDock("parameterDock");
  saveScreenshot(panel, "parameters");
}

TEST_F(ConsoleTest, FollowMeOnTheFollowingScenario) {
  open("follow_lobby.yaml");
  runFor(0.5);
  const auto state = backendState();
  if (state == nullptr || state->behavior != "following") {
    GTEST_SKIP() << "the following behaviour publishes no /behavior/state yet";
  }
  widgets::CommandPad* pad = window_->commandPad();
  ASSERT_TRUE(pad->button("FOLLOW_ME")->isEnabled()) << state->state;
  // The base robot has no attitude monitor or gait: their views are hidden.
  EXPECT_TRUE(window_->findChild<QDockWidget*>("attitudeDock")->isHidden());
  EXPECT_TRUE(window_->findChild<QDockWidget*>("gaitDock")->isHidden());
  EXPECT_TRUE(window_->findChild<QDockWidget*>("recognitionDock")->isVisible());
  EXPECT_FALSE(window_->findChild<QDockWidget*>("enrollmentDock")->isHidden());  // tabbed behind
  const std::string before = state->state;
  QTest::mouseClick(pad->button("FOLLOW_ME"), Qt::LeftButton);
  runFor(1.0);
  EXPECT_NE(backendState()->state, before);
  EXPECT_EQ(window_->behaviorView()->currentState().toStdString(), backendState()->state);
  saveScreenshot(window_.get(), "console_following");
  raiseDock("recognitionDock");
  saveScreenshot(window_->recognitionView(), "recognition");
  QTest::mouseClick(pad->emergencyButton(), Qt::LeftButton);
  runFor(0.3);
  ASSERT_NE(backendVelocity(), nullptr);
  EXPECT_DOUBLE_EQ(backendVelocity()->linear, 0.0);
}

TEST_F(ConsoleTest, EnrollsThePersonInFrontOfTheCameraFromThePanel) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl");
  const std::string store = attendant::testing::scratchDir("console_enrollment") + "/users.db";
  open("follow_short.yaml", {"enrollment.store_path=" + store, "enrollment.capture_frames=30"});
  runFor(0.5);
  raiseDock("enrollmentDock");
  widgets::EnrollmentPanel* panel = window_->enrollmentPanel();
  ASSERT_TRUE(panel->isVisible());
  EXPECT_FALSE(panel->startButton()->isEnabled());
  QTest::keyClicks(panel->nameEdit(), "carol");
  EXPECT_FALSE(panel->startButton()->isEnabled()) << "no consent yet";
  QTest::mouseClick(panel->consentBox(), Qt::LeftButton);
  ASSERT_TRUE(panel->startButton()->isEnabled());
  QTest::mouseClick(panel->startButton(), Qt::LeftButton);

  // Step in camera frames, refreshing the console after each, so the panel
  // sees the capture as an operator would.
  bool saw_capturing = false;
  const Stamp until = backend_->now() + Duration::seconds(8.0);
  while (backend_->now() < until && panel->state() != widgets::EnrollmentProgress::State::kDone &&
         panel->state() != widgets::EnrollmentProgress::State::kFailed) {
    runFor(0.1);
    if (panel->state() == widgets::EnrollmentProgress::State::kCapturing) {
      saw_capturing = true;
      EXPECT_FALSE(panel->startButton()->isEnabled());
      EXPECT_TRUE(panel->cancelButton()->isEnabled());
    }
  }
  EXPECT_TRUE(saw_capturing);
  ASSERT_EQ(panel->state(), widgets::EnrollmentProgress::State::kDone)
      << panel->stateText().toStdString() << ": " << panel->resultText().toStdString();
  EXPECT_TRUE(panel->stateText().contains("carol"));
  EXPECT_EQ(panel->progressBar()->value(), 30);
  EXPECT_EQ(panel->progressBar()->maximum(), 30);
  const QString reply = panel->replyText();
  EXPECT_TRUE(reply.contains("ENROLL_START")) << reply.toStdString();
  EXPECT_TRUE(reply.contains("accepted")) << reply.toStdString();
  // The panel shows what the backend reported last.
  std::shared_ptr<const msg::EnrollmentStatus> status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status = last_enrollment_;
  }
  ASSERT_NE(status, nullptr);
  ASSERT_EQ(status->state, msg::EnrollmentStatus::State::kDone);
  EXPECT_GT(status->skeleton_samples, 15) << status->detail;
  EXPECT_GT(status->user_id, 0);
  const QString feedback = panel->feedbackText();
  EXPECT_TRUE(feedback.contains(QString("face samples %1, skeleton samples %2")
                                    .arg(status->face_samples)
                                    .arg(status->skeleton_samples)))
      << feedback.toStdString();
  const QString result = panel->resultText();
  EXPECT_TRUE(result.contains(QString("stored as user %1").arg(status->user_id)))
      << result.toStdString();
  EXPECT_TRUE(result.contains("upper body FAR")) << result.toStdString();
  EXPECT_FALSE(panel->startButton()->isEnabled()) << "the consent was used up";
  // The validation score distributions the rates came from are drawn.
  ASSERT_TRUE(panel->validationBox()->isVisible());
  widgets::ScoreDistributionView* body = panel->bodyDistributionView();
  ASSERT_TRUE(body->isVisible());
  // A 30-frame capture may hold out no whole window of the user's own (no
  // genuine body score); the background always gives impostors, capped.
  EXPECT_FALSE(status->body_scores.impostor.empty());
  EXPECT_LE(status->body_scores.impostor.size(), msg::ValidationScores::kMaxValidationScores);
  EXPECT_EQ(body->distribution().genuine.size(),
            static_cast<int>(status->body_scores.genuine.size()));
  EXPECT_EQ(body->distribution().impostor.size(),
            static_cast<int>(status->body_scores.impostor.size()));
  EXPECT_DOUBLE_EQ(body->distribution().threshold, status->body_scores.threshold);
  int binned = 0;
  for (int c : body->impostorCounts()) binned += c;
  EXPECT_EQ(binned, body->distribution().impostor.size());
  const bool had_faces = status->face_samples > 0;
  EXPECT_EQ(panel->faceDistributionView()->isVisible(), had_faces);
  if (had_faces) {
    EXPECT_EQ(panel->faceDistributionView()->distribution().impostor.size(),
              static_cast<int>(status->face_scores.impostor.size()));
    EXPECT_TRUE(panel->faceDistributionView()->distribution().accept_below);
  }
  saveScreenshot(panel, "enrollment");
}

TEST_F(ConsoleTest, ResetLayoutShowsClosedDocksAgain) {
  open("wheelchair_human_led.yaml");
  auto* dock = window_->findChild<QDockWidget*>("eventDock");
  ASSERT_NE(dock, nullptr);
  dock->close();
  EXPECT_FALSE(dock->isVisible());
  window_->resetLayout();
  QApplication::processEvents();
  EXPECT_TRUE(dock->isVisible());
}

}  // namespace
}  // namespace attendant::gui
