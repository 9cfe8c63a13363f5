#include "widgets/diagnostics_bar.h"

#include <QHBoxLayout>
#include <QLabel>

namespace attendant::widgets {
namespace {

QLabel* makeField(const QString& name, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(name);
  label->setTextFormat(Qt::PlainText);
  return label;
}

}  // namespace

DiagnosticsBar::DiagnosticsBar(QWidget* parent)
    : QWidget(parent),
      source_(makeField("diagSource", this)),
      time_(makeField("diagTime", this)),
      rate_(makeField("diagRate", this)),
      latency_(makeField("diagLatency", this)),
      drops_(makeField("diagDrops", this)),
      gui_(makeField("diagGui", this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->setSpacing(14);
  for (QLabel* label : {source_, time_, rate_, latency_, drops_, gui_}) layout->addWidget(label);
  setSummary(DiagnosticsSummary{});
}

void DiagnosticsBar::setSummary(const DiagnosticsSummary& s) {
  source_->setText(s.connected ? s.source : tr("DISCONNECTED: %1").arg(s.source));
  source_->setStyleSheet(s.connected ? QString() : "color: #ff8a80; font-weight: bold;");
  time_->setText(tr("t = %1 s").arg(s.sim_time_s, 0, 'f', 2));
  rate_->setText(tr("%1 steps/s (%2x real time)")
                     .arg(s.step_rate_hz, 0, 'f', 1)
                     .arg(s.real_time_factor, 0, 'f', 2));
  latency_->setText(tr("sensor\u2192command p50 %1 ms, p99 %2 ms")
                        .arg(s.end_to_end_p50_ms, 0, 'f', 1)
                        .arg(s.end_to_end_p99_ms, 0, 'f', 1));
  std::uint64_t total = 0;
  for (const TopicDropRow& row : s.drops) total += row.dropped;
  drops_->setText(tr("drops %1").arg(total));
  drops_->setStyleSheet(total > 0 ? "color: #ffc450;" : QString());
  gui_->setText(tr("GUI p50 %1 ms, p99 %2 ms/frame")
                    .arg(s.gui_frame_p50_ms, 0, 'f', 1)
                    .arg(s.gui_frame_p99_ms, 0, 'f', 1));
  gui_->setToolTip(tr("GUI-thread work per console frame, measured: the refresh (messages to "
                      "views), the repaints and the 3D render it causes; over the last %1 "
                      "frames")
                       .arg(s.gui_frames));

  QString tip =
      "<table><tr><th align=left>stage</th><th>p50 ms</th><th>p99 ms</th>"
      "<th>samples</th></tr>";
  for (const StageLatencyRow& row : s.stages) {
    tip += QString(
               "<tr><td>%1</td><td align=right>%2</td><td align=right>%3</td>"
               "<td align=right>%4</td></tr>")
               .arg(row.stage.toHtmlEscaped())
               .arg(row.p50_ms, 0, 'f', 2)
               .arg(row.p99_ms, 0, 'f', 2)
               .arg(row.count);
  }
  tip += "</table>";
  if (!s.drops.isEmpty()) {
    tip += "<br><b>dropped messages</b><br>";
    for (const TopicDropRow& row : s.drops) {
      tip += QString("%1: %2<br>").arg(row.topic.toHtmlEscaped()).arg(row.dropped);
    }
  }
  for (QLabel* label : {rate_, latency_, drops_}) label->setToolTip(tip);
  setToolTip(tip);
}

QString DiagnosticsBar::text() const {
  return QStringList{source_->text(),  time_->text(),  rate_->text(),
                     latency_->text(), drops_->text(), gui_->text()}
      .join("  |  ");
}

}  // namespace attendant::widgets
