#include "backend/recognition/enrollment/enrollment_store.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace attendant::recognition {
namespace {

constexpr int kSkeletonBlobBytes = msg::kJointCount * (3 * 8 + 1);

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) {
    rc_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool ok() const { return rc_ == SQLITE_OK; }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  void bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void bindBlob(int i, const void* data, std::size_t size) {
    sqlite3_bind_blob(stmt_, i, data, static_cast<int>(size), SQLITE_TRANSIENT);
  }
  // SQLITE_ROW or SQLITE_DONE, else an error code.
  int step() { return sqlite3_step(stmt_); }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }
  std::string text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p != nullptr ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }
  std::string blob(int col) const {
    const void* p = sqlite3_column_blob(stmt_, col);
    const int n = sqlite3_column_bytes(stmt_, col);
    return p != nullptr ? std::string(static_cast<const char*>(p), static_cast<std::size_t>(n))
                        : std::string();
  }

 private:
  sqlite3_stmt* stmt_ = nullptr;
  int rc_ = SQLITE_ERROR;
};

Status sqlError(sqlite3* db, const std::string& what) {
  return dataLoss("enrollment store: " + what + ": " + sqlite3_errmsg(db));
}

Status exec(sqlite3* db, const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    std::string message = error != nullptr ? error : "unknown error";
    sqlite3_free(error);
    return dataLoss(std::string("enrollment store: ") + message);
  }
  return Status::ok();
}

Result<std::int64_t> pragmaInt(sqlite3* db, const char* sql) {
  Statement q(db, sql);
  if (!q.ok() || q.step() != SQLITE_ROW) return sqlError(db, sql);
  return q.integer(0);
}

// Runs `body` inside one transaction; rolls back on error.
template <typename F>
Status transaction(sqlite3* db, F&& body) {
  if (Status s = exec(db, "BEGIN IMMEDIATE"); !s.isOk()) return s;
  Status s = body();
  if (!s.isOk()) {
    (void)exec(db, "ROLLBACK");
    return s;
  }
  return exec(db, "COMMIT");
}

std::string skeletonBlob(const msg::Skeleton& s) {
  std::string out(kSkeletonBlobBytes, '\0');
  char* p = out.data();
  for (int j = 0; j < msg::kJointCount; ++j) {
    for (int k = 0; k < 3; ++k) {
      const double v = s.joints[j][k];
      std::memcpy(p, &v, 8);
      p += 8;
    }
    *p++ = static_cast<char>(s.states[j]);
  }
  return out;
}

bool skeletonFromBlob(const std::string& blob, msg::Skeleton* s) {
  if (blob.size() != static_cast<std::size_t>(kSkeletonBlobBytes)) return false;
  const char* p = blob.data();
  for (int j = 0; j < msg::kJointCount; ++j) {
    for (int k = 0; k < 3; ++k) {
      std::memcpy(&s->joints[j][k], p, 8);
      p += 8;
    }
    const auto state = static_cast<std::uint8_t>(*p++);
    if (state > 2) return false;
    s->states[j] = static_cast<msg::JointState>(state);
  }
  return true;
}

Result<std::int64_t> userId(sqlite3* db, const std::string& name) {
  Statement q(db, "SELECT id FROM users WHERE name = ?");
  q.bind(1, name);
  if (q.step() != SQLITE_ROW) return notFound("enrollment store: no user '" + name + "'");
  return q.integer(0);
}

Status insertSamples(sqlite3* db, const EnrollmentSamples& samples) {
  {
    Statement q(db, "INSERT INTO users(name, created_ns, consent) VALUES(?, ?, ?)");
    q.bind(1, samples.name);
    q.bind(2, samples.created_ns);
    q.bind(3, samples.consent ? 1 : 0);
    if (q.step() != SQLITE_DONE) return sqlError(db, "adding user '" + samples.name + "'");
  }
  const std::int64_t id = sqlite3_last_insert_rowid(db);
  for (std::size_t i = 0; i < samples.faces.size(); ++i) {
    const cv::Mat face =
        samples.faces[i].isContinuous() ? samples.faces[i] : samples.faces[i].clone();
    if (face.type() != CV_8UC1) return invalidArgument("face sample is not 8-bit grey");
    Statement q(db,
                "INSERT INTO face_samples(user_id, seq, width, height, pixels) "
                "VALUES(?, ?, ?, ?, ?)");
    q.bind(1, id);
    q.bind(2, static_cast<std::int64_t>(i));
    q.bind(3, face.cols);
    q.bind(4, face.rows);
    q.bindBlob(5, face.data, face.total());
    if (q.step() != SQLITE_DONE) return sqlError(db, "adding a face sample");
  }
  for (std::size_t i = 0; i < samples.skeletons.size(); ++i) {
    Statement q(db,
                "INSERT INTO skeleton_samples(user_id, seq, body_id, joints) VALUES(?, ?, ?, ?)");
    q.bind(1, id);
    q.bind(2, static_cast<std::int64_t>(i));
    q.bind(3, samples.skeletons[i].body_id);
    const std::string blob = skeletonBlob(samples.skeletons[i]);
    q.bindBlob(4, blob.data(), blob.size());
    if (q.step() != SQLITE_DONE) return sqlError(db, "adding a skeleton sample");
  }
  if (samples.dress.valid.any()) {
    Statement q(db, "INSERT INTO dress_templates(user_id, valid_mask, features) VALUES(?, ?, ?)");
    q.bind(1, id);
    q.bind(2, static_cast<std::int64_t>(samples.dress.valid.to_ulong()));
    q.bindBlob(3, samples.dress.features.data(), sizeof(float) * samples.dress.features.size());
    if (q.step() != SQLITE_DONE) return sqlError(db, "adding the dress template");
  }
  return Status::ok();
}

Status insertModel(sqlite3* db, std::int64_t id, const ModelRecord& model) {
  Statement q(db,
              "INSERT OR REPLACE INTO models(user_id, kind, version, params, blob) "
              "VALUES(?, ?, ?, ?, ?)");
  q.bind(1, id);
  q.bind(2, model.kind);
  q.bind(3, model.version);
  q.bind(4, model.params);
  q.bindBlob(5, model.blob.data(), model.blob.size());
  if (q.step() != SQLITE_DONE) return sqlError(db, "storing model '" + model.kind + "'");
  return Status::ok();
}

}  // namespace

Result<std::unique_ptr<EnrollmentStore>> EnrollmentStore::open(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool existed = fs::exists(path, ec);
  if (existed) {
    // SQLite's own header check, before SQLite touches the file: a file of
    // something else must never be turned into a database.
    std::ifstream in(path, std::ios::binary);
    char header[16] = {};
    in.read(header, sizeof(header));
    const bool empty = in.gcount() == 0;
    if (!empty && (in.gcount() < 16 || std::memcmp(header, "SQLite format 3", 16) != 0)) {
      return invalidArgument("enrollment store '" + path +
                             "' is not an SQLite file; refusing to open it");
    }
  } else {
    // Created 0600 before SQLite opens it: biometric data is private.
    const int fd = ::open(path.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600);
    if (fd < 0) {
      return invalidArgument("enrollment store '" + path +
                             "' cannot be created: " + std::strerror(errno));
    }
    ::close(fd);
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    std::string message = db != nullptr ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return invalidArgument("enrollment store '" + path + "': " + message);
  }
  std::unique_ptr<EnrollmentStore> store(new EnrollmentStore(db, path));
  if (Status s = store->migrate(); !s.isOk()) return s;
  return store;
}

EnrollmentStore::~EnrollmentStore() { sqlite3_close(db_); }

int EnrollmentStore::schemaVersion() const {
  auto v = pragmaInt(db_, "PRAGMA user_version");
  return v.isOk() ? static_cast<int>(v.value()) : -1;
}

Status EnrollmentStore::migrate() {
  auto app = pragmaInt(db_, "PRAGMA application_id");
  if (!app.isOk()) {
    return invalidArgument("enrollment store '" + path_ +
                           "' is corrupt or not a database: " + app.status().message());
  }
  auto version = pragmaInt(db_, "PRAGMA user_version");
  if (!version.isOk()) return version.status();
  auto tables = pragmaInt(db_, "SELECT count(*) FROM sqlite_master");
  if (!tables.isOk()) return tables.status();
  const bool fresh = app.value() == 0 && version.value() == 0 && tables.value() == 0;
  if (!fresh && app.value() != kEnrollmentApplicationId) {
    return invalidArgument("enrollment store '" + path_ +
                           "' is an SQLite file of another application; refusing to change it");
  }
  if (version.value() > kEnrollmentSchemaVersion) {
    return invalidArgument("enrollment store '" + path_ + "' has schema version " +
                           std::to_string(version.value()) + "; this build reads up to " +
                           std::to_string(kEnrollmentSchemaVersion));
  }
  if (Status s = exec(db_, "PRAGMA journal_mode=WAL"); !s.isOk()) return s;
  if (Status s = exec(db_, "PRAGMA foreign_keys=ON"); !s.isOk()) return s;
  if (Status s = exec(db_, "PRAGMA secure_delete=ON"); !s.isOk()) return s;
  // Migrations, one step per version; version 0 is the empty file.
  if (version.value() < 1) {
    Status s = transaction(db_, [&] {
      return exec(db_,
                  "CREATE TABLE users(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, "
                  "  created_ns INTEGER NOT NULL, consent INTEGER NOT NULL);"
                  "CREATE TABLE face_samples(user_id INTEGER NOT NULL REFERENCES users(id) "
                  "  ON DELETE CASCADE, seq INTEGER NOT NULL, width INTEGER NOT NULL, "
                  "  height INTEGER NOT NULL, pixels BLOB NOT NULL, PRIMARY KEY(user_id, seq));"
                  "CREATE TABLE skeleton_samples(user_id INTEGER NOT NULL REFERENCES users(id) "
                  "  ON DELETE CASCADE, seq INTEGER NOT NULL, body_id INTEGER NOT NULL, "
                  "  joints BLOB NOT NULL, PRIMARY KEY(user_id, seq));"
                  "CREATE TABLE dress_templates(user_id INTEGER PRIMARY KEY REFERENCES users(id) "
                  "  ON DELETE CASCADE, valid_mask INTEGER NOT NULL, features BLOB NOT NULL);"
                  "CREATE TABLE models(user_id INTEGER NOT NULL REFERENCES users(id) "
                  "  ON DELETE CASCADE, kind TEXT NOT NULL, version INTEGER NOT NULL, "
                  "  params TEXT NOT NULL, blob BLOB, PRIMARY KEY(user_id, kind));"
                  "PRAGMA application_id=1096044100;"
                  "PRAGMA user_version=1;");
    });
    if (!s.isOk()) return s;
  }
  return Status::ok();
}

Status EnrollmentStore::addUser(const EnrollmentSamples& samples) {
  if (samples.name.empty()) return invalidArgument("enrollment store: a user needs a name");
  if (userId(db_, samples.name).isOk()) {
    return invalidArgument("enrollment store: user '" + samples.name +
                           "' already exists; delete it first");
  }
  return transaction(db_, [&] { return insertSamples(db_, samples); });
}

Status EnrollmentStore::putModel(const std::string& name, const ModelRecord& model) {
  auto id = userId(db_, name);
  if (!id.isOk()) return id.status();
  return transaction(db_, [&] { return insertModel(db_, id.value(), model); });
}

Result<std::vector<EnrolledUserInfo>> EnrollmentStore::listUsers() const {
  Statement q(db_,
              "SELECT name, created_ns, consent, "
              "(SELECT count(*) FROM face_samples f WHERE f.user_id = u.id), "
              "(SELECT count(*) FROM skeleton_samples s WHERE s.user_id = u.id), "
              "(SELECT count(*) FROM dress_templates d WHERE d.user_id = u.id), id "
              "FROM users u ORDER BY id");
  if (!q.ok()) return sqlError(db_, "listing users");
  std::vector<EnrolledUserInfo> out;
  int rc = SQLITE_ROW;
  while ((rc = q.step()) == SQLITE_ROW) {
    out.push_back({q.text(0), q.integer(1), q.integer(2) != 0, static_cast<int>(q.integer(3)),
                   static_cast<int>(q.integer(4)), q.integer(5) > 0, q.integer(6)});
  }
  if (rc != SQLITE_DONE) return sqlError(db_, "listing users");
  return out;
}

Result<EnrollmentSamples> EnrollmentStore::loadUser(const std::string& name) const {
  EnrollmentSamples out;
  std::int64_t id = 0;
  {
    Statement q(db_, "SELECT id, created_ns, consent FROM users WHERE name = ?");
    q.bind(1, name);
    if (q.step() != SQLITE_ROW) return notFound("enrollment store: no user '" + name + "'");
    id = q.integer(0);
    out.name = name;
    out.created_ns = q.integer(1);
    out.consent = q.integer(2) != 0;
  }
  {
    Statement q(db_,
                "SELECT width, height, pixels FROM face_samples WHERE user_id = ? ORDER BY seq");
    q.bind(1, id);
    while (q.step() == SQLITE_ROW) {
      const int w = static_cast<int>(q.integer(0));
      const int h = static_cast<int>(q.integer(1));
      const std::string pixels = q.blob(2);
      if (w <= 0 || h <= 0 || pixels.size() != static_cast<std::size_t>(w) * h) {
        return dataLoss("enrollment store '" + path_ + "': a face sample of '" + name +
                        "' is corrupt");
      }
      cv::Mat face(h, w, CV_8UC1);
      std::memcpy(face.data, pixels.data(), pixels.size());
      out.faces.push_back(face);
    }
  }
  {
    Statement q(db_, "SELECT body_id, joints FROM skeleton_samples WHERE user_id = ? ORDER BY seq");
    q.bind(1, id);
    while (q.step() == SQLITE_ROW) {
      msg::Skeleton s;
      s.body_id = static_cast<std::uint32_t>(q.integer(0));
      if (!skeletonFromBlob(q.blob(1), &s)) {
        return dataLoss("enrollment store '" + path_ + "': a skeleton sample of '" + name +
                        "' is corrupt");
      }
      out.skeletons.push_back(s);
    }
  }
  {
    Statement q(db_, "SELECT valid_mask, features FROM dress_templates WHERE user_id = ?");
    q.bind(1, id);
    if (q.step() == SQLITE_ROW) {
      const std::string features = q.blob(1);
      if (features.size() != sizeof(float) * kDressFeatureCount) {
        return dataLoss("enrollment store '" + path_ + "': the dress template of '" + name +
                        "' is corrupt");
      }
      out.dress.valid = std::bitset<msg::kJointCount>(static_cast<unsigned long>(q.integer(0)));
      std::memcpy(out.dress.features.data(), features.data(), features.size());
    }
  }
  return out;
}

Result<std::vector<ModelRecord>> EnrollmentStore::loadModels(const std::string& name) const {
  auto id = userId(db_, name);
  if (!id.isOk()) return id.status();
  Statement q(db_,
              "SELECT kind, version, params, blob FROM models WHERE user_id = ? ORDER BY kind");
  q.bind(1, id.value());
  std::vector<ModelRecord> out;
  while (q.step() == SQLITE_ROW) {
    out.push_back({q.text(0), static_cast<int>(q.integer(1)), q.text(2), q.blob(3)});
  }
  return out;
}

Status EnrollmentStore::deleteUser(const std::string& name) {
  auto id = userId(db_, name);
  if (!id.isOk()) return id.status();
  Status s = transaction(db_, [&] {
    Statement q(db_, "DELETE FROM users WHERE id = ?");
    q.bind(1, id.value());
    return q.step() == SQLITE_DONE ? Status::ok() : sqlError(db_, "deleting '" + name + "'");
  });
  if (!s.isOk()) return s;
  // Compact: free pages would still hold the deleted samples' bytes.
  if (Status c = exec(db_, "PRAGMA wal_checkpoint(TRUNCATE)"); !c.isOk()) return c;
  if (Status c = exec(db_, "VACUUM"); !c.isOk()) return c;
  return exec(db_, "PRAGMA wal_checkpoint(TRUNCATE)");
}

Status EnrollmentStore::exportUser(const std::string& name, const std::string& path) const {
  if (std::filesystem::exists(path)) {
    return invalidArgument("export target '" + path + "' exists; refusing to overwrite it");
  }
  auto samples = loadUser(name);
  if (!samples.isOk()) return samples.status();
  auto models = loadModels(name);
  if (!models.isOk()) return models.status();
  auto target = open(path);
  if (!target.isOk()) return target.status();
  if (Status s = target.value()->addUser(samples.value()); !s.isOk()) return s;
  for (const auto& model : models.value()) {
    if (Status s = target.value()->putModel(name, model); !s.isOk()) return s;
  }
  return Status::ok();
}

Result<std::vector<std::string>> EnrollmentStore::importFrom(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    return notFound("import source '" + path + "' does not exist");
  }
  auto source = open(path);
  if (!source.isOk()) return source.status();
  auto users = source.value()->listUsers();
  if (!users.isOk()) return users.status();
  std::vector<EnrollmentSamples> all;
  std::vector<std::vector<ModelRecord>> all_models;
  for (const auto& user : users.value()) {
    if (userId(db_, user.name).isOk()) {
      return invalidArgument("import: user '" + user.name + "' already exists in '" + path_ +
                             "'; nothing was imported");
    }
    auto samples = source.value()->loadUser(user.name);
    if (!samples.isOk()) return samples.status();
    auto models = source.value()->loadModels(user.name);
    if (!models.isOk()) return models.status();
    all.push_back(std::move(samples.value()));
    all_models.push_back(std::move(models.value()));
  }
  std::vector<std::string> names;
  Status s = transaction(db_, [&] {
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (Status e = insertSamples(db_, all[i]); !e.isOk()) return e;
      auto uid = userId(db_, all[i].name);
      if (!uid.isOk()) return uid.status();
      for (const auto& model : all_models[i]) {
        if (Status e = insertModel(db_, uid.value(), model); !e.isOk()) return e;
      }
      names.push_back(all[i].name);
    }
    return Status::ok();
  });
  if (!s.isOk()) return s;
  return names;
}

}  // namespace attendant::recognition
