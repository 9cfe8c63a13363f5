// The console's status-bar readout: where the data comes from, simulated
// time, backend rate, end-to-end latency and dropped messages; per-stage
// latencies in the tooltip.
#pragma once

#include <QString>
#include <QVector>
#include <QWidget>
#include <cstdint>

class QLabel;

namespace attendant::widgets {

struct StageLatencyRow {
  QString stage;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  std::uint64_t count = 0;
};

struct TopicDropRow {
  QString topic;
  std::uint64_t dropped = 0;
};

struct DiagnosticsSummary {
  QString source;  // "embedded simulator: default.yaml", "remote tcp://..."
  bool connected = true;
  double sim_time_s = 0.0;
  double step_rate_hz = 0.0;
  double real_time_factor = 0.0;
  double end_to_end_p50_ms = 0.0;
  double end_to_end_p99_ms = 0.0;
  QVector<StageLatencyRow> stages;
  QVector<TopicDropRow> drops;
  // GUI-thread work per console frame (refresh, repaints, 3D render), ms,
  // over the last `gui_frames` frames; no frames yet: zeros.
  double gui_frame_p50_ms = 0.0;
  double gui_frame_p99_ms = 0.0;
  std::uint64_t gui_frames = 0;
};

// GUI thread only.
class DiagnosticsBar : public QWidget {
  Q_OBJECT

 public:
  explicit DiagnosticsBar(QWidget* parent = nullptr);

  void setSummary(const DiagnosticsSummary& summary);
  QString text() const;

 private:
  QLabel* source_;
  QLabel* time_;
  QLabel* rate_;
  QLabel* latency_;
  QLabel* drops_;
  QLabel* gui_;
};

}  // namespace attendant::widgets
