#include "widgets/enrollment_panel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

namespace attendant::widgets {
namespace {

using State = EnrollmentProgress::State;

QString percent(double rate) { return QString::number(100.0 * rate, 'f', 1) + " %"; }

}  // namespace

QString enrollmentStateName(State state) {
  switch (state) {
    case State::kIdle:
      return "IDLE";
    case State::kCapturing:
      return "CAPTURING";
    case State::kTraining:
      return "TRAINING";
    case State::kDone:
      return "DONE";
    case State::kFailed:
      return "FAILED";
  }
  return "?";
}

EnrollmentPanel::EnrollmentPanel(QWidget* parent)
    : QWidget(parent),
      name_(new QLineEdit(this)),
      picked_(new QLabel(this)),
      unpick_(new QPushButton(tr("Clear"), this)),
      consent_(new QCheckBox(tr("The person agrees to be enrolled"), this)),
      start_(new QPushButton(tr("Start"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      state_(new QLabel(this)),
      progress_bar_(new QProgressBar(this)),
      feedback_(new QLabel(this)),
      result_(new QLabel(this)),
      validation_(new QGroupBox(tr("Validation scores"), this)),
      face_distribution_(new ScoreDistributionView(validation_)),
      body_distribution_(new ScoreDistributionView(validation_)),
      reply_(new QLabel(tr("no request sent yet"), this)),
      delete_box_(new QGroupBox(tr("Delete an enrolled user of the robot"), this)),
      delete_id_(new QLineEdit(this)),
      delete_(new QPushButton(tr("Delete\u2026"), this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  auto* enroll = new QGroupBox(tr("Enroll a person"), this);
  auto* form = new QFormLayout(enroll);
  name_->setObjectName("enrollName");
  name_->setPlaceholderText(tr("name"));
  name_->setMaxLength(64);  // the backend's limit
  form->addRow(tr("Name"), name_);
  auto* who = new QHBoxLayout();
  picked_->setObjectName("enrollPicked");
  unpick_->setObjectName("enrollUnpick");
  unpick_->setToolTip(tr("Enroll the person nearest the camera's axis instead"));
  who->addWidget(picked_, 1);
  who->addWidget(unpick_);
  form->addRow(tr("Person"), who);
  connect(unpick_, &QPushButton::clicked, this, [this] { setPickedBody(0); });
  setPickedBody(0);
  consent_->setObjectName("enrollConsent");
  consent_->setToolTip(
      tr("Their face images, body measurements and dress colours are stored for recognition.\n"
         "Ask again for every person: changing the name clears this."));
  form->addRow(consent_);
  auto* buttons = new QHBoxLayout();
  start_->setObjectName("enrollStart");
  cancel_->setObjectName("enrollCancel");
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  form->addRow(buttons);
  layout->addWidget(enroll);

  auto* capture = new QGroupBox(tr("Capture"), this);
  auto* capture_layout = new QVBoxLayout(capture);
  state_->setObjectName("enrollState");
  progress_bar_->setObjectName("enrollProgress");
  feedback_->setObjectName("enrollFeedback");
  feedback_->setWordWrap(true);
  result_->setObjectName("enrollResult");
  result_->setWordWrap(true);
  result_->setTextFormat(Qt::RichText);
  capture_layout->addWidget(state_);
  capture_layout->addWidget(progress_bar_);
  capture_layout->addWidget(feedback_);
  capture_layout->addWidget(result_);
  layout->addWidget(capture);

  validation_->setObjectName("enrollValidation");
  face_distribution_->setObjectName("enrollFaceScores");
  body_distribution_->setObjectName("enrollBodyScores");
  auto* validation_layout = new QVBoxLayout(validation_);
  validation_layout->addWidget(face_distribution_);
  validation_layout->addWidget(body_distribution_);
  layout->addWidget(validation_);

  reply_->setObjectName("enrollReply");
  reply_->setWordWrap(true);
  reply_->setTextFormat(Qt::RichText);
  layout->addWidget(reply_);

  delete_box_->setObjectName("enrollDeleteBox");
  auto* users_layout = new QHBoxLayout(delete_box_);
  delete_id_->setObjectName("enrollDeleteId");
  delete_id_->setPlaceholderText(tr("user id or name"));
  delete_->setObjectName("enrollDelete");
  users_layout->addWidget(delete_id_, 1);
  users_layout->addWidget(delete_);
  layout->addWidget(delete_box_);
  delete_box_->hide();
  layout->addStretch(1);

  // Consent is given for the person named: another name needs it again.
  connect(name_, &QLineEdit::textEdited, this, [this] {
    consent_->setChecked(false);
    refreshButtons();
  });
  connect(name_, &QLineEdit::textChanged, this, [this] { refreshButtons(); });
  connect(consent_, &QCheckBox::toggled, this, [this] { refreshButtons(); });
  connect(delete_id_, &QLineEdit::textChanged, this, [this] { refreshButtons(); });
  connect(start_, &QPushButton::clicked, this, &EnrollmentPanel::onStart);
  connect(cancel_, &QPushButton::clicked, this, &EnrollmentPanel::cancelRequested);
  connect(delete_, &QPushButton::clicked, this, &EnrollmentPanel::onDelete);
  setProgress(progress_);
}

void EnrollmentPanel::setProgress(const EnrollmentProgress& progress) {
  progress_ = progress;
  const QString name = progress.person.isEmpty() ? QString() : " \u2014 " + progress.person;
  state_->setText(enrollmentStateName(progress.state) + name);

  progress_bar_->setRange(0, std::max(1, progress.frames_target));
  progress_bar_->setValue(std::clamp(progress.frames_seen, 0, std::max(1, progress.frames_target)));
  progress_bar_->setFormat(progress.state == State::kTraining ? tr("training\u2026")
                                                              : tr("%v / %m frames"));

  if (progress.state == State::kIdle) {
    feedback_->clear();
  } else {
    QString text = tr("face samples %1, skeleton samples %2")
                       .arg(progress.face_samples)
                       .arg(progress.skeleton_samples);
    if (progress.frames_rejected > 0) {
      text += tr("; %1 of %2 frames rejected, last: %3")
                  .arg(progress.frames_rejected)
                  .arg(progress.frames_seen)
                  .arg(progress.last_rejection);
    } else {
      text += tr("; no frame rejected");
    }
    feedback_->setText(text);
  }

  if (progress.state == State::kDone) {
    const QString stored = progress.user_id > 0 ? tr("stored as user %1").arg(progress.user_id)
                                                : tr("kept in memory only");
    // Without face samples there was no face model to validate: 0 % would mislead.
    const QString face =
        progress.face_samples > 0
            ? tr("face FAR %1, FRR %2").arg(percent(progress.face_far), percent(progress.face_frr))
            : tr("face not validated (no face samples)");
    result_->setText(tr("<b style='color:#8ee08e'>enrolled</b> (%1)<br>"
                        "validation: %2; upper body FAR %3, FRR %4")
                         .arg(stored.toHtmlEscaped(), face, percent(progress.body_far),
                              percent(progress.body_frr)));
    face_distribution_->setDistribution(progress.face_distribution);
    body_distribution_->setDistribution(progress.body_distribution);
    // No face model, no face scores: an empty plot would only take room.
    face_distribution_->setVisible(progress.face_samples > 0);
  } else if (progress.state == State::kFailed) {
    result_->setText(
        tr("<b style='color:#ff8a80'>failed</b>: %1").arg(progress.detail.toHtmlEscaped()));
  } else {
    result_->clear();
  }
  validation_->setVisible(progress.state == State::kDone);
  refreshButtons();
}

void EnrollmentPanel::showReply(const QString& request, bool accepted, const QString& reason) {
  reply_->setText(QString("<b style='color:%1'>%2 %3</b>: %4")
                      .arg(accepted ? "#8ee08e" : "#ff8a80", request.toHtmlEscaped(),
                           accepted ? tr("accepted") : tr("refused"), reason.toHtmlEscaped()));
}

void EnrollmentPanel::setConnected(bool connected) {
  connected_ = connected;
  refreshButtons();
}

void EnrollmentPanel::refreshButtons() {
  const bool busy = progress_.state == State::kCapturing || progress_.state == State::kTraining;
  const bool named = !name_->text().trimmed().isEmpty();
  start_->setEnabled(connected_ && !busy && named && consent_->isChecked());
  if (!connected_) {
    start_->setToolTip(tr("disconnected from the backend"));
  } else if (busy) {
    start_->setToolTip(tr("an enrollment is in progress"));
  } else if (!named) {
    start_->setToolTip(tr("type the person's name first"));
  } else if (!consent_->isChecked()) {
    start_->setToolTip(tr("the person's consent is needed first"));
  } else {
    start_->setToolTip(tr("capture, train and store %1").arg(name_->text().trimmed()));
  }
  // Training runs to its end in the backend; only the capture can be dropped.
  cancel_->setEnabled(connected_ && progress_.state == State::kCapturing);
  delete_->setEnabled(connected_ && !delete_id_->text().trimmed().isEmpty());
}

void EnrollmentPanel::setDeleteByIdVisible(bool visible) { delete_box_->setVisible(visible); }

bool EnrollmentPanel::deleteByIdVisible() const { return !delete_box_->isHidden(); }

void EnrollmentPanel::setPickedBody(quint32 body_id) {
  picked_body_ = body_id;
  picked_->setText(pickedText());
  unpick_->setEnabled(body_id != 0);
}

QString EnrollmentPanel::pickedText() const {
  return picked_body_ != 0
             ? tr("body %1 (clicked in the camera view or the 3D scene)").arg(picked_body_)
             : tr("nearest the camera's axis (click a person to choose)");
}

void EnrollmentPanel::onStart() {
  const QString name = name_->text().trimmed();
  if (name.isEmpty() || !consent_->isChecked()) return;
  // Used up: the next enrollment asks again.
  consent_->setChecked(false);
  emit startRequested(name);
}

void EnrollmentPanel::onDelete() {
  const QString id = delete_id_->text().trimmed();
  if (id.isEmpty()) return;
  const QString question =
      tr("Delete the enrolled user %1 with their samples and model? This cannot be undone.")
          .arg(id);
  const bool confirmed = confirm_delete_ ? confirm_delete_(question)
                                         : QMessageBox::question(this, tr("Delete user?"),
                                                                 question) == QMessageBox::Yes;
  if (!confirmed) return;
  delete_id_->clear();
  emit deleteRequested(id);
}

QString EnrollmentPanel::stateText() const { return state_->text(); }
QString EnrollmentPanel::feedbackText() const { return feedback_->text(); }
QString EnrollmentPanel::resultText() const { return result_->text(); }
QString EnrollmentPanel::replyText() const { return reply_->text(); }

}  // namespace attendant::widgets
