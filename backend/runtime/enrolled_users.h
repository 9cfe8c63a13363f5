// The enrolled users of an enrollment store, for a console: list, export and
// import, the operations `attendant-users list|export|import` run, on
// recognition::EnrollmentStore. Deleting a user goes through the command
// ENROLL_DELETE instead, so a running recognition stage drops that user's
// model too. Each call opens the store for itself (an EnrollmentStore is
// one per thread; SQLite serialises it against the recognition stage's).
#pragma once

#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/recognition/enrollment/enrollment_store.h"

namespace attendant {

// `store_path`: the backend's enrollment.store_path. An empty path, or a
// store file that does not exist yet, is an error naming the setting.
Result<std::vector<recognition::EnrolledUserInfo>> listEnrolledUsers(const std::string& store_path);
// Writes the user `name` (samples and models) to the new store file `file`.
Status exportEnrolledUser(const std::string& store_path, const std::string& name,
                          const std::string& file);
// Copies every user of the store file `file` into the store (created if
// need be); returns their names. Nothing is imported when a name is taken.
Result<std::vector<std::string>> importEnrolledUsers(const std::string& store_path,
                                                     const std::string& file);

}  // namespace attendant
