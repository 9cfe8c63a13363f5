#include "gui/enrollment_adapter.h"

#include <QObject>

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

widgets::ScoreDistribution scoreDistribution(const msg::ValidationScores& scores,
                                             const QString& title, const QString& score_label) {
  widgets::ScoreDistribution out;
  out.title = title;
  out.score_label = score_label;
  out.genuine = QVector<double>(scores.genuine.begin(), scores.genuine.end());
  out.impostor = QVector<double>(scores.impostor.begin(), scores.impostor.end());
  out.threshold = scores.threshold;
  out.accept_below = scores.accept_below;
  out.min = 0.0;  // both modalities score in [0, 1]
  out.max = 1.0;
  return out;
}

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
  p.face_distribution = scoreDistribution(status.face_scores,
                                          QObject::tr("Face (FAR %1 %, FRR %2 %)")
                                              .arg(100.0 * status.face_far, 0, 'f', 1)
                                              .arg(100.0 * status.face_frr, 0, 'f', 1),
                                          QObject::tr("normalised face distance (low = match)"));
  p.body_distribution = scoreDistribution(status.body_scores,
                                          QObject::tr("Upper body (FAR %1 %, FRR %2 %)")
                                              .arg(100.0 * status.body_far, 0, 'f', 1)
                                              .arg(100.0 * status.body_frr, 0, 'f', 1),
                                          QObject::tr("body-size similarity (high = match)"));
  p.user_id = static_cast<qint64>(status.user_id);
  p.detail = QString::fromStdString(status.detail);
  return p;
}

}  // namespace attendant::gui
