// The users of the enrollment store: a table (id, name, when, consent,
// samples), Refresh, Delete after a confirmation, Export one user to a new
// store file, Import the users of such a file. Plain data in
// (EnrolledUserRow), requests out (signals); the panel changes nothing
// itself, and the dialogs are replaceable for tests.
#pragma once

#include <QString>
#include <QVector>
#include <QWidget>
#include <functional>

class QLabel;
class QPushButton;
class QTableWidget;

namespace attendant::widgets {

struct EnrolledUserRow {
  qint64 id = 0;  // the store's id
  QString name;
  QString created;  // when enrolled, as shown ("2026-12-21 04:10 UTC")
  bool consent = false;
  int face_samples = 0;
  int skeleton_samples = 0;
  bool has_dress = false;
};

// GUI thread only.
class EnrolledUsersPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EnrolledUsersPanel(QWidget* parent = nullptr);

  void setUsers(const QVector<EnrolledUserRow>& users);
  // No list to show (no store configured, a remote robot): the reason
  // replaces the table's content and the buttons that need it are disabled.
  void setUnavailable(const QString& reason);
  // Whether Delete can be sent (the command path is up).
  void setConnected(bool connected);
  void showMessage(const QString& text, bool error);

  // Replace the dialogs (tests): the delete confirmation returns whether to
  // delete; the file pickers return a path or "" for cancel.
  void setDeleteConfirmation(std::function<bool(const QString& question)> confirm) {
    confirm_delete_ = std::move(confirm);
  }
  void setExportPicker(std::function<QString(const QString& suggested)> pick) {
    pick_export_ = std::move(pick);
  }
  void setImportPicker(std::function<QString()> pick) { pick_import_ = std::move(pick); }

  QTableWidget* table() const { return table_; }
  QPushButton* refreshButton() const { return refresh_; }
  QPushButton* deleteButton() const { return delete_; }
  QPushButton* exportButton() const { return export_; }
  QPushButton* importButton() const { return import_; }
  QString messageText() const;
  int userCount() const { return users_.size(); }
  // Selects the row of the user `name` (false when there is none).
  bool selectUser(const QString& name);

 signals:
  void refreshRequested();
  // `id`: the store's id as text (what ENROLL_DELETE takes).
  void deleteRequested(const QString& id, const QString& name);
  void exportRequested(const QString& name, const QString& file);
  void importRequested(const QString& file);

 private:
  const EnrolledUserRow* selected() const;
  void onDelete();
  void onExport();
  void onImport();
  void refreshButtons();

  QTableWidget* table_;
  QLabel* note_;
  QPushButton* refresh_;
  QPushButton* delete_;
  QPushButton* export_;
  QPushButton* import_;
  QLabel* message_;
  QVector<EnrolledUserRow> users_;
  bool connected_ = true;
  std::function<bool(const QString&)> confirm_delete_;
  std::function<QString(const QString&)> pick_export_;
  std::function<QString()> pick_import_;
};

}  // namespace attendant::widgets
