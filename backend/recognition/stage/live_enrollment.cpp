#include "backend/recognition/stage/live_enrollment.h"

#include <algorithm>
#include <cstdio>

#include "backend/core/logging.h"
#include "backend/recognition/enrollment/enrollment_store.h"

namespace attendant::recognition {
namespace {

using State = msg::EnrollmentStatus::State;

constexpr std::size_t kMaxNameLength = 64;

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// ENROLL_START's argument: "NAME", or "NAME|body=ID" to enroll the skeleton
// with that body id (picked in the console) rather than the person nearest
// the camera's axis.
struct StartArgument {
  std::string name;
  std::optional<std::uint32_t> body_id;
  std::optional<std::string> problem;
};

StartArgument parseStartArgument(const std::string& argument) {
  StartArgument out;
  static const std::string kBody = "|body=";
  const auto at = argument.rfind(kBody);
  out.name = trimmed(argument.substr(0, at));
  if (at == std::string::npos) return out;
  const std::string id = trimmed(argument.substr(at + kBody.size()));
  const bool digits =
      !id.empty() && id.size() <= 9 &&
      std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || std::stoul(id) == 0) {
    out.problem = "'" + id + "' is no body id: ENROLL_START takes NAME or NAME|body=ID (ID > 0)";
    return out;
  }
  out.body_id = static_cast<std::uint32_t>(std::stoul(id));
  return out;
}

// A name the store and every console can show: printable, one line, short.
std::optional<std::string> nameProblem(const std::string& name) {
  if (name.empty()) return "ENROLL_START needs the person's name as its argument";
  if (name.find('|') != std::string::npos) {
    return std::string("the name has a '|' (it separates the name from |body=ID)");
  }
  if (name.size() > kMaxNameLength) {
    return "the name is " + std::to_string(name.size()) + " bytes long; at most " +
           std::to_string(kMaxNameLength) + " are allowed";
  }
  if (std::any_of(name.begin(), name.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
    return std::string("the name has control characters");
  }
  return std::nullopt;
}

// The user `id` names: the store's numeric id, or else the name.
std::optional<EnrolledUserInfo> findUser(const std::vector<EnrolledUserInfo>& users,
                                         const std::string& id) {
  const bool numeric =
      !id.empty() && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
  for (const EnrolledUserInfo& u : users) {
    if (numeric && std::to_string(u.id) == id) return u;
  }
  for (const EnrolledUserInfo& u : users) {
    if (u.name == id) return u;
  }
  return std::nullopt;
}

// At most kMaxValidationScores of `scores`, evenly spread over them, so a
// long capture keeps the shape of its distribution in a bounded message.
std::vector<double> evenSubsample(const std::vector<double>& scores) {
  constexpr std::size_t kMax = msg::ValidationScores::kMaxValidationScores;
  if (scores.size() <= kMax) return scores;
  std::vector<double> out;
  out.reserve(kMax);
  for (std::size_t i = 0; i < kMax; ++i) out.push_back(scores[i * scores.size() / kMax]);
  return out;
}

msg::ValidationScores validationScores(const ModalityValidation& v) {
  msg::ValidationScores out;
  out.genuine = evenSubsample(v.genuine_scores);
  out.impostor = evenSubsample(v.impostor_scores);
  out.threshold = v.threshold;
  out.accept_below = v.accept_below;
  return out;
}

}  // namespace

LiveEnrollmentOptions LiveEnrollmentOptions::fromConfig(const Config& config) {
  LiveEnrollmentOptions o;
  o.capture_frames = static_cast<int>(config.getInt("enrollment.capture_frames"));
  o.store_path = config.getString("enrollment.store_path");
  o.swap_delay = config.getDouble("enrollment.model_swap_delay");
  o.quality = EnrollmentQuality::fromConfig(config);
  return o;
}

std::string describeEnrollment(const EnrollmentReport& r) {
  char text[400];
  std::snprintf(text, sizeof(text),
                "enrolled '%s': %d face, %d skeleton samples, %d dress joints from %d frames "
                "(%d rejected); validation face FAR %.3f FRR %.3f (%d/%d), upper body FAR %.3f "
                "FRR %.3f (%d/%d)",
                r.name.c_str(), r.face_samples, r.skeleton_samples, r.dress_joints, r.frames_seen,
                r.frames_rejected, r.face.far, r.face.frr, r.face.genuine, r.face.impostor,
                r.body.far, r.body.frr, r.body.genuine, r.body.impostor);
  return text;
}

LiveEnrollment::LiveEnrollment(Bus& bus, LiveEnrollmentOptions options, Rng rng)
    : bus_(bus), options_(std::move(options)), rng_(rng) {}

// The members' destructors wait for the training workers still running.
LiveEnrollment::~LiveEnrollment() = default;

void LiveEnrollment::setTools(const ObservationExtractor* extractor,
                              const UserModelTraining* training) {
  extractor_ = extractor;
  training_ = training;
}

void LiveEnrollment::reply(const msg::Command& command, bool accepted, const std::string& reason) {
  bus_.publish(topics::kCommandReply, msg::CommandReply{command.id, accepted, reason,
                                                        msg::enrollmentStateName(status_.state)});
}

void LiveEnrollment::publishStatus(Stamp stamp) {
  msg::EnrollmentStatus status = status_;
  status.header.stamp = stamp;
  bus_.publish(topics::kEnrollmentStatus, std::move(status));
}

void LiveEnrollment::publishEvent(Stamp stamp, const std::string& detail) {
  msg::Event event;
  event.header.stamp = stamp;
  event.kind = "enrollment";
  event.detail = detail;
  event.source = "recognition";
  bus_.publish(topics::kEvents, std::move(event));
}

Result<std::unique_ptr<EnrollmentStore>> LiveEnrollment::openStore() const {
  if (options_.store_path.empty()) {
    return failedPrecondition("no enrollment store is configured (enrollment.store_path)");
  }
  return EnrollmentStore::open(options_.store_path);
}

std::optional<std::string> LiveEnrollment::handle(Stamp now, const msg::Command& command) {
  switch (command.kind) {
    case ::attendant::Command_Kind_ENROLL_START:
      start(now, command);
      return std::nullopt;
    case ::attendant::Command_Kind_ENROLL_CANCEL:
      cancel(now, command);
      return std::nullopt;
    case ::attendant::Command_Kind_ENROLL_DELETE:
      return remove(now, command);
    default:
      return std::nullopt;
  }
}

void LiveEnrollment::start(Stamp now, const msg::Command& command) {
  const StartArgument argument = parseStartArgument(command.argument);
  if (argument.problem) return reply(command, false, *argument.problem);
  const std::string& name = argument.name;
  if (auto problem = nameProblem(name)) return reply(command, false, *problem);
  if (session_) {
    return reply(command, false,
                 "already enrolling '" + status_.person + "' (" +
                     std::to_string(status_.frames_seen) + "/" +
                     std::to_string(status_.frames_target) + " frames); ENROLL_CANCEL it first");
  }
  if (pending_) {
    return reply(command, false,
                 "the model of '" + status_.person +
                     "' is still training; wait for DONE or ENROLL_CANCEL it first");
  }
  if (extractor_ == nullptr || training_ == nullptr) {
    return reply(command, false, "enrollment is unavailable: no face detector");
  }
  if (!options_.store_path.empty()) {
    // Refused now rather than after the capture: a taken name or an
    // unreadable store would only fail at the end.
    auto store = openStore();
    if (!store.isOk()) return reply(command, false, store.status().message());
    auto users = store.value()->listUsers();
    if (!users.isOk()) return reply(command, false, users.status().message());
    for (const EnrolledUserInfo& u : users.value()) {
      if (u.name == name) {
        return reply(command, false,
                     "user '" + name + "' is already enrolled (id " + std::to_string(u.id) +
                         "); ENROLL_DELETE it first or choose another name");
      }
    }
  }
  session_ =
      std::make_unique<EnrollmentSession>(name, *extractor_, options_.quality, argument.body_id);
  session_->lockPerson();
  status_ = msg::EnrollmentStatus{};
  status_.state = State::kCapturing;
  status_.command_id = command.id;
  status_.person = name;
  status_.frames_target = options_.capture_frames;
  status_.detail = "capturing " + std::to_string(options_.capture_frames) + " frames of '" + name +
                   "': stand in front of the camera, face it, then step back";
  const std::string who =
      argument.body_id ? " (body " + std::to_string(*argument.body_id) + ")" : "";
  reply(command, true,
        "enrolling '" + name + "'" + who + ": capturing " +
            std::to_string(options_.capture_frames) + " camera frames" +
            (options_.store_path.empty() ? " (not stored: no enrollment.store_path)"
                                         : " into '" + options_.store_path + "'"));
  publishStatus(now);
  publishEvent(now, status_.detail);
}

void LiveEnrollment::cancel(Stamp now, const msg::Command& command) {
  if (!session_ && !pending_) return reply(command, false, "no enrollment is in progress");
  const std::string detail =
      "enrollment of '" + status_.person + "' cancelled " +
      (pending_ ? std::string("while training")
                : "after " + std::to_string(status_.frames_seen) + " frames") +
      "; nothing was stored";
  session_.reset();
  if (pending_) {
    // The worker cannot be interrupted; its result is dropped when it ends.
    abandoned_.push_back(std::move(pending_->job));
    pending_.reset();
  }
  status_.state = State::kIdle;
  status_.command_id = command.id;
  status_.detail = detail;
  reply(command, true, detail);
  publishStatus(now);
  publishEvent(now, detail);
}

std::optional<std::string> LiveEnrollment::remove(Stamp now, const msg::Command& command) {
  const std::string id = trimmed(command.argument);
  if (id.empty()) {
    reply(command, false, "ENROLL_DELETE needs the user's id (or name) as its argument");
    return std::nullopt;
  }
  auto store = openStore();
  if (!store.isOk()) {
    reply(command, false, "cannot delete user '" + id + "': " + store.status().message());
    return std::nullopt;
  }
  auto users = store.value()->listUsers();
  if (!users.isOk()) {
    reply(command, false, users.status().message());
    return std::nullopt;
  }
  const auto user = findUser(users.value(), id);
  if (!user) {
    reply(command, false,
          "no user '" + id + "' in '" + options_.store_path + "' (" +
              std::to_string(users.value().size()) + " enrolled)");
    return std::nullopt;
  }
  if (Status s = store.value()->deleteUser(user->name); !s.isOk()) {
    reply(command, false, s.message());
    return std::nullopt;
  }
  const std::string detail = "deleted user " + std::to_string(user->id) + " '" + user->name +
                             "' and all of their biometric data";
  reply(command, true, detail);
  publishEvent(now, detail);
  return user->name;
}

void LiveEnrollment::fail(Stamp stamp, const std::string& why) {
  status_.state = State::kFailed;
  status_.detail = "enrollment of '" + status_.person + "' failed: " + why;
  moduleLogger("recognition")->warn("{}", status_.detail);
  publishStatus(stamp);
  publishEvent(stamp, status_.detail);
}

void LiveEnrollment::addFrame(const msg::RawImage& color, const msg::Skeletons& skeletons) {
  if (!session_) return;
  const Stamp stamp = skeletons.header.stamp;
  session_->addFrame(color, skeletons);
  status_.frames_seen = session_->framesSeen();
  status_.frames_rejected = session_->framesRejected();
  status_.last_rejection = session_->lastRejection();
  status_.face_samples = session_->faceSamples();
  status_.skeleton_samples = session_->skeletonSamples();
  if (auto body = session_->personId()) status_.body_id = *body;
  if (status_.frames_seen < options_.capture_frames) {
    status_.detail = "capturing '" + status_.person + "': " + std::to_string(status_.frames_seen) +
                     "/" + std::to_string(status_.frames_target) + " frames";
    publishStatus(stamp);
    return;
  }
  finishCapture(stamp);
}

void LiveEnrollment::finishCapture(Stamp stamp) {
  const std::unique_ptr<EnrollmentSession> session = std::move(session_);
  status_.state = State::kTraining;
  status_.detail = "training the model of '" + status_.person + "' on " +
                   std::to_string(status_.face_samples) + " face and " +
                   std::to_string(status_.skeleton_samples) + " skeleton samples";
  publishStatus(stamp);
  // The capture's last stamp: the same scenario and seed give the same store rows.
  EnrollmentSamples samples = session->finish(stamp.ns(), true);
  auto pending = std::make_unique<PendingTraining>();
  // A stream of its own per training, named by its ordinal: the draws do
  // not depend on cancelled or failed trainings' consumption.
  ++trainings_;
  EnrollmentReport capture;
  capture.frames_seen = session->framesSeen();
  capture.frames_rejected = session->framesRejected();
  pending->job = std::make_unique<ModelTrainingJob>(
      std::move(samples), *training_, rng_.fork("training " + std::to_string(trainings_)), capture);
  pending->swap_at = stamp + Duration::seconds(std::max(0.0, options_.swap_delay));
  pending_ = std::move(pending);
}

void LiveEnrollment::reapAbandoned() {
  abandoned_.erase(
      std::remove_if(abandoned_.begin(), abandoned_.end(),
                     [](const std::unique_ptr<ModelTrainingJob>& job) { return job->finished(); }),
      abandoned_.end());
}

std::optional<LiveEnrollment::Trained> LiveEnrollment::poll(Stamp now) {
  reapAbandoned();
  if (!pending_ || now < pending_->swap_at) return std::nullopt;
  PendingTraining pending = std::move(*pending_);
  pending_.reset();
  return commit(now, std::move(pending));
}

std::optional<LiveEnrollment::Trained> LiveEnrollment::commit(Stamp now, PendingTraining pending) {
  ModelTrainingJob::Outcome outcome = pending.job->wait();
  if (!outcome.trained.isOk()) {
    fail(now, outcome.trained.status().message());
    return std::nullopt;
  }
  const EnrollmentSamples& samples = pending.job->samples();
  StoredUserModel& trained = outcome.trained.value();
  Trained out;
  out.report = trained.report;  // with the capture's frame counts
  out.model = std::move(trained.model);
  status_.user_id = 0;
  if (!options_.store_path.empty()) {
    // Samples and model in the store before the model is used: a user the
    // store does not hold would be lost on restart.
    auto store = openStore();
    if (!store.isOk()) {
      fail(now, store.status().message());
      return std::nullopt;
    }
    if (Status s = store.value()->addUser(samples); !s.isOk()) {
      fail(now, s.message());
      return std::nullopt;
    }
    const ModelRecord record{kUserModelKind, kUserModelFormatVersion,
                             userModelParams(*training_, samples), std::move(outcome.blob)};
    if (Status s = store.value()->putModel(samples.name, record); !s.isOk()) {
      // Samples without a model are retrained on the next load; keep the
      // store consistent with what this reports all the same.
      (void)store.value()->deleteUser(samples.name);
      fail(now, s.message());
      return std::nullopt;
    }
    if (auto users = store.value()->listUsers(); users.isOk()) {
      if (auto user = findUser(users.value(), samples.name)) status_.user_id = user->id;
    }
  }
  status_.state = State::kDone;
  status_.face_far = out.report.face.far;
  status_.face_frr = out.report.face.frr;
  status_.body_far = out.report.body.far;
  status_.body_frr = out.report.body.frr;
  status_.face_scores = validationScores(out.report.face);
  status_.body_scores = validationScores(out.report.body);
  status_.detail = describeEnrollment(out.report) +
                   (status_.user_id != 0 ? "; stored as user " + std::to_string(status_.user_id)
                                         : "; not stored");
  moduleLogger("recognition")
      ->info("{}; trained in {:.0f} ms on the training worker", status_.detail, trained.elapsed_ms);
  publishStatus(now);
  publishEvent(now, status_.detail);
  return out;
}

}  // namespace attendant::recognition
