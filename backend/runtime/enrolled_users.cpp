#include "backend/runtime/enrolled_users.h"

#include <filesystem>

namespace attendant {
namespace {

Status storeConfigured(const std::string& store_path) {
  if (!store_path.empty()) return Status::ok();
  return failedPrecondition(
      "no enrollment store is configured: set enrollment.store_path (e.g. --set "
      "enrollment.store_path=/path/users.db) before start");
}

// Reading and exporting must not create a store from a mistyped path.
Result<std::unique_ptr<recognition::EnrollmentStore>> openExisting(const std::string& store_path) {
  if (Status s = storeConfigured(store_path); !s.isOk()) return s;
  if (!std::filesystem::exists(store_path)) {
    return notFound("the enrollment store '" + store_path +
                    "' (enrollment.store_path) does not exist yet: enroll a user or import one");
  }
  return recognition::EnrollmentStore::open(store_path);
}

}  // namespace

Result<std::vector<recognition::EnrolledUserInfo>> listEnrolledUsers(
    const std::string& store_path) {
  auto store = openExisting(store_path);
  if (!store.isOk()) return store.status();
  return store.value()->listUsers();
}

Status exportEnrolledUser(const std::string& store_path, const std::string& name,
                          const std::string& file) {
  auto store = openExisting(store_path);
  if (!store.isOk()) return store.status();
  return store.value()->exportUser(name, file);
}

Result<std::vector<std::string>> importEnrolledUsers(const std::string& store_path,
                                                     const std::string& file) {
  if (Status s = storeConfigured(store_path); !s.isOk()) return s;
  if (!std::filesystem::exists(file)) {
    return notFound("import file '" + file + "' does not exist");
  }
  // SQLite takes an empty file for an empty database; it is no export.
  if (std::filesystem::is_regular_file(file) && std::filesystem::file_size(file) == 0) {
    return invalidArgument("import file '" + file + "' is empty, not an enrollment store");
  }
  auto store = recognition::EnrollmentStore::open(store_path);
  if (!store.isOk()) return store.status();
  return store.value()->importFrom(file);
}

}  // namespace attendant
