#include "backend/apps/users/users_cli.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "backend/apps/cli_exit.h"
#include "backend/core/config/config_sources.h"
#include "backend/core/logging.h"
#include "backend/recognition/enrollment/enrollment_session.h"
#include "backend/recognition/enrollment/stored_user_model.h"
#include "backend/sim/enrollment_capture.h"
#include "backend/sim/scenario_loader.h"

namespace attendant {
namespace {

using apps::kExitInternal;
using apps::kExitOk;
using apps::kExitUsage;

using recognition::EnrolledUserInfo;
using recognition::EnrollmentReport;
using recognition::EnrollmentStore;

constexpr char kProgram[] = "attendant-users";

int fail(const Status& status) { return apps::reportFailure(kProgram, status); }

std::string utcTime(std::int64_t ns) {
  const std::time_t seconds = static_cast<std::time_t>(ns / 1000000000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::int64_t wallClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// What every command works on.
struct Context {
  Config config;
  std::string store_path;
  std::uint64_t seed = 1;
  std::unique_ptr<recognition::FaceDetector> detector;

  // Commands that only read or change an existing store must not create
  // one from a mistyped path.
  Result<std::unique_ptr<EnrollmentStore>> openStore(bool create) const {
    if (!create && !std::filesystem::exists(store_path)) {
      return notFound("enrollment store '" + store_path + "' does not exist");
    }
    return EnrollmentStore::open(store_path);
  }

  // Training needs the face detector (it crops the background faces).
  Result<recognition::UserModelTraining> training() {
    if (!detector) {
      auto created =
          recognition::FaceDetector::create(recognition::FaceDetectorOptions::fromConfig(config));
      if (!created.isOk()) return created.status();
      detector = std::move(created.value());
    }
    return recognition::UserModelTraining::fromConfig(config, *detector);
  }

  recognition::UserModelTraining trainingWithoutBackground() const {
    recognition::UserModelTraining t;
    t.options = recognition::UserModelOptions::fromConfig(config);
    t.face_background = config.getString("enrollment.face_background");
    t.body_background = config.getString("enrollment.body_background");
    return t;
  }
};

// ID is the number `list` shows; a name is accepted too.
Result<EnrolledUserInfo> findUser(const EnrollmentStore& store, const std::string& id) {
  auto users = store.listUsers();
  if (!users.isOk()) return users.status();
  const bool numeric =
      !id.empty() && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
  for (const EnrolledUserInfo& u : users.value()) {
    if (numeric && std::to_string(u.id) == id) return u;
  }
  for (const EnrolledUserInfo& u : users.value()) {
    if (u.name == id) return u;
  }
  std::string known;
  for (const EnrolledUserInfo& u : users.value()) {
    known += (known.empty() ? "" : ", ") + std::to_string(u.id) + " " + u.name;
  }
  return notFound("no user '" + id + "' in '" + store.path() +
                  "' (users: " + (known.empty() ? "none" : known) + ")");
}

std::string rates(const recognition::ModalityValidation& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "FAR %.3f FRR %.3f (%d genuine, %d impostor)", v.far, v.frr,
                v.genuine, v.impostor);
  return text;
}

void printReport(const EnrollmentReport& r) {
  std::cout << "  samples:    " << r.face_samples << " faces, " << r.skeleton_samples
            << " skeletons, " << r.dress_joints << " dress joints\n"
            << "  validation: face " << rates(r.face) << "\n"
            << "              upper body " << rates(r.body) << "\n";
}

// "current", "stale (why)" or "none", without training anything.
std::string modelState(const EnrollmentStore& store, const std::string& name,
                       const recognition::UserModelTraining& training,
                       const recognition::ModelRecord** found,
                       std::vector<recognition::ModelRecord>* records) {
  auto models = store.loadModels(name);
  auto samples = store.loadUser(name);
  if (!models.isOk() || !samples.isOk()) return "unreadable";
  *records = std::move(models.value());
  for (const auto& record : *records) {
    if (record.kind != recognition::kUserModelKind) continue;
    *found = &record;
    if (record.version != recognition::kUserModelFormatVersion) {
      return "stale (format version " + std::to_string(record.version) + ")";
    }
    if (record.params != recognition::userModelParams(training, samples.value())) {
      return "stale (samples or training parameters changed)";
    }
    return "current";
  }
  return "none";
}

int runList(Context& ctx) {
  auto store = ctx.openStore(false);
  if (!store.isOk()) return fail(store.status());
  auto users = store.value()->listUsers();
  if (!users.isOk()) return fail(users.status());
  const auto training = ctx.trainingWithoutBackground();
  std::printf("%-4s %-16s %-20s %-7s %5s %9s %5s  %s\n", "ID", "NAME", "CREATED", "CONSENT",
              "FACES", "SKELETONS", "DRESS", "MODEL");
  for (const EnrolledUserInfo& u : users.value()) {
    const recognition::ModelRecord* record = nullptr;
    std::vector<recognition::ModelRecord> records;
    const std::string state = modelState(*store.value(), u.name, training, &record, &records);
    std::printf("%-4lld %-16s %-20s %-7s %5d %9d %5s  %s\n", static_cast<long long>(u.id),
                u.name.c_str(), utcTime(u.created_ns).c_str(), u.consent ? "yes" : "no",
                u.face_samples, u.skeleton_samples, u.has_dress ? "yes" : "no", state.c_str());
  }
  std::fflush(stdout);
  return kExitOk;
}

int runShow(Context& ctx, const std::string& id) {
  auto store = ctx.openStore(false);
  if (!store.isOk()) return fail(store.status());
  auto user = findUser(*store.value(), id);
  if (!user.isOk()) return fail(user.status());
  const EnrolledUserInfo& u = user.value();
  const auto training = ctx.trainingWithoutBackground();
  std::cout << "id:         " << u.id << "\n"
            << "name:       " << u.name << "\n"
            << "created:    " << utcTime(u.created_ns) << "\n"
            << "consent:    " << (u.consent ? "yes" : "no") << "\n"
            << "samples:    " << u.face_samples << " faces, " << u.skeleton_samples
            << " skeletons, dress template " << (u.has_dress ? "yes" : "no") << "\n";
  const recognition::ModelRecord* record = nullptr;
  std::vector<recognition::ModelRecord> records;
  const std::string state = modelState(*store.value(), u.name, training, &record, &records);
  std::cout << "model:      " << state;
  if (record == nullptr) {
    std::cout << " (`" << kProgram << " retrain " << u.id << "` trains one)\n";
    return kExitOk;
  }
  std::cout << ", format " << record->version << ", " << record->blob.size() << " bytes\n";
  if (state != "current") return kExitOk;
  // Decoding is what a backend start does with it: time it.
  auto samples = store.value()->loadUser(u.name);
  if (!samples.isOk()) return fail(samples.status());
  const auto started = std::chrono::steady_clock::now();
  EnrollmentReport report;
  auto model =
      recognition::UserModel::deserialize(record->blob, samples.value(), training.options, &report);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  if (!model.isOk()) {
    std::cout << "  unusable: " << model.status().message() << " (`" << kProgram << " retrain "
              << u.id << "` replaces it)\n";
    return kExitOk;
  }
  char timing[128];
  std::snprintf(timing, sizeof(timing), "  decodes in %.1f ms (training took %.0f ms)\n", ms,
                report.train_ms);
  std::cout << timing;
  printReport(report);
  return kExitOk;
}

int runEnroll(Context& ctx, const std::string& scenario_path, const std::string& person,
              std::string name, std::optional<std::uint64_t> seed_override,
              std::optional<int> frames_override) {
  auto scenario = sim::loadScenarioFile(scenario_path);
  if (!scenario.isOk()) return fail(scenario.status());
  bool found = false;
  std::string people;
  for (auto& p : scenario.value().people) {
    p.enroll = p.name == person;
    found = found || p.enroll;
    people += (people.empty() ? "" : ", ") + p.name;
  }
  if (!found) {
    return fail(invalidArgument("--person: scenario '" + scenario_path + "' has no person '" +
                                person + "' (people: " + people + ")"));
  }
  if (name.empty()) name = person;
  auto store = ctx.openStore(true);
  if (!store.isOk()) return fail(store.status());
  if (findUser(*store.value(), name).isOk()) {
    return fail(invalidArgument("user '" + name + "' is already in '" + ctx.store_path +
                                "'; remove it first or choose another --name"));
  }
  auto training = ctx.training();
  if (!training.isOk()) return fail(training.status());
  // The backend's simulated enrollment: the scenario's seed, the configured
  // number of frames, the same procedure and quality checks.
  const std::uint64_t seed = seed_override.value_or(scenario.value().seed);
  const int frames =
      frames_override.value_or(static_cast<int>(ctx.config.getInt("enrollment.capture_frames")));
  auto capture = sim::captureEnrollment(scenario.value(), frames, seed);
  if (!capture.isOk()) return fail(capture.status());
  recognition::ObservationExtractor extractor(*ctx.detector, training.value().options.face,
                                              training.value().options.dress);
  recognition::EnrollmentSession session(name, extractor,
                                         recognition::EnrollmentQuality::fromConfig(ctx.config));
  for (const auto& frame : capture.value().frames) session.addFrame(frame.color, frame.skeletons);
  // A simulated person has agreed to storage, as in the backend's own
  // enrollment at start.
  const recognition::EnrollmentSamples samples = session.finish(wallClockNs(), true);
  // Trained before anything is stored, so a failed training leaves the
  // store as it was.
  Rng rng = Rng(seed).fork("user_model");
  auto trained = recognition::trainUserModel(samples, training.value(), rng);
  if (!trained.isOk()) {
    return fail(
        Status(trained.status().code(), "enrolling '" + name + "': " + trained.status().message()));
  }
  trained.value().report.frames_seen = session.framesSeen();
  trained.value().report.frames_rejected = session.framesRejected();
  if (Status s = store.value()->addUser(samples); !s.isOk()) return fail(s);
  const recognition::ModelRecord record{recognition::kUserModelKind,
                                        recognition::kUserModelFormatVersion,
                                        recognition::userModelParams(training.value(), samples),
                                        trained.value().model->serialize(trained.value().report)};
  if (Status s = store.value()->putModel(name, record); !s.isOk()) return fail(s);
  auto user = findUser(*store.value(), name);
  if (!user.isOk()) return fail(user.status());
  std::cout << "enrolled " << user.value().id << " " << name << " from " << session.framesSeen()
            << " frames (" << session.framesRejected() << " rejected) into " << ctx.store_path
            << "\n";
  printReport(trained.value().report);
  char timing[64];
  std::snprintf(timing, sizeof(timing), "  trained in %.0f ms\n", trained.value().elapsed_ms);
  std::cout << timing;
  return kExitOk;
}

int runRemove(Context& ctx, const std::string& id) {
  auto store = ctx.openStore(false);
  if (!store.isOk()) return fail(store.status());
  auto user = findUser(*store.value(), id);
  if (!user.isOk()) return fail(user.status());
  if (Status s = store.value()->deleteUser(user.value().name); !s.isOk()) return fail(s);
  std::cout << "removed " << user.value().id << " " << user.value().name
            << " and all of their biometric data from " << ctx.store_path << "\n";
  return kExitOk;
}

int runExport(Context& ctx, const std::string& id, const std::string& file) {
  auto store = ctx.openStore(false);
  if (!store.isOk()) return fail(store.status());
  auto user = findUser(*store.value(), id);
  if (!user.isOk()) return fail(user.status());
  if (Status s = store.value()->exportUser(user.value().name, file); !s.isOk()) return fail(s);
  std::cout << "exported " << user.value().id << " " << user.value().name << " to " << file << "\n";
  return kExitOk;
}

int runImport(Context& ctx, const std::string& file) {
  if (!std::filesystem::exists(file)) {
    return fail(notFound("import file '" + file + "' does not exist"));
  }
  if (std::filesystem::is_regular_file(file) && std::filesystem::file_size(file) == 0) {
    return fail(invalidArgument("import file '" + file + "' is empty, not an enrollment store"));
  }
  auto store = ctx.openStore(true);
  if (!store.isOk()) return fail(store.status());
  auto names = store.value()->importFrom(file);
  if (!names.isOk()) return fail(names.status());
  std::cout << "imported " << names.value().size() << " user(s) into " << ctx.store_path << ":";
  for (const auto& n : names.value()) std::cout << " " << n;
  std::cout << "\n";
  return kExitOk;
}

int runRetrain(Context& ctx, const std::optional<std::string>& id) {
  auto store = ctx.openStore(false);
  if (!store.isOk()) return fail(store.status());
  std::vector<EnrolledUserInfo> users;
  if (id) {
    auto user = findUser(*store.value(), *id);
    if (!user.isOk()) return fail(user.status());
    users.push_back(user.value());
  } else {
    auto all = store.value()->listUsers();
    if (!all.isOk()) return fail(all.status());
    users = all.value();
  }
  auto training = ctx.training();
  if (!training.isOk()) return fail(training.status());
  for (const EnrolledUserInfo& u : users) {
    Rng rng = Rng(ctx.seed).fork("user_model");
    auto result = recognition::loadUserModel(*store.value(), u.name, training.value(), rng, true);
    if (!result.isOk()) {
      return fail(Status(result.status().code(),
                         "retraining '" + u.name + "': " + result.status().message()));
    }
    if (!result.value().saved) {
      return fail(internalError("the retrained model of '" + u.name + "' could not be stored"));
    }
    char timing[64];
    std::snprintf(timing, sizeof(timing), " in %.0f ms", result.value().elapsed_ms);
    std::cout << "retrained " << u.id << " " << u.name << timing << "\n";
    printReport(result.value().report);
  }
  return kExitOk;
}

}  // namespace

int runUsersApp(int argc, char** argv) {
  CLI::App app{"attendant-users: the enrolled users of an enrollment store (SQLite)."};
  app.require_subcommand(1);
  std::string store_path;
  std::vector<std::string> config_files;
  std::vector<std::string> assignments;
  app.add_option("--store", store_path,
                 "Enrollment store file; default: enrollment.store_path of the config");
  app.add_option("--config", config_files,
                 "Config YAML overriding resources/config/default.yaml; may repeat");
  app.add_option("--set", assignments, "Config assignment key=value; may repeat");

  app.add_subcommand("list", "One line per user: id, name, samples, model state");

  std::string id;
  CLI::App* show = app.add_subcommand("show", "Details of one user, and the stored model");
  show->add_option("ID", id, "User id (as `list` shows) or name")->required();

  std::string scenario;
  std::string person;
  std::string name;
  std::optional<std::uint64_t> seed;
  std::optional<int> frames;
  CLI::App* enroll = app.add_subcommand(
      "enroll", "Enroll a scenario's person from a simulated enrollment session, and train");
  enroll->add_option("--scenario", scenario, "Scenario YAML file")->required();
  enroll->add_option("--person", person, "Name of the person in the scenario")->required();
  enroll->add_option("--name", name, "Name to store the user under; default: --person");
  enroll->add_option("--seed", seed, "Capture seed; default: the scenario's");
  enroll
      ->add_option("--frames", frames, "Capture frames (30 Hz); default: enrollment.capture_frames")
      ->check(CLI::Range(30, 3000));

  CLI::App* remove =
      app.add_subcommand("remove", "Delete a user and all of their data, then compact the file");
  remove->alias("delete");
  remove->add_option("ID", id, "User id or name")->required();

  std::string file;
  CLI::App* exporter =
      app.add_subcommand("export", "Write one user (samples and model) to a new store file");
  exporter->add_option("ID", id, "User id or name")->required();
  exporter->add_option("FILE", file, "New store file (refused if it exists)")->required();

  CLI::App* importer =
      app.add_subcommand("import", "Copy every user of another store file into this one");
  importer->add_option("FILE", file, "Store file written by export")->required();

  std::optional<std::string> retrain_id;
  std::uint64_t retrain_seed = 1;
  CLI::App* retrain =
      app.add_subcommand("retrain", "Train and store the model of one user, or of every user");
  retrain->add_option("ID", retrain_id, "User id or name; default: every user");
  retrain->add_option("--seed", retrain_seed, "Training seed")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << kProgram << ": " << e.what() << "\nRun with --help for the commands.\n";
    return kExitUsage;
  }
  try {
    // Warnings (a corrupt stored model) on stderr; info logs would mix
    // into the listing.
    setLogLevel("warn");
    auto config = configFromSources(config_files, assignments);
    if (!config.isOk()) return fail(config.status());
    Context ctx;
    ctx.config = std::move(config.value());
    ctx.seed = retrain_seed;
    ctx.store_path =
        store_path.empty() ? ctx.config.getString("enrollment.store_path") : store_path;
    if (ctx.store_path.empty()) {
      return fail(
          invalidArgument("no enrollment store: pass --store PATH or set enrollment.store_path"));
    }
    for (CLI::App* sub : app.get_subcommands()) {
      const std::string n = sub->get_name();
      if (n == "list") return runList(ctx);
      if (n == "show") return runShow(ctx, id);
      if (n == "enroll") return runEnroll(ctx, scenario, person, name, seed, frames);
      if (n == "remove") return runRemove(ctx, id);
      if (n == "export") return runExport(ctx, id, file);
      if (n == "import") return runImport(ctx, file);
      if (n == "retrain") return runRetrain(ctx, retrain_id);
    }
    return kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << kProgram << ": internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace attendant
