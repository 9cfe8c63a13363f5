// Managing the enrolled users from the console, on a following scenario with
// a store: the list, delete (ENROLL_DELETE through the backend), export and
// import (the facade's store operations), and a console without a store.
#include "gui/enrolled_users_controller.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "backend/recognition/enrollment/enrollment_store.h"
#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/enrolled_users_panel.h"

namespace attendant::gui {
namespace {

recognition::EnrollmentSamples syntheticUser(const std::string& name, int faces) {
  recognition::EnrollmentSamples s;
  s.name = name;
  s.consent = true;
  s.created_ns = 1'800'000'000'000'000'000;  // 2027-01-15
  for (int i = 0; i < faces; ++i) s.faces.push_back(cv::Mat(40, 32, CV_8UC1, cv::Scalar(i * 9)));
  s.skeletons.resize(3);
  return s;
}

class EnrolledUsersTest : public ::testing::Test {
 protected:
  void open(const std::vector<std::string>& settings) {
    attendant::testing::qtTestApp();
    applyConsoleTheme();
    BackendOptions options;
    options.scenario_path =
        attendant::testing::sourceDir() + "/sessions/scenarios/follow_short.yaml";
    for (const std::string& setting : settings) {
      ASSERT_TRUE(options.config.applyAssignment(setting).isOk()) << setting;
    }
    auto created = Backend::create(std::move(options));
    ASSERT_TRUE(created.isOk()) << created.status().message();
    backend_ = std::move(created.value());
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*backend_, *window_, "test");
    users_ = std::make_unique<EnrolledUsersController>(*backend_, *controller_, *window_);
    window_->show();
  }
  void TearDown() override {
    users_.reset();
    controller_.reset();
    window_.reset();
    backend_.reset();
  }
  void runFor(double seconds) {
    backend_->runUntil(backend_->now() + Duration::seconds(seconds));
    controller_->refresh();
    QApplication::processEvents();
  }
  widgets::EnrolledUsersPanel* panel() { return window_->enrolledUsersPanel(); }

  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<EnrolledUsersController> users_;
};

TEST_F(EnrolledUsersTest, ListDeleteExportAndImportTheStoresUsers) {
  QTemporaryDir dir;
  const std::string store_path = dir.filePath("users.db").toStdString();
  {
    auto store = recognition::EnrollmentStore::open(store_path);
    ASSERT_TRUE(store.isOk()) << store.status().message();
    ASSERT_TRUE(store.value()->addUser(syntheticUser("alice", 4)).isOk());
    ASSERT_TRUE(store.value()->addUser(syntheticUser("bob", 2)).isOk());
  }
  open({"enrollment.store_path=" + store_path, "enrollment.user=bob"});
  ASSERT_EQ(panel()->userCount(), 2);
  EXPECT_EQ(panel()->table()->item(0, 1)->text(), "alice");
  EXPECT_EQ(panel()->table()->item(0, 2)->text(), "2027-01-15 08:00Z");
  EXPECT_EQ(panel()->table()->item(0, 4)->text(), "4 / 3");

  // Export alice to a new file; the same file again is refused.
  const QString exported = dir.filePath("alice_export.db");
  panel()->setExportPicker([&exported](const QString&) { return exported; });
  ASSERT_TRUE(panel()->selectUser("alice"));
  QTest::mouseClick(panel()->exportButton(), Qt::LeftButton);
  EXPECT_TRUE(QFile::exists(exported));
  EXPECT_TRUE(panel()->messageText().startsWith("exported 'alice'"))
      << panel()->messageText().toStdString();
  QTest::mouseClick(panel()->exportButton(), Qt::LeftButton);
  EXPECT_TRUE(panel()->messageText().contains("exists")) << panel()->messageText().toStdString();

  // Delete alice: confirmed, sent as ENROLL_DELETE, the list follows the reply.
  QString question;
  panel()->setDeleteConfirmation([&question](const QString& q) {
    question = q;
    return true;
  });
  QTest::mouseClick(panel()->deleteButton(), Qt::LeftButton);
  EXPECT_TRUE(question.contains("'alice'"));
  EXPECT_EQ(panel()->userCount(), 2) << "nothing changes before the backend answers";
  runFor(0.2);
  ASSERT_EQ(panel()->userCount(), 1);
  EXPECT_EQ(panel()->table()->item(0, 1)->text(), "bob");
  EXPECT_TRUE(panel()->messageText().contains("deleted")) << panel()->messageText().toStdString();

  // Import her back from the export.
  panel()->setImportPicker([&exported] { return exported; });
  QTest::mouseClick(panel()->importButton(), Qt::LeftButton);
  EXPECT_EQ(panel()->userCount(), 2);
  EXPECT_TRUE(panel()->messageText().contains("imported 1 user"))
      << panel()->messageText().toStdString();
  // A name already present: nothing imported, the reason shown.
  QTest::mouseClick(panel()->importButton(), Qt::LeftButton);
  EXPECT_EQ(panel()->userCount(), 2);
  EXPECT_TRUE(panel()->messageText().contains("already exists"))
      << panel()->messageText().toStdString();
  auto* dock = window_->findChild<QDockWidget*>("enrollmentDock");
  ASSERT_NE(dock, nullptr);
  dock->raise();
  QApplication::processEvents();
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  EXPECT_TRUE(window_->grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/enrolled_users.png"));
  // An empty file is no store.
  const QString empty = dir.filePath("empty.db");
  QFile(empty).open(QIODevice::WriteOnly);
  panel()->setImportPicker([&empty] { return empty; });
  QTest::mouseClick(panel()->importButton(), Qt::LeftButton);
  EXPECT_TRUE(panel()->messageText().contains("empty")) << panel()->messageText().toStdString();
  EXPECT_EQ(panel()->userCount(), 2);
}

TEST_F(EnrolledUsersTest, WithoutAStoreThePanelSaysWhichSettingIsMissing) {
  open({});
  EXPECT_EQ(panel()->userCount(), 0);
  const QString note = panel()->findChild<QLabel*>("enrolledUsersNote")->text();
  EXPECT_TRUE(note.contains("enrollment.store_path")) << note.toStdString();
  EXPECT_FALSE(panel()->deleteButton()->isEnabled());
}

}  // namespace
}  // namespace attendant::gui
