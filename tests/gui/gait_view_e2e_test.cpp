// The Gait view in the console on the wheelchair scenario: after four seconds
// of walking the top view still has the robot's feet in the middle and the
// ZMP inside the support polygon it draws.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QPixmap>
#include <memory>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "tests/support/scenario_backend.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/gait_view.h"

namespace attendant::gui {
namespace {

TEST(GaitViewE2eTest, TopViewFollowsTheWheelchairWalk) {
  attendant::testing::qtTestApp();
  applyConsoleTheme();
  auto created = attendant::testing::backendOnScenario("wheelchair_human_led.yaml");
  ASSERT_TRUE(created.isOk()) << created.status().message();
  std::unique_ptr<Backend> backend = std::move(created.value());
  MainWindow window;
  ConsoleController controller(*backend, window, "test");
  window.show();
  // The user points forward at 2 s; the robot walks from about 3.6 s on. The
  // console refreshes at 10 Hz of simulated time, as it would at 1x.
  for (int i = 0; i < 80; ++i) {
    backend->runUntil(backend->now() + Duration::seconds(0.1));
    controller.refresh();
    QApplication::processEvents();
  }
  const widgets::GaitTopView* top = window.gaitView()->topView();
  ASSERT_TRUE(top->hasState());
  const widgets::GaitTopState& s = top->state();
  EXPECT_GT(s.left_foot.x, 0.5) << "the robot has walked on";
  EXPECT_FALSE(s.planned.empty());
  EXPECT_TRUE(s.support_polygon.containsPoint(s.zmp_actual, Qt::OddEvenFill));
  // The view has followed: the stance is drawn within a few centimetres of its place.
  const QPointF stance = top->toWidget(
      {0.5 * (s.left_foot.x + s.right_foot.x), 0.5 * (s.left_foot.y + s.right_foot.y)});
  EXPECT_NEAR(stance.x(), 0.5 * top->width(), 0.05 * top->pixelsPerMetre());
  EXPECT_NEAR(stance.y(), 0.58 * top->height(), 0.15 * top->pixelsPerMetre());
  EXPECT_GT(top->trailSize(), 100);
  window.findChild<QDockWidget*>("gaitDock")->raise();
  QApplication::processEvents();
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(window.grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/console_gait.png"));
  EXPECT_TRUE(
      window.gaitView()->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/gait_walking.png"));
}

}  // namespace
}  // namespace attendant::gui
