// Manage users from the console: feeds the enrolled-users panel from the
// Backend facade's store operations (list, export, import; as
// `attendant-users` does them) and deletes through the command ENROLL_DELETE,
// so a running recognition stage drops the user's model too. The list is
// read again after a delete, an import and a stored enrollment.
#pragma once

#include <QObject>
#include <QString>
#include <QVector>
#include <vector>

#include "widgets/enrolled_users_panel.h"

namespace attendant {
class Backend;
namespace recognition {
struct EnrolledUserInfo;
}
}  // namespace attendant

namespace attendant::gui {

class ConsoleController;
class MainWindow;

// The panel's rows. `created_ns` past 2001 is wall time (UTC); earlier it is
// the simulated time of a live capture.
QVector<widgets::EnrolledUserRow> enrolledUserRows(
    const std::vector<recognition::EnrolledUserInfo>& users);

// GUI thread only. `backend`, `controller` and `window` must outlive it.
class EnrolledUsersController : public QObject {
  Q_OBJECT

 public:
  EnrolledUsersController(Backend& backend, ConsoleController& controller, MainWindow& window,
                          QObject* parent = nullptr);

  void refresh();

 private:
  void onDelete(const QString& id, const QString& name);
  void onExport(const QString& name, const QString& file);
  void onImport(const QString& file);
  void onAnswered(const QString& kind, bool accepted, const QString& reason);

  Backend& backend_;
  ConsoleController& controller_;
  widgets::EnrolledUsersPanel& panel_;
};

}  // namespace attendant::gui
