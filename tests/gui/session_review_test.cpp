// Recording a live run from the console and reviewing it: a deterministic
// 3 s of wheelchair_human_led is recorded to a scratch file, opened again as
// the console's source in view mode, and the timeline's and the event log's
// seeks must show the recorded state at the time sought.
#include "gui/session_review.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QTableView>
#include <QTest>

#include <map>
#include <memory>
#include <mutex>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/console_recorder.h"
#include "gui/dress_patch_adapter.h"
#include "gui/escort_overlay_adapter.h"
#include "gui/main_window.h"
#include "tests/support/scenario_backend.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/behavior_view.h"
#include "widgets/camera_view.h"
#include "widgets/diagnostics_bar.h"
#include "widgets/enrollment_panel.h"
#include "widgets/event_log_view.h"
#include "widgets/timeline_widget.h"

namespace attendant::gui {
namespace {

constexpr double kRecordedS = 3.0;

// The behaviour state a backend published, by time.
class StateHistory {
 public:
  explicit StateHistory(Backend& backend)
      : subscription_(backend.subscribe(topics::kBehaviorState,
                                        [this](const std::shared_ptr<const msg::BehaviorState>& s) {
                                          std::lock_guard<std::mutex> lock(mutex_);
                                          states_[s->header.stamp.ns()] = s->state;
                                        })) {}
  // The last state published at or before `t`.
  std::string at(double t) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = states_.upper_bound(Stamp::fromSeconds(t).ns());
    if (it == states_.begin()) return {};
    return std::prev(it)->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::int64_t, std::string> states_;
  Subscription subscription_;
};

class SessionReviewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    // Per process: ctest runs this suite's tests in parallel processes and
    // scratchDir() empties the folder it returns.
    path_ = new std::string(
        attendant::testing::scratchDir("session_review_" + std::to_string(getpid())) +
        "/recorded.mcap");
    record();
  }
  static void TearDownTestSuite() {
    delete path_;
    delete live_states_;
  }

  // The live console records 3 s; the operator sends GO_FORWARD at 0.5 s so
  // the state at 2 s differs from the state at the start.
  static void record() {
    auto created = attendant::testing::backendOnScenario("wheelchair_human_led.yaml");
    ASSERT_TRUE(created.isOk()) << created.status().message();
    std::unique_ptr<Backend> backend = std::move(created.value());
    live_states_ = new StateHistory(*backend);
    MainWindow window;
    ConsoleController controller(*backend, window, "live");
    ConsoleRecorder recorder(*backend, window, "");
    ASSERT_TRUE(recorder.start(QString::fromStdString(*path_), /*lossless=*/true).isOk());
    EXPECT_TRUE(recorder.recording());
    EXPECT_TRUE(window.recordAction()->isChecked());
    EXPECT_TRUE(recorder.indicator()->isVisibleTo(&window));
    backend->runUntil(Stamp::fromSeconds(0.5));
    controller.sendCommand("GO_FORWARD");
    backend->runUntil(Stamp::fromSeconds(kRecordedS));
    controller.refresh();
    EXPECT_GT(recorder.bytesWritten(), 0u);
    ASSERT_TRUE(recorder.stop().isOk());
    EXPECT_FALSE(window.recordAction()->isChecked());
    EXPECT_FALSE(recorder.indicator()->isVisibleTo(&window));
    EXPECT_GT(QFileInfo(QString::fromStdString(*path_)).size(), 10000);
  }

  void SetUp() override {
    BackendOptions options;
    options.session_path = *path_;
    options.replay_mode = "view";
    auto created = Backend::create(std::move(options));
    ASSERT_TRUE(created.isOk()) << created.status().message();
    backend_ = std::move(created.value());
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*backend_, *window_, "review");
    review_ = std::make_unique<SessionReview>(*backend_, *controller_, *window_);
    ASSERT_TRUE(review_->open(*path_).isOk());
    window_->show();
    QApplication::processEvents();
  }
  void TearDown() override {
    review_.reset();
    controller_.reset();
    window_.reset();
    backend_.reset();
  }
  QString shownTime() const { return window_->diagnosticsBar()->text(); }
  QString shownState() const { return window_->behaviorView()->currentState(); }

  static std::string* path_;
  static StateHistory* live_states_;
  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<SessionReview> review_;
};

std::string* SessionReviewTest::path_ = nullptr;
StateHistory* SessionReviewTest::live_states_ = nullptr;

TEST_F(SessionReviewTest, TimelineSeekShowsTheRecordedStateAtThatTime) {
  widgets::TimelineWidget* timeline = window_->timeline();
  EXPECT_TRUE(timeline->isVisibleTo(window_.get()));
  EXPECT_FALSE(window_->recordAction()->isEnabled());
  EXPECT_FALSE(window_->enrollmentPanel()->isEnabled()) << "nobody to enroll in a recording";
  EXPECT_NEAR(timeline->duration(), kRecordedS, 0.05);
  EXPECT_TRUE(review_->canSeek());

  const std::string at_2s = live_states_->at(2.0);
  const std::string at_start = live_states_->at(0.3);
  ASSERT_FALSE(at_2s.empty());
  ASSERT_NE(at_2s, at_start) << "the recording should change state before 2 s";

  emit timeline->seekRequested(2.0);
  EXPECT_NEAR(backend_->now().toSeconds(), 2.0, 1e-6);
  EXPECT_NEAR(timeline->currentTime(), 2.0, 1e-6);
  EXPECT_EQ(shownState().toStdString(), at_2s);
  EXPECT_TRUE(shownTime().contains("t = 2.00 s")) << shownTime().toStdString();
  EXPECT_FALSE(window_->cameraView()->image().isNull());  // the recorded camera frame

  // Back before the command: the earlier state again, with no transition
  // invented from the jump.
  emit timeline->seekRequested(0.3);
  EXPECT_EQ(shownState().toStdString(), at_start);
  EXPECT_TRUE(shownTime().contains("t = 0.30 s")) << shownTime().toStdString();

  // Frame steps move by the recorded tick.
  const double tick = backend_->tick().toSeconds();
  emit timeline->stepForward();
  EXPECT_NEAR(backend_->now().toSeconds(), 0.3 + tick, 1e-6);
  emit timeline->stepBack();
  emit timeline->stepBack();
  EXPECT_NEAR(backend_->now().toSeconds(), 0.3 - tick, 1e-6);
  EXPECT_NEAR(timeline->currentTime(), 0.3 - tick, 1e-6);
}

TEST_F(SessionReviewTest, EventLogHoldsTheSessionAndActivatingARowSeeksThere) {
  widgets::EventLogView* log = window_->eventLog();
  log->setKindFilter("command");
  ASSERT_GE(log->visibleRowCount(), 1);
  const widgets::EventEntry command = log->visibleEntry(0);
  EXPECT_NEAR(command.time_s, 0.5, 0.1);
  // The command is marked on the timeline too.
  bool marked = false;
  for (const auto& marker : window_->timeline()->markers()) {
    marked = marked || (marker.kind == "command" && marker.time_s == command.time_s);
  }
  EXPECT_TRUE(marked);

  // Double-click the row, as the operator would (the view activates an item
  // on a double click only after the press that selected it).
  auto* table = log->findChild<QTableView*>();
  ASSERT_NE(table, nullptr);
  const QModelIndex index = table->model()->index(0, 0);
  table->scrollTo(index);
  const QPoint centre = table->visualRect(index).center();
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, centre);
  QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, centre);
  EXPECT_NEAR(backend_->now().toSeconds(), command.time_s, 1e-6);
  EXPECT_NEAR(window_->timeline()->currentTime(), command.time_s, 1e-6);
  EXPECT_EQ(shownState().toStdString(), live_states_->at(command.time_s));
  log->setKindFilter(QString());

  // Replaying does not append the session's events a second time.
  const int rows = log->visibleRowCount();
  emit window_->timeline()->seekRequested(1.0);
  for (int i = 0; i < 20; ++i) emit window_->timeline()->stepForward();
  EXPECT_EQ(log->visibleRowCount(), rows);

  emit window_->timeline()->seekRequested(2.0);
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(window_->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/console_review.png"));
}

TEST_F(SessionReviewTest, SeekShowsTheRecordedEscortOverlays) {
  emit window_->timeline()->seekRequested(2.0);
  const widgets::CameraView* camera = window_->cameraView();
  for (const QString& name :
       {kBarModelLayer, kBarParticleLayer, kFaceFilterLayer, kGestureLayer, kDressPatchLayer}) {
    EXPECT_FALSE(camera->layer(name).items.isEmpty()) << name.toStdString();
    EXPECT_TRUE(camera->layerVisible(name)) << name.toStdString();
  }
  // Viewing runs no behaviour, yet the recorded escort's head camera places
  // the grip bar in the lower half of the image (the base's level chest
  // camera would put it below the image).
  for (const auto& item : camera->layer(kBarModelLayer).items) {
    for (const QPointF& p : item.points) {
      EXPECT_TRUE(QRectF(0, 240, 640, 240).contains(p)) << p.x() << ", " << p.y();
    }
  }
}

TEST_F(SessionReviewTest, PlayingAdvancesAndStopsAtTheEnd) {
  widgets::TimelineWidget* timeline = window_->timeline();
  emit timeline->seekRequested(kRecordedS - 0.4);
  timeline->setSpeed(4.0);
  emit timeline->playToggled(true);
  EXPECT_TRUE(review_->playing());
  EXPECT_TRUE(timeline->playing());
  // 0.4 s of session at 4x: about 0.1 s of wall time.
  for (int i = 0; i < 100 && review_->playing(); ++i) QTest::qWait(20);
  EXPECT_FALSE(review_->playing());
  EXPECT_FALSE(timeline->playing());
  EXPECT_NEAR(backend_->now().toSeconds(), kRecordedS, 0.05);
  // Play at the end starts over.
  emit timeline->playToggled(true);
  EXPECT_LT(backend_->now().toSeconds(), 1.0);
  emit timeline->playToggled(false);
  EXPECT_FALSE(backend_->running());
}

}  // namespace
}  // namespace attendant::gui
