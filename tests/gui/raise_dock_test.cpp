// --raise-dock: the dock names the command line takes, and the dock brought
// to the front of its tab group, also after the behaviour has chosen its own
// front views.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDockWidget>
#include <QTabBar>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/console_options.h"
#include "gui/dock_names.h"
#include "gui/main_window.h"
#include "tests/support/scenario_backend.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"

namespace attendant::gui {
namespace {

// The title of the front tab of the tab group that has a tab `title`;
// empty when no tab bar has one (the dock is not tabbed, or hidden).
QString frontTabOfGroup(const MainWindow& window, const QString& title) {
  for (const QTabBar* bar : window.findChildren<QTabBar*>()) {
    for (int i = 0; i < bar->count(); ++i) {
      if (bar->tabText(i) == title) return bar->tabText(bar->currentIndex());
    }
  }
  return {};
}

std::optional<int> parse(std::vector<std::string> arguments, ConsoleOptions* options) {
  arguments.insert(arguments.begin(), "attendant");
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  return parseConsoleOptions(static_cast<int>(argv.size()), argv.data(), options);
}

TEST(RaiseDockTest, NamesAreObjectNamesShortNamesOrTitlesInAnyCase) {
  EXPECT_EQ(dockObjectName("gait"), "gaitDock");
  EXPECT_EQ(dockObjectName("GAIT"), "gaitDock");
  EXPECT_EQ(dockObjectName("gaitDock"), "gaitDock");
  EXPECT_EQ(dockObjectName("attitude"), "attitudeDock");
  EXPECT_EQ(dockObjectName("Attitude monitor"), "attitudeDock");
  EXPECT_EQ(dockObjectName("3d scene"), "sceneDock");
  EXPECT_EQ(dockObjectName("behaviour"), "behaviorDock");
  EXPECT_EQ(dockObjectName("behavior"), "behaviorDock");
  EXPECT_FALSE(dockObjectName("camera"));  // the central view, no dock
  EXPECT_FALSE(dockObjectName("gai"));
  EXPECT_FALSE(dockObjectName(""));
  const std::string list = dockNameList();
  EXPECT_NE(list.find("gait"), std::string::npos) << list;
  EXPECT_NE(list.find("attitude (Attitude monitor)"), std::string::npos) << list;
}

TEST(RaiseDockTest, CommandLineTakesSeveralAndRefusesAnUnknownNameWithCode2) {
  ConsoleOptions options;
  EXPECT_EQ(parse({"--raise-dock", "gait", "--raise-dock", "Depth"}, &options), std::nullopt);
  EXPECT_EQ(options.raised_docks, (std::vector<std::string>{"gait", "Depth"}));
  ConsoleOptions bad;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(parse({"--raise-dock", "gaiter"}, &bad), 2);
  const std::string message = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(message.find("--raise-dock"), std::string::npos) << message;
  EXPECT_NE(message.find("'gaiter' names no dock"), std::string::npos) << message;
  EXPECT_NE(message.find(dockNameList()), std::string::npos) << message;
}

// A dock added to the window but not to the table (or retitled) fails here.
TEST(RaiseDockTest, TheTableNamesEveryDockOfTheViewMenu) {
  attendant::testing::qtTestApp();
  MainWindow window;
  std::set<std::pair<std::string, std::string>> in_window;
  for (const QDockWidget* dock : window.findChildren<QDockWidget*>()) {
    // Shown only in review; not views an operator arranges.
    if (dock->objectName() == "timelineDock" || dock->objectName() == "comparisonDock") continue;
    in_window.insert({dock->objectName().toStdString(), dock->windowTitle().toStdString()});
  }
  std::set<std::pair<std::string, std::string>> in_table;
  for (const DockName& dock : consoleDocks()) in_table.insert({dock.object_name, dock.title});
  EXPECT_EQ(in_window, in_table);
}

// The console on the wheelchair scenario for a second of simulated time: the
// escort's first /behavior/state makes it show the escort's views with the
// attitude monitor in front.
class EscortConsole {
 public:
  EscortConsole() {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    auto created = attendant::testing::backendOnScenario("wheelchair_human_led.yaml");
    if (!created.isOk()) {
      ADD_FAILURE() << created.status().message();
      return;
    }
    backend_ = std::move(created.value());
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*backend_, *window_, "test");
    window_->show();
    QApplication::processEvents();
  }
  bool ok() const { return backend_ != nullptr; }
  MainWindow& window() { return *window_; }
  void runASecond() {
    for (int i = 0; i < 10; ++i) {
      backend_->runUntil(backend_->now() + Duration::seconds(0.1));
      controller_->refresh();
      QApplication::processEvents();
    }
  }

 private:
  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;  // after the QApplication
  std::unique_ptr<ConsoleController> controller_;
};

TEST(RaiseDockTest, TheDockStaysInFrontAfterTheBehaviourChoseItsViews) {
  EscortConsole console;
  ASSERT_TRUE(console.ok());
  MainWindow& window = console.window();
  // By default the attitude monitor is in front of the gait view.
  ASSERT_EQ(frontTabOfGroup(window, "Gait"), "Attitude monitor");
  EXPECT_FALSE(window.raiseDock("noSuchDock"));
  ASSERT_TRUE(window.raiseDock("gaitDock"));
  QApplication::processEvents();
  EXPECT_EQ(frontTabOfGroup(window, "Gait"), "Gait");
  console.runASecond();
  EXPECT_EQ(frontTabOfGroup(window, "Gait"), "Gait");
  // Raising another dock of the same group puts that one in front.
  ASSERT_TRUE(window.raiseDock("attitudeDock"));
  QApplication::processEvents();
  EXPECT_EQ(frontTabOfGroup(window, "Gait"), "Attitude monitor");
}

// Why raiseDock() keeps its docks: a plain raise before the first state is
// undone by the behaviour's choice (so the test above would fail without it).
TEST(RaiseDockTest, APlainRaiseIsUndoneByTheBehavioursViews) {
  EscortConsole console;
  ASSERT_TRUE(console.ok());
  MainWindow& window = console.window();
  window.findChild<QDockWidget*>("gaitDock")->raise();
  QApplication::processEvents();
  ASSERT_EQ(frontTabOfGroup(window, "Gait"), "Gait");
  console.runASecond();
  EXPECT_EQ(frontTabOfGroup(window, "Gait"), "Attitude monitor");
}

TEST(RaiseDockTest, ARaisedDockIsShownWhereTheBehaviourHidesIt) {
  attendant::testing::qtTestApp();
  MainWindow window;
  window.show();
  window.showViewsFor("following");
  QApplication::processEvents();
  auto* gait = window.findChild<QDockWidget*>("gaitDock");
  ASSERT_NE(gait, nullptr);
  EXPECT_TRUE(gait->isHidden()) << "the following behaviour has no gait";
  ASSERT_TRUE(window.raiseDock("gaitDock"));
  window.showViewsFor("following");
  QApplication::processEvents();
  EXPECT_FALSE(gait->isHidden());
  EXPECT_EQ(frontTabOfGroup(window, "Gait"), "Gait");
}

}  // namespace
}  // namespace attendant::gui
