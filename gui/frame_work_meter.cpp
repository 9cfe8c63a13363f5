#include "gui/frame_work_meter.h"

#include <QCoreApplication>
#include <QEvent>

namespace attendant::gui {
namespace {

const QEvent::Type kFrameEnd = static_cast<QEvent::Type>(QEvent::registerEventType());

// Carries the frame it ends, so an end that arrives after a newer frame
// began is ignored.
class FrameEndEvent : public QEvent {
 public:
  explicit FrameEndEvent(std::uint64_t frame) : QEvent(kFrameEnd), frame_(frame) {}
  std::uint64_t frame() const { return frame_; }

 private:
  std::uint64_t frame_;
};

}  // namespace

FrameWorkMeter::FrameWorkMeter(std::size_t window_frames, QObject* parent)
    : QObject(parent), stats_(window_frames) {}

void FrameWorkMeter::beginFrame() {
  if (open_) record();
  open_ = true;
  ++frame_id_;
  frame_.start();
}

void FrameWorkMeter::endFrame() {
  if (!open_) return;
  QCoreApplication::postEvent(this, new FrameEndEvent(frame_id_), Qt::LowEventPriority);
}

bool FrameWorkMeter::event(QEvent* event) {
  if (event->type() != kFrameEnd) return QObject::event(event);
  if (open_ && static_cast<FrameEndEvent*>(event)->frame() == frame_id_) record();
  return true;
}

void FrameWorkMeter::record() {
  stats_.record(Duration::nanoseconds(frame_.nsecsElapsed()));
  open_ = false;
}

}  // namespace attendant::gui
