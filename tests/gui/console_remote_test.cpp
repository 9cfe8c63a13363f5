// The console operating a remote robot: a real `--listen` backend on the
// wheelchair scenario (loopback, CURVE keys, real time) and the console's
// mirror of it, driven with QTest as an operator would.
#include <gtest/gtest.h>

#include <QApplication>
#include <QPushButton>
#include <QTest>
#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "backend/io/transport/curve_certificate.h"
#include "backend/io/transport/remote_operation.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/remote_connection.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/behavior_view.h"
#include "widgets/command_pad.h"
#include "widgets/enrollment_panel.h"
#include "widgets/parameter_panel.h"

namespace attendant::gui {
namespace {

using SteadyClock = std::chrono::steady_clock;

class RemoteConsoleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    keys_ = attendant::testing::scratchDir("RemoteConsole") + "/keys";
    ASSERT_TRUE(io::generateKeyDirectory(keys_).isOk());
    startRobot();
    ASSERT_NE(server_, nullptr);
    auto mirror = connectRemoteBackend({endpoint_, keys_, "test-desk"}, Config());
    ASSERT_TRUE(mirror.isOk()) << mirror.status().toString();
    mirror_ = std::move(mirror.value());
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*mirror_, *window_, "remote");
    controller_->setRemote(true);
    controller_->setMotionConfirmation([this](const QString&) {
      ++confirmations_;
      return true;
    });
    window_->show();
    mirror_->start(1.0);
    // The robot starts once the console listens, so that the console sees it
    // wait for an instruction before the scenario's user points forward (2 s).
    robot_->start(1.0);
  }
  void TearDown() override {
    controller_.reset();
    window_.reset();
    if (mirror_) mirror_->stop();
    mirror_.reset();
    if (robot_) robot_->stop();
    server_.reset();
    states_.reset();
    commands_.reset();
    robot_.reset();
  }

  // The robot: the wheelchair scenario with remote operation on a free
  // loopback port pair, started later in real time (the dead-man lease runs
  // on its clock).
  void startRobot() {
    const int base = 30000 + static_cast<int>(::getpid() % 5000) * 4;
    for (int attempt = 0; attempt < 32 && server_ == nullptr; ++attempt) {
      BackendOptions options;
      options.scenario_path =
          attendant::testing::sourceDir() + "/sessions/scenarios/wheelchair_human_led.yaml";
      // A loaded test machine makes the robot's real-time loop catch up in
      // bursts; a longer lease keeps the dead-man out of this test (it has its own).
      ASSERT_TRUE(options.config.set("transport.lease_timeout", "2.0", "test").isOk());
      endpoint_ = "tcp://127.0.0.1:" + std::to_string(base + attempt * 2);
      auto remote = io::RemoteOperation::prepare(endpoint_, keys_, options);
      ASSERT_TRUE(remote.isOk()) << remote.status().toString();
      auto robot = Backend::create(std::move(options));
      ASSERT_TRUE(robot.isOk()) << robot.status().toString();
      auto server = remote.value()->start(*robot.value());
      if (!server.isOk()) continue;  // port taken: the next pair
      robot_ = std::move(robot.value());
      server_ = std::move(server.value());
      remote_ = std::move(remote.value());
    }
    states_ = robot_->subscribe(topics::kBehaviorState,
                                [this](const std::shared_ptr<const msg::BehaviorState>& s) {
                                  std::lock_guard<std::mutex> lock(mutex_);
                                  robot_state_ = s->state;
                                });
    commands_ =
        robot_->subscribe(topics::kCommand, [this](const std::shared_ptr<const msg::Command>& c) {
          std::lock_guard<std::mutex> lock(mutex_);
          robot_commands_.push_back(*c);
        });
  }

  // Refreshes the console until `done`; the limit is a generous bound for a
  // loaded machine, not a timing assertion.
  template <typename Predicate>
  bool refreshUntil(Predicate done, std::chrono::seconds limit = std::chrono::seconds(60)) {
    const auto deadline = SteadyClock::now() + limit;
    while (SteadyClock::now() < deadline) {
      controller_->refresh();
      QApplication::processEvents();
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return done();
  }
  std::string robotState() {
    std::lock_guard<std::mutex> lock(mutex_);
    return robot_state_;
  }

  std::string keys_;
  std::string endpoint_;
  std::unique_ptr<io::RemoteOperation> remote_;
  std::unique_ptr<Backend> robot_;
  std::unique_ptr<io::RemoteServer> server_;  // destroyed before the robot
  Subscription states_;
  Subscription commands_;
  std::unique_ptr<Backend> mirror_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  std::mutex mutex_;
  std::string robot_state_;
  std::vector<msg::Command> robot_commands_;
  int confirmations_ = 0;
};

TEST_F(RemoteConsoleTest, OperatesTheRobotAndFreezesWhenTheLinkDrops) {
  // The robot's users cannot be listed from here: deleting goes by id.
  EXPECT_TRUE(window_->enrollmentPanel()->deleteByIdVisible());
  widgets::CommandPad* pad = window_->commandPad();
  ASSERT_TRUE(refreshUntil([&] {
    return window_->behaviorView()->currentState() == "waiting_for_instruction" &&
           pad->button("GO_FORWARD")->isEnabled();
  })) << "console: "
      << window_->behaviorView()->currentState().toStdString() << ", robot: " << robotState();
  // The panel shows the robot's config and edits it there.
  ASSERT_TRUE(window_->parameterPanel()->submitEdit("attitude.threshold", "3.5"));
  EXPECT_DOUBLE_EQ(robot_->config().getDouble("attitude.threshold"), 3.5);

  QTest::mouseClick(pad->button("GO_FORWARD"), Qt::LeftButton);
  ASSERT_TRUE(refreshUntil([&] {
    return robotState() == "pushing_forward" &&
           window_->behaviorView()->currentState() == "pushing_forward" &&
           pad->resultText().contains("accepted");
  })) << "robot: "
      << robotState() << ", console: " << pad->resultText().toStdString();
  EXPECT_EQ(confirmations_, 1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto forward =
        std::find_if(robot_commands_.begin(), robot_commands_.end(),
                     [](const msg::Command& c) { return c.source == Command_Source_REMOTE; });
    ASSERT_NE(forward, robot_commands_.end());
    EXPECT_EQ(forward->kind, Command_Kind_GO_FORWARD);
    EXPECT_EQ(forward->issuer.rfind("test-desk@", 0), 0u) << forward->issuer;
  }

  QTest::mouseClick(pad->emergencyButton(), Qt::LeftButton);
  ASSERT_TRUE(refreshUntil([&] {
    return robotState() == "suspended" && window_->behaviorView()->currentState() == "suspended";
  })) << robotState();
  // Asked once per connection, and never for stopping.
  EXPECT_EQ(confirmations_, 1);
  EXPECT_TRUE(window_->connectionBanner().isEmpty());

  server_.reset();  // the robot's remote service goes away
  ASSERT_TRUE(refreshUntil([&] { return !window_->connectionBanner().isEmpty(); }));
  EXPECT_TRUE(window_->connectionBanner().contains("DISCONNECTED"));
  EXPECT_FALSE(pad->button("GO_FORWARD")->isEnabled());
  EXPECT_TRUE(pad->emergencyButton()->isEnabled());
  auto restarted = remote_->start(*robot_);  // same endpoint: the console reconnects
  ASSERT_TRUE(restarted.isOk()) << restarted.status().toString();
  server_ = std::move(restarted.value());
  ASSERT_TRUE(refreshUntil([&] { return window_->connectionBanner().isEmpty(); }));
}

}  // namespace
}  // namespace attendant::gui
