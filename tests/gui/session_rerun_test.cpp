// Re-running a reviewed session from the console with changed parameters
// and comparing the outcome: 8 s of wheelchair_human_led are recorded (the
// user points forward at 2 s and the robot pushes); the review re-runs them
// off the GUI thread. With the attitude monitor made touchy in the
// parameter panel (threshold 0.5, no minimum outlier duration) the re-run
// stops for a "collision" at about 7 s that the original never had; with a
// stricter pointing threshold it never starts pushing; with the parameters
// unchanged the re-run compares identical. A cancelled re-run stops within
// a step, keeps no file and leaves the console as it was.
#include <gtest/gtest.h>

#include <unistd.h>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProgressBar>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QToolButton>
#include <cstdio>
#include <memory>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/console_recorder.h"
#include "gui/main_window.h"
#include "gui/session_comparison_adapter.h"
#include "gui/session_rerun.h"
#include "gui/session_review.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/parameter_panel.h"
#include "widgets/session_comparison_view.h"
#include "widgets/timeline_widget.h"

namespace attendant::gui {
namespace {

constexpr double kRecordedS = 8.0;

class SessionRerunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    // Per process: ctest runs this suite's tests in parallel processes and
    // scratchDir() empties the folder it returns.
    path_ = new std::string(
        attendant::testing::scratchDir("session_rerun_" + std::to_string(getpid())) +
        "/recorded.mcap");
    BackendOptions options;
    options.scenario_path =
        attendant::testing::sourceDir() + "/sessions/scenarios/wheelchair_human_led.yaml";
    auto created = Backend::create(std::move(options));
    ASSERT_TRUE(created.isOk()) << created.status().message();
    MainWindow window;
    ConsoleRecorder recorder(*created.value(), window, "");
    ASSERT_TRUE(recorder.start(QString::fromStdString(*path_), /*lossless=*/true).isOk());
    created.value()->runUntil(Stamp::fromSeconds(kRecordedS));
    ASSERT_TRUE(recorder.stop().isOk());
  }
  static void TearDownTestSuite() { delete path_; }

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

  // Triggers File > Re-run and lets the GUI run until the comparison is
  // shown; returns how often the GUI got to process events meanwhile.
  int rerunAndWait() {
    QAction* action = window_->rerunAction();
    EXPECT_TRUE(action->isEnabled());
    bool compared = false;
    bool ok = false;
    auto connection =
        QObject::connect(review_.get(), &SessionReview::rerunCompared, [&](bool success) {
          compared = true;
          ok = success;
        });
    action->trigger();
    EXPECT_TRUE(review_->rerunning());
    EXPECT_FALSE(action->isEnabled()) << "one re-run at a time";
    int turns = 0;
    for (; turns < 3000 && !compared; ++turns) QTest::qWait(20);
    QObject::disconnect(connection);
    EXPECT_TRUE(compared) << "no comparison within 60 s";
    EXPECT_TRUE(ok);
    EXPECT_TRUE(action->isEnabled());
    return turns;
  }
  void editParameter(const QString& key, const QString& value) {
    emit window_->parameterPanel()->parameterEdited(key, value);
    ASSERT_EQ(qs(formatParamValue(backend_->config().get(key.toStdString()))), value);
  }
  static QString qs(const std::string& s) { return QString::fromStdString(s); }

  static std::string* path_;
  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<SessionReview> review_;
};

std::string* SessionRerunTest::path_ = nullptr;

TEST_F(SessionRerunTest, RerunWithTheSameParametersComparesIdentical) {
  EXPECT_TRUE(review_->changedParameters().isEmpty());
  const int turns = rerunAndWait();
  EXPECT_GT(turns, 2) << "the GUI kept processing events while the re-run ran";
  const widgets::SessionComparisonView* view = window_->comparisonView();
  EXPECT_TRUE(view->isVisibleTo(window_.get()));
  ASSERT_GE(view->rows().size(), 3);  // the start, the recognised gesture, pushing
  EXPECT_EQ(view->onlyLeftCount(), 0);
  EXPECT_EQ(view->onlyRightCount(), 0);
  for (const auto& row : view->rows()) {
    EXPECT_TRUE(row.left.present && row.right.present) << row.left.text.toStdString();
    EXPECT_EQ(row.left.text, row.right.text);
  }
  EXPECT_TRUE(view->summaryText().startsWith("identical")) << view->summaryText().toStdString();
  EXPECT_TRUE(view->noteText().contains("opened with")) << view->noteText().toStdString();
}

TEST_F(SessionRerunTest, RerunWithATouchyAttitudeMonitorStopsForACollisionTheOriginalNeverHad) {
  editParameter("attitude.threshold", "0.5");
  editParameter("attitude.min_outlier_duration", "0");
  const QString changes = review_->changedParameters();
  EXPECT_TRUE(changes.contains("attitude.threshold 2.5 \u2192 0.5")) << changes.toStdString();
  EXPECT_TRUE(changes.contains("attitude.min_outlier_duration")) << changes.toStdString();
  rerunAndWait();
  const widgets::SessionComparisonView* view = window_->comparisonView();
  EXPECT_TRUE(view->noteText().contains("attitude.threshold")) << view->noteText().toStdString();
  EXPECT_EQ(view->onlyLeftCount(), 0) << "everything the original did happens in the re-run too";
  EXPECT_GE(view->onlyRightCount(), 1);
  // The re-run's extra rows: the stop and its announcement, after walking
  // has been learnt for 5 s.
  bool collision = false;
  int first_extra = -1;
  for (int r = 0; r < view->rows().size(); ++r) {
    const widgets::ComparisonRow& row = view->rows()[r];
    if (!row.onlyRight()) continue;
    if (first_extra < 0) first_extra = r;
    EXPECT_GT(row.right.time_s, 6.0) << row.right.text.toStdString();
    collision = collision || row.right.text.contains("collision");
  }
  EXPECT_TRUE(collision);
  EXPECT_EQ(view->summaryText(), QString("0 events only in original, %1 only in re-run, %2 in both")
                                     .arg(view->onlyRightCount())
                                     .arg(view->rows().size() - view->onlyRightCount()));
  // The highlighted rows are drawn so, and clicking one seeks the original there.
  QTableWidget* table = view->table();
  ASSERT_GE(first_extra, 0);
  EXPECT_NE(table->item(first_extra, 3)->background(), table->item(0, 3)->background());
  EXPECT_TRUE(table->item(first_extra, 1)->text().isEmpty());
  const double at = view->rows()[first_extra].right.time_s;
  table->scrollToItem(table->item(first_extra, 3));
  const QRect cell = table->visualItemRect(table->item(first_extra, 3));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
  EXPECT_NEAR(backend_->now().toSeconds(), at, 1e-6);
  EXPECT_NEAR(window_->timeline()->currentTime(), at, 1e-6);
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(window_->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/console_rerun.png"));
}

// A parameter that is not live (the gesture recogniser's) is editable while
// viewing, since no stage runs then; the re-run uses it. Demanding a
// straighter arm than the user's 164 deg makes the re-run miss the
// pointing gesture: it never pushes.
TEST_F(SessionRerunTest, RerunWithAStricterGestureThresholdMissesThePointing) {
  ASSERT_TRUE(window_->parameterPanel()->submitEdit("escort.gesture_forward_min_deg", "170"));
  EXPECT_EQ(backend_->config().getDouble("escort.gesture_forward_min_deg"), 170.0);
  rerunAndWait();
  const widgets::SessionComparisonView* view = window_->comparisonView();
  EXPECT_EQ(view->onlyRightCount(), 0);
  EXPECT_GE(view->onlyLeftCount(), 3) << "recognition, command, pushing: only in the original";
  bool recognised_only_in_original = false;
  for (const auto& row : view->rows()) {
    if (row.onlyLeft() && row.left.kind == "recognition") recognised_only_in_original = true;
    if (row.left.present && row.right.present) EXPECT_LT(row.left.time_s, 1.0);
  }
  EXPECT_TRUE(recognised_only_in_original);
  EXPECT_TRUE(view->summaryText().startsWith(
      QString("%1 events only in original, 0 only in re-run").arg(view->onlyLeftCount())))
      << view->summaryText().toStdString();
}

// The worker stops after the step it is in: cancelled once a tenth of the
// session is re-run, it ends long before the end, and neither the output
// nor its partial file is left behind.
TEST_F(SessionRerunTest, CancelledRerunStopsEarlyAndKeepsNoFile) {
  const std::string dir =
      attendant::testing::scratchDir("session_rerun_cancel_" + std::to_string(getpid()));
  const std::string output = dir + "/cancelled.mcap";
  SessionRerun rerun;
  bool finished = false;
  bool ok = true;
  QString message;
  QObject::connect(&rerun, &SessionRerun::finished, [&](bool success, const QString& why) {
    finished = true;
    ok = success;
    message = why;
  });
  ASSERT_TRUE(rerun.start(*path_, backend_->config(), backend_->seed(), output).isOk());
  EXPECT_FALSE(rerun.cancelling());
  for (int turns = 0; turns < 3000 && rerun.progress() < 0.1; ++turns) QTest::qWait(5);
  ASSERT_GE(rerun.progress(), 0.1) << "the re-run did not get going";
  EXPECT_TRUE(QFileInfo::exists(QString::fromStdString(output + kPartialSuffix)))
      << "it records into the partial file while it runs";
  EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(output)));
  const double at_cancel = rerun.progress();
  QElapsedTimer since_cancel;
  since_cancel.start();
  rerun.cancel();
  EXPECT_TRUE(rerun.cancelling());
  for (int turns = 0; turns < 3000 && !finished; ++turns) QTest::qWait(5);
  ASSERT_TRUE(finished);
  std::printf("cancelled at %.1f %% of the session, stopped at %.1f %%, finished %lld ms later\n",
              100 * at_cancel, 100 * rerun.progress(),
              static_cast<long long>(since_cancel.elapsed()));
  EXPECT_FALSE(ok);
  EXPECT_TRUE(rerun.cancelled());
  EXPECT_FALSE(rerun.running());
  EXPECT_TRUE(message.contains("cancelled")) << message.toStdString();
  EXPECT_LT(rerun.progress(), 0.9) << "it ran on (nearly) to the end";
  EXPECT_TRUE(rerun.events().isEmpty());
  EXPECT_TRUE(QDir(QString::fromStdString(dir)).entryList(QDir::Files).isEmpty())
      << QDir(QString::fromStdString(dir)).entryList(QDir::Files).join(", ").toStdString();
  // A cancel with nothing going changes nothing.
  rerun.cancel();
  EXPECT_FALSE(rerun.cancelling());
}

// From the console: File > Cancel re-run (also the status bar's button) is
// there only while a re-run goes; after it the console is idle again, with
// no comparison shown, and the next re-run runs to the end as usual.
TEST_F(SessionRerunTest, CancelFromTheConsoleReturnsItToIdle) {
  QAction* rerun = window_->rerunAction();
  QAction* cancel = window_->cancelRerunAction();
  QToolButton* button = window_->cancelRerunButton();
  EXPECT_FALSE(cancel->isEnabled());
  EXPECT_FALSE(button->isVisibleTo(window_.get()));
  bool cancelled = false;
  QObject::connect(review_.get(), &SessionReview::rerunCancelled, [&] { cancelled = true; });
  bool compared = false;
  auto compared_connection = QObject::connect(review_.get(), &SessionReview::rerunCompared,
                                              [&](bool) { compared = true; });
  rerun->trigger();
  ASSERT_TRUE(review_->rerunning());
  EXPECT_FALSE(rerun->isEnabled());
  EXPECT_TRUE(cancel->isEnabled());
  EXPECT_TRUE(button->isVisibleTo(window_.get()));
  EXPECT_EQ(button->defaultAction(), cancel);
  // Let it get going (the status bar counts the percent), then cancel with the button.
  for (int turns = 0; turns < 3000; ++turns) {
    QTest::qWait(10);
    const QString shown = window_->statusBar()->currentMessage();
    if (shown.endsWith("%") && !shown.endsWith(" 0 %")) break;
  }
  EXPECT_TRUE(window_->rerunProgressBar()->isVisibleTo(window_.get()));
  EXPECT_GT(window_->rerunProgressBar()->value(), 0);
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(
      window_->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/console_rerun_running.png"));
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_TRUE(window_->statusBar()->currentMessage().startsWith("cancelling"))
      << window_->statusBar()->currentMessage().toStdString();
  EXPECT_FALSE(cancel->isEnabled()) << "one cancel is enough";
  for (int turns = 0; turns < 3000 && !cancelled; ++turns) QTest::qWait(10);
  ASSERT_TRUE(cancelled);
  EXPECT_FALSE(compared) << "a cancelled re-run is not compared";
  EXPECT_FALSE(review_->rerunning());
  EXPECT_TRUE(rerun->isEnabled());
  EXPECT_FALSE(cancel->isEnabled());
  EXPECT_FALSE(button->isVisibleTo(window_.get()));
  EXPECT_FALSE(window_->rerunProgressBar()->isVisibleTo(window_.get()));
  EXPECT_FALSE(window_->comparisonView()->isVisibleTo(window_.get()));
  EXPECT_EQ(window_->statusBar()->currentMessage(), QString("re-run cancelled"));
  QObject::disconnect(compared_connection);
  // Idle again: the next re-run runs to the end and compares identical.
  rerunAndWait();
  EXPECT_TRUE(window_->comparisonView()->summaryText().startsWith("identical"))
      << window_->comparisonView()->summaryText().toStdString();
}

TEST(SessionComparisonAdapterTest, UnmatchedEventsSitBetweenTheMatchesInTimeOrder) {
  using widgets::EventEntry;
  const QVector<EventEntry> original = {{0.0, "state", "escort", "waiting"},
                                        {2.0, "state", "escort", "pushing"},
                                        {3.0, "stop", "escort", "obstacle"},
                                        {5.0, "state", "escort", "turning"}};
  const QVector<EventEntry> rerun = {{0.0, "state", "escort", "waiting"},
                                     {2.0, "state", "escort", "pushing"},
                                     {2.5, "stop", "escort", "collision"},
                                     {5.0, "state", "escort", "turning"}};
  const auto rows = comparisonRows(original, rerun);
  ASSERT_EQ(rows.size(), 5);
  EXPECT_TRUE(rows[0].left.present && rows[0].right.present);
  EXPECT_TRUE(rows[1].left.present && rows[1].right.present);
  EXPECT_TRUE(rows[2].onlyRight());  // 2.5 s before 3 s
  EXPECT_TRUE(rows[2].right.text.contains("collision"));
  EXPECT_TRUE(rows[3].onlyLeft());
  EXPECT_TRUE(rows[4].left.present && rows[4].right.present);
  EXPECT_EQ(rows[4].left.kind, "state");
  // The same time to the millisecond counts as the same event.
  const QVector<EventEntry> noisy = {{2.0000001, "state", "escort", "pushing"}};
  EXPECT_FALSE(comparisonRows({original[1]}, noisy).front().onlyLeft());
}

}  // namespace
}  // namespace attendant::gui
