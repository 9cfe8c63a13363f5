#include "widgets/enrolled_users_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

QVector<EnrolledUserRow> twoUsers() {
  return {{1, "alice", "2026-12-21 04:10 UTC", true, 60, 125, true},
          {3, "bob", "2026-12-21 04:12 UTC", true, 40, 90, false}};
}

TEST(EnrolledUsersPanelTest, ListsTheUsersOneRowEach) {
  attendant::testing::qtTestApp();
  EnrolledUsersPanel panel;
  panel.setUsers(twoUsers());
  ASSERT_EQ(panel.table()->rowCount(), 2);
  EXPECT_EQ(panel.table()->item(0, 0)->text(), "1");
  EXPECT_EQ(panel.table()->item(0, 1)->text(), "alice");
  EXPECT_EQ(panel.table()->horizontalHeaderItem(4)->text(), "Samples");
  EXPECT_EQ(panel.table()->item(1, 1)->text(), "bob");
  EXPECT_EQ(panel.table()->item(1, 4)->text(), "40 / 90");
  EXPECT_EQ(panel.table()->item(1, 5)->text(), "no");
  // Nothing selected: nothing to delete or export.
  EXPECT_FALSE(panel.deleteButton()->isEnabled());
  EXPECT_FALSE(panel.exportButton()->isEnabled());
  EXPECT_TRUE(panel.importButton()->isEnabled());

  // At about the enrollment dock's default width every column is in view:
  // the name column gives way, not Dress (the last).
  panel.resize(440, 300);
  panel.show();
  QApplication::processEvents();
  const QHeaderView* header = panel.table()->horizontalHeader();
  EXPECT_LE(header->sectionViewportPosition(5) + header->sectionSize(5),
            panel.table()->viewport()->width());
  EXPECT_GE(header->sectionSize(5), header->fontMetrics().horizontalAdvance("Dress"));
  EXPECT_GE(header->sectionSize(1), header->fontMetrics().horizontalAdvance("alice"));
  EXPECT_EQ(panel.table()->item(0, 2)->toolTip(), "2026-12-21 04:10 UTC");

  // A new list keeps the selection by name.
  ASSERT_TRUE(panel.selectUser("bob"));
  panel.setUsers({twoUsers()[1]});
  EXPECT_TRUE(panel.deleteButton()->isEnabled());
  panel.setUsers({});
  EXPECT_FALSE(panel.deleteButton()->isEnabled());
  EXPECT_TRUE(panel.findChild<QLabel*>("enrolledUsersNote")->text().contains("no users"));
}

TEST(EnrolledUsersPanelTest, DeleteAsksFirstAndSendsTheId) {
  attendant::testing::qtTestApp();
  EnrolledUsersPanel panel;
  panel.show();
  panel.setUsers(twoUsers());
  QSignalSpy deletes(&panel, &EnrolledUsersPanel::deleteRequested);
  QString asked;
  bool answer = false;
  panel.setDeleteConfirmation([&](const QString& question) {
    asked = question;
    return answer;
  });
  ASSERT_TRUE(panel.selectUser("bob"));
  QTest::mouseClick(panel.deleteButton(), Qt::LeftButton);
  EXPECT_TRUE(asked.contains("'bob'"));
  EXPECT_TRUE(asked.contains("biometric"));
  EXPECT_EQ(deletes.count(), 0) << "declined";
  EXPECT_EQ(panel.messageText(), "not deleted");

  answer = true;
  QTest::mouseClick(panel.deleteButton(), Qt::LeftButton);
  ASSERT_EQ(deletes.count(), 1);
  EXPECT_EQ(deletes.at(0).at(0).toString(), "3");
  EXPECT_EQ(deletes.at(0).at(1).toString(), "bob");

  panel.setConnected(false);
  EXPECT_FALSE(panel.deleteButton()->isEnabled());
  EXPECT_TRUE(panel.deleteButton()->toolTip().contains("Disconnected"));
}

TEST(EnrolledUsersPanelTest, ExportAndImportAskForTheFile) {
  attendant::testing::qtTestApp();
  EnrolledUsersPanel panel;
  panel.show();
  panel.setUsers(twoUsers());
  QSignalSpy exports(&panel, &EnrolledUsersPanel::exportRequested);
  QSignalSpy imports(&panel, &EnrolledUsersPanel::importRequested);
  QString suggested;
  panel.setExportPicker([&](const QString& s) {
    suggested = s;
    return QString("/tmp/alice_copy.db");
  });
  panel.setImportPicker([] { return QString("/tmp/other.db"); });
  ASSERT_TRUE(panel.selectUser("alice"));
  QTest::mouseClick(panel.exportButton(), Qt::LeftButton);
  EXPECT_TRUE(suggested.endsWith("alice.users.db"));
  ASSERT_EQ(exports.count(), 1);
  EXPECT_EQ(exports.at(0).at(0).toString(), "alice");
  EXPECT_EQ(exports.at(0).at(1).toString(), "/tmp/alice_copy.db");
  QTest::mouseClick(panel.importButton(), Qt::LeftButton);
  ASSERT_EQ(imports.count(), 1);
  EXPECT_EQ(imports.at(0).at(0).toString(), "/tmp/other.db");

  // A cancelled dialog sends nothing.
  panel.setImportPicker([] { return QString(); });
  QTest::mouseClick(panel.importButton(), Qt::LeftButton);
  EXPECT_EQ(imports.count(), 1);
}

TEST(EnrolledUsersPanelTest, UnavailableShowsTheReasonInsteadOfRows) {
  attendant::testing::qtTestApp();
  EnrolledUsersPanel panel;
  panel.setUsers(twoUsers());
  panel.selectUser("alice");
  panel.setUnavailable("no enrollment store is configured: set enrollment.store_path");
  EXPECT_EQ(panel.table()->rowCount(), 0);
  EXPECT_EQ(panel.userCount(), 0);
  EXPECT_FALSE(panel.deleteButton()->isEnabled());
  EXPECT_FALSE(panel.exportButton()->isEnabled());
  EXPECT_TRUE(
      panel.findChild<QLabel*>("enrolledUsersNote")->text().contains("enrollment.store_path"));
}

}  // namespace
}  // namespace attendant::widgets
