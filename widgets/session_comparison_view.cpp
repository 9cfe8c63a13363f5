#include "widgets/session_comparison_view.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace attendant::widgets {
namespace {

enum Column { kLeftTime, kLeftEvent, kRightTime, kRightEvent, kColumns };

// Dark enough for the theme's light text, distinct for red-green weak eyes
// by brightness as well as hue.
const QColor kOnlyLeftBackground(110, 38, 38);
const QColor kOnlyRightBackground(30, 84, 48);

QString timeText(const ComparisonCell& cell) {
  return cell.present ? QString::number(cell.time_s, 'f', 2) : QString();
}

QString eventText(const ComparisonCell& cell) {
  if (!cell.present) return QString();
  return cell.kind.isEmpty() ? cell.text : cell.kind + ": " + cell.text;
}

}  // namespace

SessionComparisonView::SessionComparisonView(QWidget* parent)
    : QWidget(parent),
      note_(new QLabel(this)),
      summary_(new QLabel(this)),
      table_(new QTableWidget(0, kColumns, this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  note_->setObjectName("comparisonNote");
  note_->setWordWrap(true);
  note_->hide();
  summary_->setObjectName("comparisonSummary");
  summary_->setWordWrap(true);
  table_->setObjectName("comparisonTable");
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->setWordWrap(false);
  QHeaderView* header = table_->horizontalHeader();
  header->setSectionResizeMode(kLeftTime, QHeaderView::ResizeToContents);
  header->setSectionResizeMode(kLeftEvent, QHeaderView::Stretch);
  header->setSectionResizeMode(kRightTime, QHeaderView::ResizeToContents);
  header->setSectionResizeMode(kRightEvent, QHeaderView::Stretch);
  layout->addWidget(note_);
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { onCellClicked(row); });
  clear();
}

void SessionComparisonView::clear() { setComparison(tr("original"), tr("re-run"), {}); }

void SessionComparisonView::setNote(const QString& note) {
  note_->setText(note);
  note_->setVisible(!note.isEmpty());
}

QString SessionComparisonView::noteText() const { return note_->text(); }

void SessionComparisonView::setComparison(const QString& left_title, const QString& right_title,
                                          const QVector<ComparisonRow>& rows) {
  rows_ = rows;
  left_title_ = left_title;
  right_title_ = right_title;
  only_left_ = 0;
  only_right_ = 0;
  table_->setHorizontalHeaderLabels({tr("t [s]"), left_title, tr("t [s]"), right_title});
  table_->setRowCount(rows.size());
  for (int r = 0; r < rows.size(); ++r) {
    const ComparisonRow& row = rows[r];
    only_left_ += row.onlyLeft();
    only_right_ += row.onlyRight();
    const QString texts[kColumns] = {timeText(row.left), eventText(row.left), timeText(row.right),
                                     eventText(row.right)};
    for (int c = 0; c < kColumns; ++c) {
      auto* item = new QTableWidgetItem(texts[c]);
      if (c == kLeftTime || c == kRightTime)
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (row.onlyLeft()) item->setBackground(kOnlyLeftBackground);
      if (row.onlyRight()) item->setBackground(kOnlyRightBackground);
      if (c == kLeftEvent || c == kRightEvent) item->setToolTip(texts[c]);
      table_->setItem(r, c, item);
    }
  }
  summary_->setText(summaryText());
}

QString SessionComparisonView::summaryText() const {
  if (rows_.isEmpty()) return tr("no events to compare");
  const int both = rows_.size() - only_left_ - only_right_;
  const QString counts = tr("%1 events only in %2, %3 only in %4, %5 in both")
                             .arg(only_left_)
                             .arg(left_title_)
                             .arg(only_right_)
                             .arg(right_title_)
                             .arg(both);
  return only_left_ + only_right_ == 0 ? tr("identical: %1").arg(counts) : counts;
}

void SessionComparisonView::onCellClicked(int row) {
  if (row < 0 || row >= rows_.size()) return;
  const ComparisonRow& r = rows_[row];
  emit timeRequested(r.left.present ? r.left.time_s : r.right.time_s);
}

}  // namespace attendant::widgets
