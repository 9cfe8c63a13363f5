// Enrolling a person from the console: who (the person clicked in the camera
// view or the 3D scene, else the one nearest the camera's axis), a name, their consent, Start
// and Cancel, the capture's progress with live quality feedback (samples so
// far, the last rejection), the validation result when training is done
// (FAR/FRR and the genuine/impostor score distributions behind them), and
// deleting an enrolled user by id after a confirmation. Plain data in
// (EnrollmentProgress), requests out (signals); the panel sends nothing
// itself.
#pragma once

#include <QString>
#include <QWidget>
#include <functional>

#include "widgets/score_distribution_view.h"

class QCheckBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace attendant::widgets {

// One report of the enrollment in progress (mirrors /enrollment/status).
struct EnrollmentProgress {
  enum class State { kIdle, kCapturing, kTraining, kDone, kFailed };
  State state = State::kIdle;
  QString person;
  int frames_seen = 0;      // camera frames offered to the capture so far
  int frames_target = 0;    // frames of a whole capture (the capture length)
  int frames_rejected = 0;  // frames the quality checks refused
  QString last_rejection;   // why the last refused frame was refused
  int face_samples = 0;
  int skeleton_samples = 0;
  double face_far = 0.0;  // validation false acceptance rate, [0, 1]
  double face_frr = 0.0;  // validation false rejection rate, [0, 1]
  double body_far = 0.0;
  double body_frr = 0.0;
  // The validation scores the rates came from (DONE); empty when none.
  ScoreDistribution face_distribution;
  ScoreDistribution body_distribution;
  qint64 user_id = 0;  // the store's id; 0 when the user was not stored
  QString detail;      // the outcome or the reason of a failure
};

// GUI thread only.
class EnrollmentPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EnrollmentPanel(QWidget* parent = nullptr);

  void setProgress(const EnrollmentProgress& progress);
  // The backend's answer to a request ("ENROLL_START", accepted, reason).
  void showReply(const QString& request, bool accepted, const QString& reason);
  // Disconnected: no request can be sent.
  void setConnected(bool connected);
  // The person clicked in the camera view or the 3D scene (their skeleton's body id), or
  // 0: the person nearest the camera's axis. Start enrolls that person.
  void setPickedBody(quint32 body_id);
  quint32 pickedBody() const { return picked_body_; }
  QString pickedText() const;
  // The delete-by-id box: only for a remote robot, whose users the enrolled
  // users table cannot list (that table deletes everywhere else). Hidden
  // by default.
  void setDeleteByIdVisible(bool visible);
  bool deleteByIdVisible() const;
  // Replaces the delete confirmation dialog (tests); returns whether to delete.
  void setDeleteConfirmation(std::function<bool(const QString& question)> confirm) {
    confirm_delete_ = std::move(confirm);
  }

  EnrollmentProgress::State state() const { return progress_.state; }
  QLineEdit* nameEdit() const { return name_; }
  QCheckBox* consentBox() const { return consent_; }
  QPushButton* startButton() const { return start_; }
  QPushButton* cancelButton() const { return cancel_; }
  QLineEdit* deleteEdit() const { return delete_id_; }
  QPushButton* deleteButton() const { return delete_; }
  QProgressBar* progressBar() const { return progress_bar_; }
  // The validation score distributions, shown once training is done.
  QGroupBox* validationBox() const { return validation_; }
  ScoreDistributionView* faceDistributionView() const { return face_distribution_; }
  ScoreDistributionView* bodyDistributionView() const { return body_distribution_; }
  QString stateText() const;
  QString feedbackText() const;
  QString resultText() const;
  QString replyText() const;

 signals:
  void startRequested(const QString& person_name);
  void cancelRequested();
  void deleteRequested(const QString& user_id);

 private:
  void onStart();
  void onDelete();
  void refreshButtons();

  QLineEdit* name_;
  QLabel* picked_;
  QPushButton* unpick_;
  quint32 picked_body_ = 0;
  QCheckBox* consent_;
  QPushButton* start_;
  QPushButton* cancel_;
  QLabel* state_;
  QProgressBar* progress_bar_;
  QLabel* feedback_;
  QLabel* result_;
  QGroupBox* validation_;
  ScoreDistributionView* face_distribution_;
  ScoreDistributionView* body_distribution_;
  QLabel* reply_;
  QGroupBox* delete_box_;
  QLineEdit* delete_id_;
  QPushButton* delete_;
  EnrollmentProgress progress_;
  bool connected_ = true;
  std::function<bool(const QString&)> confirm_delete_;
};

// "CAPTURING"
QString enrollmentStateName(EnrollmentProgress::State state);

}  // namespace attendant::widgets
