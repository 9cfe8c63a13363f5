#include "gui/enrollment_adapter.h"

namespace attendant::gui {
namespace {

widgets::EnrollmentProgress::State panelState(msg::EnrollmentStatus::State state) {
  using In = msg::EnrollmentStatus::State;
  using Out = widgets::EnrollmentProgress::State;
  switch (state) {
    case In::kIdle:
      return Out::kIdle;
    case In::kCapturing:
      return Out::kCapturing;
    case In::kTraining:
      return Out::kTraining;
    case In::kDone:
      return Out::kDone;
    case In::kFailed:
      return Out::kFailed;
  }
  return Out::kIdle;
}

}  // namespace

widgets::EnrollmentProgress enrollmentProgress(const msg::EnrollmentStatus& status) {
  widgets::EnrollmentProgress p;
  p.state = panelState(status.state);
  p.person = QString::fromStdString(status.person);
  p.frames_seen = status.frames_seen;
  p.frames_target = status.frames_target;
  p.frames_rejected = status.frames_rejected;
  p.last_rejection = QString::fromStdString(status.last_rejection);
  p.face_samples = status.face_samples;
  p.skeleton_samples = status.skeleton_samples;
  p.face_far = status.face_far;
  p.face_frr = status.face_frr;
  p.body_far = status.body_far;
  p.body_frr = status.body_frr;
  p.user_id = static_cast<qint64>(status.user_id);
  p.detail = QString::fromStdString(status.detail);
  return p;
}

}  // namespace attendant::gui
