// The GUI-thread work meter counts what a refresh causes in the event loop
// (repaints, zero timers), not only the refresh itself.
#include "gui/frame_work_meter.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QEventLoop>
#include <QTimer>
#include <QWidget>
#include <chrono>
#include <thread>

#include "tests/widgets/qt_test_app.h"
#include "widgets/diagnostics_bar.h"

namespace attendant::gui {
namespace {

constexpr auto kPaintCost = std::chrono::milliseconds(15);

// Runs the event loop as exec() does.
void runLoopFor(int ms) {
  QEventLoop loop;
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  loop.exec();
}

// A widget whose repaint takes kPaintCost.
class SlowPaint : public QWidget {
 public:
  int paints = 0;

 protected:
  void paintEvent(QPaintEvent*) override {
    ++paints;
    std::this_thread::sleep_for(kPaintCost);
  }
};

TEST(FrameWorkMeterTest, AFrameEndsAfterTheRepaintsAndQueuedWorkItCaused) {
  attendant::testing::qtTestApp();
  SlowPaint widget;
  widget.resize(100, 100);
  widget.show();
  runLoopFor(20);
  FrameWorkMeter meter(10);
  EXPECT_EQ(meter.summary().count, 0u);

  const int paints_before = widget.paints;
  bool deferred_ran = false;
  meter.beginFrame();
  widget.update();  // what a refresh does: the paint itself comes later,
  QTimer::singleShot(0, &widget, [&deferred_ran] {  // as does the 3D render
    deferred_ran = true;
    std::this_thread::sleep_for(kPaintCost);
  });
  meter.endFrame();
  EXPECT_EQ(meter.summary().count, 0u) << "not ended before the loop ran";
  runLoopFor(50);
  ASSERT_EQ(meter.summary().count, 1u);
  EXPECT_GT(widget.paints, paints_before);
  EXPECT_TRUE(deferred_ran);
  EXPECT_GE(meter.summary().p50_ms, 30.0) << "the repaint and the deferred work are counted";
}

TEST(FrameWorkMeterTest, ARefreshBeforeTheEndArrivedEndsThePreviousFrame) {
  attendant::testing::qtTestApp();
  FrameWorkMeter meter(10);
  meter.beginFrame();
  meter.endFrame();
  meter.beginFrame();  // called directly: the first frame ends here
  EXPECT_EQ(meter.summary().count, 1u);
  meter.endFrame();
  runLoopFor(20);
  EXPECT_EQ(meter.summary().count, 2u);
  runLoopFor(20);
  EXPECT_EQ(meter.summary().count, 2u) << "the first frame's late end records nothing";
}

TEST(FrameWorkMeterTest, TheDiagnosticsBarShowsP50AndP99) {
  attendant::testing::qtTestApp();
  widgets::DiagnosticsBar bar;
  widgets::DiagnosticsSummary summary;
  summary.gui_frame_p50_ms = 2.25;
  summary.gui_frame_p99_ms = 17.5;
  summary.gui_frames = 300;
  bar.setSummary(summary);
  EXPECT_TRUE(bar.text().contains("GUI p50 2.3 ms, p99 17.5 ms/frame")) << bar.text().toStdString();
}

}  // namespace
}  // namespace attendant::gui
