// The enrollment store: one SQLite file (WAL journal) holding the enrolled
// users and their biometric samples.
//
// Tables (schema version 1, PRAGMA user_version; the file is marked with
// PRAGMA application_id so a foreign SQLite file is recognised):
//   users(id, name UNIQUE, created_ns, consent)
//   face_samples(user_id, seq, width, height, pixels)       prepared patches
//   skeleton_samples(user_id, seq, body_id, joints)          20 x (x y z) + states
//   dress_templates(user_id, valid_mask, features)           Z(0), 320 floats
//   models(user_id, kind, version, params, blob)             trained models (stored_user_model.h)
// Every user's rows reference users(id) ON DELETE CASCADE, so deleting a
// user removes all of their biometric data; the file is then compacted
// (VACUUM) so nothing of it remains in free pages. Every change runs in one
// transaction. New files are created with mode 0600. A file that is not
// SQLite, or is SQLite without the application id, or has a newer schema, is
// refused with an error and never written.
//
// Not thread-safe: one instance per thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/recognition/enrollment/enrollment_types.h"

struct sqlite3;

namespace attendant::recognition {

constexpr int kEnrollmentSchemaVersion = 1;
constexpr std::int32_t kEnrollmentApplicationId = 0x41544e44;  // "ATND"

struct EnrolledUserInfo {
  std::string name;
  std::int64_t created_ns = 0;
  bool consent = false;
  int face_samples = 0;
  int skeleton_samples = 0;
  bool has_dress = false;
  std::int64_t id = 0;  // users.id; the id of a deleted user may be given to a later one
};

// A record of a trained model: what it was trained with and how it
// validated (text), and an optional binary payload.
struct ModelRecord {
  std::string kind;  // "user_model"
  int version = 1;
  std::string params;
  std::string blob;
};

class EnrollmentStore {
 public:
  // Opens or creates `path` (its folder must exist).
  static Result<std::unique_ptr<EnrollmentStore>> open(const std::string& path);
  ~EnrollmentStore();

  // alreadyExists-like invalidArgument when the name is taken (delete first).
  Status addUser(const EnrollmentSamples& samples);
  Status putModel(const std::string& name, const ModelRecord& model);
  Result<std::vector<EnrolledUserInfo>> listUsers() const;
  Result<EnrollmentSamples> loadUser(const std::string& name) const;
  Result<std::vector<ModelRecord>> loadModels(const std::string& name) const;
  // Removes the user and every sample and model of theirs, then compacts.
  Status deleteUser(const std::string& name);
  // Writes the user (samples and models) to a new store file `path`
  // (refused if it exists).
  Status exportUser(const std::string& name, const std::string& path) const;
  // Copies every user of another store file into this one; a name already
  // present is an error and nothing is imported.
  Result<std::vector<std::string>> importFrom(const std::string& path);

  const std::string& path() const { return path_; }
  int schemaVersion() const;

 private:
  EnrollmentStore(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  Status migrate();

  sqlite3* db_;
  std::string path_;
};

}  // namespace attendant::recognition
