// The side-by-side comparison table on known rows: the summary counts the
// unpaired rows, they are highlighted and their other side left empty, and
// clicking a row asks for its left time (its right one when it has no left).
#include "widgets/session_comparison_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

ComparisonCell at(double t, const QString& text) { return {true, t, "state", text}; }

QVector<ComparisonRow> knownRows() {
  return {{at(0.0, "waiting"), at(0.0, "waiting")},
          {at(2.0, "pushing"), at(2.0, "pushing")},
          {{}, at(2.5, "collision")},
          {at(3.0, "obstacle"), {}},
          {at(5.0, "turning"), at(5.0, "turning")}};
}

TEST(SessionComparisonViewTest, SummaryCountsAndHighlightsTheUnpairedRows) {
  attendant::testing::qtTestApp();
  SessionComparisonView view;
  EXPECT_EQ(view.summaryText(), "no events to compare");
  view.setComparison("original", "re-run", knownRows());
  EXPECT_EQ(view.onlyLeftCount(), 1);
  EXPECT_EQ(view.onlyRightCount(), 1);
  EXPECT_EQ(view.summaryText(), "1 events only in original, 1 only in re-run, 3 in both");
  QTableWidget* table = view.table();
  ASSERT_EQ(table->rowCount(), 5);
  EXPECT_EQ(table->horizontalHeaderItem(1)->text(), "original");
  EXPECT_EQ(table->horizontalHeaderItem(3)->text(), "re-run");
  EXPECT_EQ(table->item(2, 3)->text(), "state: collision");
  EXPECT_EQ(table->item(2, 2)->text(), "2.50");
  EXPECT_TRUE(table->item(2, 1)->text().isEmpty());
  EXPECT_TRUE(table->item(3, 3)->text().isEmpty());
  // Only-left and only-right rows have their own backgrounds; matched rows none.
  const QBrush none = table->item(0, 1)->background();
  const QBrush right_only = table->item(2, 0)->background();
  const QBrush left_only = table->item(3, 0)->background();
  EXPECT_NE(right_only, none);
  EXPECT_NE(left_only, none);
  EXPECT_NE(left_only, right_only);
  EXPECT_GT(right_only.color().green(), right_only.color().red());
  EXPECT_GT(left_only.color().red(), left_only.color().green());

  view.setComparison("original", "re-run", {knownRows()[0], knownRows()[1]});
  EXPECT_TRUE(view.summaryText().startsWith("identical")) << view.summaryText().toStdString();
}

TEST(SessionComparisonViewTest, ClickingARowAsksForItsTime) {
  attendant::testing::qtTestApp();
  SessionComparisonView view;
  view.resize(700, 300);
  view.setComparison("original", "re-run", knownRows());
  view.show();
  QApplication::processEvents();
  QSignalSpy times(&view, &SessionComparisonView::timeRequested);
  QTableWidget* table = view.table();
  const auto click = [&](int row, int column) {
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                      table->visualItemRect(table->item(row, column)).center());
  };
  click(3, 1);  // only in the original: its time
  click(2, 3);  // only in the re-run: the re-run's time
  click(1, 3);  // both: the original's
  ASSERT_EQ(times.size(), 3);
  EXPECT_DOUBLE_EQ(times[0][0].toDouble(), 3.0);
  EXPECT_DOUBLE_EQ(times[1][0].toDouble(), 2.5);
  EXPECT_DOUBLE_EQ(times[2][0].toDouble(), 2.0);
  view.setNote("Re-run with attitude.threshold 2.5 \u2192 0.5");
  EXPECT_TRUE(view.noteText().contains("attitude.threshold"));
}

}  // namespace
}  // namespace attendant::widgets
