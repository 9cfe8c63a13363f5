// GUI-thread work per console frame, measured: from the start of a refresh
// (draining the bridge, adapters, widget updates) until the event loop has
// also delivered what that refresh posted: the widgets' repaints and the 3D
// view's render (queued calls). The end is an event posted at low priority
// when the refresh ends; Qt posts repaint requests at low priority too and
// delivers posted events by priority, then in order, so it arrives after
// them. Percentiles over the last frames, for the diagnostics bar.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <cstddef>

#include "backend/runtime/latency_stats.h"

namespace attendant::gui {

// GUI thread only (LatencyStats itself is thread-safe).
class FrameWorkMeter : public QObject {
  Q_OBJECT

 public:
  explicit FrameWorkMeter(std::size_t window_frames = 300, QObject* parent = nullptr);

  // Around one refresh. A refresh that begins before the previous frame's
  // end arrived (called directly, not from the loop) ends that frame there.
  void beginFrame();
  void endFrame();
  LatencyStats::Summary summary() const { return stats_.summary(); }

 protected:
  bool event(QEvent* event) override;

 private:
  void record();

  LatencyStats stats_;
  QElapsedTimer frame_;
  bool open_ = false;           // a frame began and has not been recorded
  std::uint64_t frame_id_ = 0;  // which frame the posted end event belongs to
};

}  // namespace attendant::gui
