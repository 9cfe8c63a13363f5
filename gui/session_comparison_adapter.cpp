#include "gui/session_comparison_adapter.h"

#include <algorithm>
#include <string>
#include <vector>

#include "backend/io/session/session_diff.h"

namespace attendant::gui {
namespace {

// What makes two events the same event.
std::vector<std::string> keys(const QVector<widgets::EventEntry>& events) {
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(events.size()));
  for (const widgets::EventEntry& e : events) {
    out.push_back(QString("%1|%2|%3|%4")
                      .arg(e.time_s, 0, 'f', 3)
                      .arg(e.kind, e.source, e.detail)
                      .toStdString());
  }
  return out;
}

widgets::ComparisonCell cell(const widgets::EventEntry& e) {
  const QString text = e.source.isEmpty() ? e.detail : e.source + " \u2014 " + e.detail;
  return {true, e.time_s, e.kind, text};
}

}  // namespace

QVector<widgets::ComparisonRow> comparisonRows(const QVector<widgets::EventEntry>& original,
                                               const QVector<widgets::EventEntry>& rerun) {
  QVector<widgets::ComparisonRow> rows;
  QVector<widgets::ComparisonRow> gap;  // unmatched rows since the last match
  const auto flush = [&] {
    std::stable_sort(gap.begin(), gap.end(), [](const auto& a, const auto& b) {
      const double ta = a.left.present ? a.left.time_s : a.right.time_s;
      const double tb = b.left.present ? b.left.time_s : b.right.time_s;
      return ta < tb;
    });
    rows += gap;
    gap.clear();
  };
  for (const session::AlignedPair& p : session::alignSequences(keys(original), keys(rerun))) {
    widgets::ComparisonRow row;
    if (p.a) row.left = cell(original[static_cast<int>(*p.a)]);
    if (p.b) row.right = cell(rerun[static_cast<int>(*p.b)]);
    if (p.a && p.b) {
      flush();
      rows.append(row);
    } else {
      gap.append(row);
    }
  }
  flush();
  return rows;
}

}  // namespace attendant::gui
