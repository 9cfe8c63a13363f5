#include "widgets/enrolled_users_panel.h"

#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace attendant::widgets {
namespace {

enum Column { kId, kName, kCreated, kConsent, kSamples, kDress, kColumns };

QTableWidgetItem* cell(const QString& text, bool number = false) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QString yesNo(bool value) { return value ? QObject::tr("yes") : QObject::tr("no"); }

}  // namespace

EnrolledUsersPanel::EnrolledUsersPanel(QWidget* parent)
    : QWidget(parent),
      table_(new QTableWidget(0, kColumns, this)),
      note_(new QLabel(this)),
      refresh_(new QPushButton(tr("Refresh"), this)),
      delete_(new QPushButton(tr("Delete\u2026"), this)),
      export_(new QPushButton(tr("Export\u2026"), this)),
      import_(new QPushButton(tr("Import\u2026"), this)),
      message_(new QLabel(this)) {
  setObjectName("enrolledUsersPanel");
  table_->setObjectName("enrolledUsersTable");
  table_->setHorizontalHeaderLabels(
      {tr("ID"), tr("Name"), tr("Enrolled"), tr("Consent"), tr("Samples"), tr("Dress")});
  table_->horizontalHeaderItem(kSamples)->setToolTip(tr("face samples / skeleton samples"));
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  // The short columns as wide as their content, the name and the date
  // sharing (and eliding in) what is left, so Dress stays in view at the
  // dock's default width; the date's tooltip has it whole.
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(kName, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(kCreated, QHeaderView::Stretch);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->horizontalHeader()->setMinimumSectionSize(36);
  note_->setObjectName("enrolledUsersNote");
  note_->setWordWrap(true);
  note_->hide();
  delete_->setObjectName("deleteUserButton");
  export_->setObjectName("exportUserButton");
  import_->setObjectName("importUsersButton");
  import_->setToolTip(tr("Copy every user of a store file written by Export into this store"));
  message_->setObjectName("enrolledUsersMessage");
  message_->setWordWrap(true);

  auto* buttons = new QHBoxLayout;
  for (QPushButton* button : {refresh_, delete_, export_, import_}) buttons->addWidget(button);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(new QLabel(tr("<b>Enrolled users</b>"), this));
  layout->addWidget(table_, 1);
  layout->addWidget(note_);
  layout->addLayout(buttons);
  layout->addWidget(message_);

  connect(refresh_, &QPushButton::clicked, this, &EnrolledUsersPanel::refreshRequested);
  connect(delete_, &QPushButton::clicked, this, &EnrolledUsersPanel::onDelete);
  connect(export_, &QPushButton::clicked, this, &EnrolledUsersPanel::onExport);
  connect(import_, &QPushButton::clicked, this, &EnrolledUsersPanel::onImport);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &EnrolledUsersPanel::refreshButtons);
  refreshButtons();
}

void EnrolledUsersPanel::setUsers(const QVector<EnrolledUserRow>& users) {
  const EnrolledUserRow* before = selected();
  const QString kept = before != nullptr ? before->name : QString();
  users_ = users;
  note_->hide();
  table_->setRowCount(0);
  table_->setRowCount(users_.size());
  for (int row = 0; row < users_.size(); ++row) {
    const EnrolledUserRow& u = users_[row];
    table_->setItem(row, kId, cell(QString::number(u.id), true));
    table_->setItem(row, kName, cell(u.name));
    table_->setItem(row, kCreated, cell(u.created));
    table_->item(row, kCreated)->setToolTip(u.created);
    table_->setItem(row, kConsent, cell(yesNo(u.consent)));
    table_->setItem(row, kSamples,
                    cell(QString("%1 / %2").arg(u.face_samples).arg(u.skeleton_samples), true));
    table_->setItem(row, kDress, cell(yesNo(u.has_dress)));
  }
  if (users_.isEmpty()) {
    note_->setText(tr("The store holds no users yet: enroll one above, or import one."));
    note_->show();
  }
  if (!kept.isEmpty()) selectUser(kept);
  refreshButtons();
}

void EnrolledUsersPanel::setUnavailable(const QString& reason) {
  users_.clear();
  table_->setRowCount(0);
  note_->setText(reason);
  note_->show();
  refreshButtons();
}

void EnrolledUsersPanel::setConnected(bool connected) {
  connected_ = connected;
  refreshButtons();
}

void EnrolledUsersPanel::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? "color: #ff6e6e;" : "color: #9ccc65;");
}

QString EnrolledUsersPanel::messageText() const { return message_->text(); }

bool EnrolledUsersPanel::selectUser(const QString& name) {
  for (int row = 0; row < users_.size(); ++row) {
    if (users_[row].name == name) {
      table_->selectRow(row);
      return true;
    }
  }
  return false;
}

const EnrolledUserRow* EnrolledUsersPanel::selected() const {
  const QList<QTableWidgetItem*> items = table_->selectedItems();
  if (items.isEmpty()) return nullptr;
  const int row = items.first()->row();
  return row >= 0 && row < users_.size() ? &users_[row] : nullptr;
}

void EnrolledUsersPanel::onDelete() {
  const EnrolledUserRow* user = selected();
  if (user == nullptr) return;
  const QString question =
      tr("Delete user %1 '%2' and all of their biometric data (%3 face and %4 skeleton "
         "samples, dress template, model)? This cannot be undone.")
          .arg(user->id)
          .arg(user->name)
          .arg(user->face_samples)
          .arg(user->skeleton_samples);
  const bool confirmed = confirm_delete_
                             ? confirm_delete_(question)
                             : QMessageBox::question(this, tr("Delete user"), question,
                                                     QMessageBox::Yes | QMessageBox::No,
                                                     QMessageBox::No) == QMessageBox::Yes;
  if (!confirmed) {
    showMessage(tr("not deleted"), false);
    return;
  }
  emit deleteRequested(QString::number(user->id), user->name);
}

void EnrolledUsersPanel::onExport() {
  const EnrolledUserRow* user = selected();
  if (user == nullptr) return;
  const QString suggested = QDir::home().filePath(user->name + ".users.db");
  // The store refuses to overwrite a file, so the dialog does not offer to.
  const QString file =
      pick_export_ ? pick_export_(suggested)
                   : QFileDialog::getSaveFileName(this, tr("Export user %1").arg(user->name),
                                                  suggested, tr("Enrollment stores (*.db)"),
                                                  nullptr, QFileDialog::DontConfirmOverwrite);
  if (!file.isEmpty()) emit exportRequested(user->name, file);
}

void EnrolledUsersPanel::onImport() {
  const QString file =
      pick_import_ ? pick_import_()
                   : QFileDialog::getOpenFileName(this, tr("Import users"), QDir::homePath(),
                                                  tr("Enrollment stores (*.db);;All files (*)"));
  if (!file.isEmpty()) emit importRequested(file);
}

void EnrolledUsersPanel::refreshButtons() {
  const bool chosen = selected() != nullptr;
  delete_->setEnabled(chosen && connected_);
  export_->setEnabled(chosen);
  const QString pick = tr("Select a user in the table first");
  delete_->setToolTip(!connected_ ? tr("Disconnected: the delete command cannot be sent")
                      : chosen    ? tr("Delete the selected user and all of their data")
                                  : pick);
  export_->setToolTip(chosen ? tr("Write the selected user to a new store file") : pick);
}

}  // namespace attendant::widgets
