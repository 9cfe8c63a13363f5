// Two runs' events side by side: one row per event, aligned so that an
// event both runs have sits on one row and an event only one has leaves the
// other side empty and is highlighted (red: only on the left, green: only
// on the right). A summary line counts them. Clicking a row asks for its
// time (the left side's when it has one). Plain data in (ComparisonRow),
// signals out; it knows nothing of sessions or backends.
#pragma once

#include <QString>
#include <QVector>
#include <QWidget>

class QLabel;
class QTableWidget;

namespace attendant::widgets {

struct ComparisonCell {
  bool present = false;
  double time_s = 0.0;  // seconds since the run's start
  QString kind;         // "state", "command", "stop", ...
  QString text;         // source and detail, as the event log shows them
};

struct ComparisonRow {
  ComparisonCell left;
  ComparisonCell right;
  bool onlyLeft() const { return left.present && !right.present; }
  bool onlyRight() const { return right.present && !left.present; }
};

// GUI thread only.
class SessionComparisonView : public QWidget {
  Q_OBJECT

 public:
  explicit SessionComparisonView(QWidget* parent = nullptr);

  // `left_title`, `right_title`: the column headers ("original", "re-run").
  void setComparison(const QString& left_title, const QString& right_title,
                     const QVector<ComparisonRow>& rows);
  // A line above the table, e.g. what the re-run changed; empty hides it.
  void setNote(const QString& note);
  void clear();

  const QVector<ComparisonRow>& rows() const { return rows_; }
  int onlyLeftCount() const { return only_left_; }
  int onlyRightCount() const { return only_right_; }
  // "2 events only in original, 1 only in re-run, 40 in both"
  QString summaryText() const;
  QString noteText() const;
  QTableWidget* table() const { return table_; }

 signals:
  // A row was clicked: seek there (its left time, else its right time).
  void timeRequested(double time_s);

 private:
  void onCellClicked(int row);

  QLabel* note_;
  QLabel* summary_;
  QTableWidget* table_;
  QVector<ComparisonRow> rows_;
  QString left_title_;
  QString right_title_;
  int only_left_ = 0;
  int only_right_ = 0;
};

}  // namespace attendant::widgets
