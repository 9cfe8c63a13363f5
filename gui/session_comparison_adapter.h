// Two event lists of one session (the recorded run and a re-run) -> the
// comparison view's aligned rows. Events are matched by time (to the
// millisecond), kind, source and detail with the session comparer's
// alignment (session::alignSequences), so one extra event is one unpaired
// row, not a shifted tail.
#pragma once

#include <QVector>

#include "widgets/event_entry.h"
#include "widgets/session_comparison_view.h"

namespace attendant::gui {

// Between two matched events, the unmatched ones of both sides are listed
// by time (the original's first at equal times), so the table reads in
// time order.
QVector<widgets::ComparisonRow> comparisonRows(const QVector<widgets::EventEntry>& original,
                                               const QVector<widgets::EventEntry>& rerun);

}  // namespace attendant::gui
