#include "gui/enrolled_users_controller.h"

#include <QDateTime>

#include "backend/recognition/enrollment/enrollment_store.h"
#include "backend/runtime/backend.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/qt_text.h"

namespace attendant::gui {
namespace {

constexpr char kDeleteKind[] = "ENROLL_DELETE";
constexpr std::int64_t kWallClockFromNs = 1'000'000'000'000'000'000;  // 2001-09-09

QString createdText(std::int64_t ns) {
  if (ns < kWallClockFromNs) {
    return QObject::tr("sim t = %1 s").arg(static_cast<double>(ns) * 1e-9, 0, 'f', 1);
  }
  return QDateTime::fromMSecsSinceEpoch(ns / 1'000'000, Qt::UTC).toString("yyyy-MM-dd hh:mm") + "Z";
}

}  // namespace

QVector<widgets::EnrolledUserRow> enrolledUserRows(
    const std::vector<recognition::EnrolledUserInfo>& users) {
  QVector<widgets::EnrolledUserRow> rows;
  for (const recognition::EnrolledUserInfo& u : users) {
    rows.append({u.id, qs(u.name), createdText(u.created_ns), u.consent, u.face_samples,
                 u.skeleton_samples, u.has_dress});
  }
  return rows;
}

EnrolledUsersController::EnrolledUsersController(Backend& backend, ConsoleController& controller,
                                                 MainWindow& window, QObject* parent)
    : QObject(parent),
      backend_(backend),
      controller_(controller),
      panel_(*window.enrolledUsersPanel()) {
  using Panel = widgets::EnrolledUsersPanel;
  connect(&panel_, &Panel::refreshRequested, this, &EnrolledUsersController::refresh);
  connect(&panel_, &Panel::deleteRequested, this, &EnrolledUsersController::onDelete);
  connect(&panel_, &Panel::exportRequested, this, &EnrolledUsersController::onExport);
  connect(&panel_, &Panel::importRequested, this, &EnrolledUsersController::onImport);
  connect(&controller_, &ConsoleController::commandAnswered, this,
          &EnrolledUsersController::onAnswered);
  connect(&controller_, &ConsoleController::enrollmentStored, this,
          &EnrolledUsersController::refresh);
  refresh();
}

void EnrolledUsersController::refresh() {
  auto users = backend_.listEnrolledUsers();
  if (!users.isOk()) {
    panel_.setUnavailable(qs(users.status().message()));
    return;
  }
  panel_.setUsers(enrolledUserRows(users.value()));
}

void EnrolledUsersController::onDelete(const QString& id, const QString& name) {
  if (controller_.sendCommand(kDeleteKind, id) == 0) return;
  panel_.showMessage(tr("deleting %1 '%2'\u2026").arg(id, name), false);
}

void EnrolledUsersController::onAnswered(const QString& kind, bool accepted,
                                         const QString& reason) {
  if (kind != kDeleteKind) return;
  panel_.showMessage(accepted ? reason : tr("not deleted: %1").arg(reason), !accepted);
  refresh();
}

void EnrolledUsersController::onExport(const QString& name, const QString& file) {
  const Status status = backend_.exportEnrolledUser(name.toStdString(), file.toStdString());
  panel_.showMessage(status.isOk() ? tr("exported '%1' to %2").arg(name, file)
                                   : tr("not exported: %1").arg(qs(status.message())),
                     !status.isOk());
}

void EnrolledUsersController::onImport(const QString& file) {
  auto names = backend_.importEnrolledUsers(file.toStdString());
  if (!names.isOk()) {
    panel_.showMessage(tr("not imported: %1").arg(qs(names.status().message())), true);
    return;
  }
  QStringList list;
  for (const std::string& n : names.value()) list.append(qs(n));
  panel_.showMessage(
      tr("imported %n user(s) from %1: %2", nullptr, list.size()).arg(file, list.join(", ")),
      false);
  refresh();
}

}  // namespace attendant::gui
