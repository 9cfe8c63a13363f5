#include "backend/recognition/stage/recognition_stage.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "backend/core/logging.h"
#include "backend/recognition/enrollment/enrollment_store.h"
#include "backend/recognition/enrollment/stored_user_model.h"

namespace attendant::recognition {
namespace {

double medianScore(const std::deque<std::pair<Stamp, double>>& scores) {
  std::vector<double> values;
  values.reserve(scores.size());
  for (const auto& [stamp, score] : scores) values.push_back(score);
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(mid), values.end());
  if (values.size() % 2 == 1) return values[mid];
  return 0.5 *
         (values[mid] + *std::max_element(values.begin(), values.begin() + static_cast<long>(mid)));
}

}  // namespace

RecognitionStageOptions RecognitionStageOptions::fromConfig(const Config& config) {
  RecognitionStageOptions options;
  options.face_rate = config.getDouble("following.recognition.face_rate");
  options.face_hold = config.getDouble("following.recognition.face_hold");
  options.body_memory = config.getDouble("following.recognition.body_memory");
  options.forget_after = config.getDouble("following.recognition.forget_after");
  options.body_window = static_cast<int>(config.getInt("recognition.body.window"));
  options.body_min_usable = std::max(
      1, static_cast<int>(std::ceil(config.getDouble("recognition.body.min_usable_fraction") *
                                    options.body_window)));
  return options;
}

RecognitionStage::RecognitionStage(std::vector<EnrollmentFrame> enrollment,
                                   std::string enrollment_name)
    : enrollment_(std::move(enrollment)), enrollment_name_(std::move(enrollment_name)) {}

RecognitionStage::~RecognitionStage() = default;

void RecognitionStage::applyConfig(const Config& config) {
  options_ = RecognitionStageOptions::fromConfig(config);
  if (live_enrollment_) live_enrollment_->setOptions(LiveEnrollmentOptions::fromConfig(config));
}

Status RecognitionStage::connect(StageContext& context) {
  bus_ = &context.bus();
  options_ = RecognitionStageOptions::fromConfig(context.config());
  color_ = context.input(topics::kCameraColor, 4);
  skeletons_ = context.input(topics::kSkeletons, 8);
  people_ = context.input(topics::kPeople, 4);
  // Commands must never be lost: a deep mailbox, drained every update.
  commands_ = context.input(topics::kCommand, 256);
  live_enrollment_ =
      std::make_unique<LiveEnrollment>(*bus_, LiveEnrollmentOptions::fromConfig(context.config()),
                                       context.rng().fork("live_enrollment"));
  auto fusion = FuzzyFusion::load(FuzzyFusionOptions::fromConfig(context.config()));
  if (!fusion.isOk()) return fusion.status();
  fusion_ = std::move(fusion.value());
  Status status = buildModel(context);
  // The frames are only needed once.
  enrollment_.clear();
  enrollment_.shrink_to_fit();
  return status;
}

Status RecognitionStage::buildModel(StageContext& context) {
  const Config& config = context.config();
  auto detector = FaceDetector::create(FaceDetectorOptions::fromConfig(config));
  if (!detector.isOk()) {
    pending_events_.push_back("no face detector: " + detector.status().message());
    return Status::ok();
  }
  detector_ = std::move(detector.value());
  const UserModelOptions model_options = UserModelOptions::fromConfig(config);
  extractor_ =
      std::make_unique<ObservationExtractor>(*detector_, model_options.face, model_options.dress);
  training_ = UserModelTraining::fromConfig(config, *detector_);
  live_enrollment_->setTools(extractor_.get(), &*training_);

  // Malformed subject lists are configuration errors, even when a stored
  // model makes the background unnecessary.
  for (const char* key : {"enrollment.face_background", "enrollment.body_background"}) {
    auto subjects = parseSubjectList(config.getString(key), key);
    if (!subjects.isOk()) return subjects.status();
  }
  const UserModelTraining& training = *training_;
  Rng rng = context.rng().fork("user_model");
  const std::string& store_path = config.getString("enrollment.store_path");
  Result<StoredUserModel> built = notFound("no enrolled user");
  std::string user;
  if (!store_path.empty()) {
    // A configured store that cannot be read is an error, not a silent
    // fallback to nobody.
    auto store = EnrollmentStore::open(store_path);
    if (!store.isOk()) return store.status();
    auto users = store.value()->listUsers();
    if (!users.isOk()) return users.status();
    user = config.getString("enrollment.user");
    if (user.empty() && users.value().empty()) {
      pending_events_.push_back("the enrollment store '" + store_path +
                                "' holds no users: enroll one with ENROLL_START");
      return Status::ok();
    }
    if (user.empty()) {
      if (users.value().size() != 1) {
        return invalidArgument("enrollment.user: the store '" + store_path + "' holds " +
                               std::to_string(users.value().size()) +
                               " users; name the one to follow");
      }
      user = users.value().front().name;
    } else if (std::none_of(users.value().begin(), users.value().end(),
                            [&](const EnrolledUserInfo& u) { return u.name == user; })) {
      return notFound("enrollment.user: the store '" + store_path + "' has no user '" + user + "'");
    }
    // The stored model when it is current, else trained and stored.
    built = loadUserModel(*store.value(), user, training, rng);
  } else if (!enrollment_.empty()) {
    EnrollmentSession session(enrollment_name_, *extractor_, EnrollmentQuality::fromConfig(config));
    for (const auto& frame : enrollment_) session.addFrame(frame.color, frame.skeletons);
    const EnrollmentSamples samples = session.finish(0, true);
    user = samples.name;
    built = trainUserModel(samples, training, rng);
    if (built.isOk()) {
      built.value().report.frames_seen = session.framesSeen();
      built.value().report.frames_rejected = session.framesRejected();
    }
  } else {
    pending_events_.push_back("no enrolled user: recognition gives no scores");
    return Status::ok();
  }
  if (!built.isOk()) {
    pending_events_.push_back(
        built.status().code() == StatusCode::kNotFound
            ? "no background data for training the user model (" + built.status().message() + ")"
            : "enrollment of '" + user + "' failed: " + built.status().message());
    return Status::ok();
  }
  model_ = std::move(built.value().model);
  report_ = built.value().report;
  pending_events_.push_back(describeEnrollment(report_));
  if (built.value().retrained) {
    moduleLogger("recognition")
        ->info("{}; trained in {:.0f} ms{}", pending_events_.back(), built.value().elapsed_ms,
               built.value().reason.empty() ? "" : " (" + built.value().reason + ")");
  } else {
    moduleLogger("recognition")
        ->info("{}; stored model loaded in {:.1f} ms", pending_events_.back(),
               built.value().elapsed_ms);
  }
  return Status::ok();
}

void RecognitionStage::publishEvent(Stamp stamp, const std::string& kind,
                                    const std::string& detail) {
  msg::Event event;
  event.header.stamp = stamp;
  event.kind = kind;
  event.detail = detail;
  event.source = "recognition";
  bus_->publish(topics::kEvents, std::move(event));
}

void RecognitionStage::useModel(std::unique_ptr<UserModel> model, const EnrollmentReport& report) {
  model_ = std::move(model);
  report_ = report;
  // Scores held from the previous model mean nothing for this one.
  for (auto& [id, history] : bodies_) {
    history.face.reset();
    history.has_face_try = false;
    history.body_scores.clear();
  }
}

void RecognitionStage::update(Stamp now) {
  if (!events_published_) {
    for (const auto& detail : pending_events_) publishEvent(now, "recognition", detail);
    pending_events_.clear();
    events_published_ = true;
  }
  for (const auto& command : commands_->drain()) {
    if (!msg::isEnrollmentCommand(command->kind)) continue;
    const auto deleted = live_enrollment_->handle(now, *command);
    if (deleted && model_ && model_->name() == *deleted) {
      useModel(nullptr, EnrollmentReport{});
      publishEvent(now, "recognition",
                   "the user '" + *deleted + "' was deleted: recognition gives no scores");
    }
  }
  if (auto people = people_->takeLatest()) latest_people_ = people;
  for (auto& color : color_->drain()) {
    recent_color_.push_back(std::move(color));
    while (recent_color_.size() > 3) recent_color_.pop_front();
  }
  for (const auto& skeletons : skeletons_->drain()) {
    std::shared_ptr<const msg::RawImage> color;
    for (const auto& candidate : recent_color_) {
      if (candidate->header.stamp == skeletons->header.stamp) color = candidate;
    }
    if (!color) continue;
    process(*skeletons, *color);
    if (auto trained = live_enrollment_->addFrame(*color, *skeletons)) {
      useModel(std::move(trained->model), trained->report);
    }
  }
}

void RecognitionStage::process(const msg::Skeletons& skeletons, const msg::RawImage& color) {
  const Stamp stamp = skeletons.header.stamp;
  msg::ModalityScores scores;
  scores.header = {stamp, frames::kCamera};
  msg::FusionResult fused;
  fused.header = scores.header;
  fused.accept_threshold = fusion_->acceptThreshold();
  auto image = imageView(color);
  for (const msg::Skeleton& body : skeletons.bodies) {
    BodyHistory& history = bodies_[body.body_id];
    history.frames.push_back(body);
    while (static_cast<int>(history.frames.size()) > std::max(1, options_.body_window)) {
      history.frames.pop_front();
    }
    history.last_seen = stamp;

    msg::PersonModalityScores person;
    person.body_id = body.body_id;
    if (latest_people_) {
      for (const auto& track : latest_people_->people) {
        if (track.skeleton_body_id == body.body_id && track.id != 0) person.track_id = track.id;
      }
    }
    FusionInputs inputs;
    if (model_ && image.isOk() && image.value().channels() == 3) {
      const bool face_due = model_->hasFace() &&
                            (!history.has_face_try || (stamp - history.last_face_try).toSeconds() >=
                                                          1.0 / std::max(0.1, options_.face_rate));
      const PersonObservation seen = extractor_->observe(image.value(), body, face_due);
      if (face_due) {
        history.has_face_try = true;
        history.last_face_try = stamp;
        if (seen.face) {
          history.face = model_->scoreFace(seen.prepared_face);
          history.face_rect = *seen.face;
          history.face_stamp = stamp;
        }
      }
      if (history.face && (stamp - history.face_stamp).toSeconds() <= options_.face_hold) {
        person.has_face = true;
        person.face_distance = history.face->normalised;
        person.face_raw_distance = history.face->distance;
        person.face_x = history.face_rect.x;
        person.face_y = history.face_rect.y;
        person.face_width = history.face_rect.width;
        person.face_height = history.face_rect.height;
        inputs.face_distance = person.face_distance;
      }
      std::vector<const msg::Skeleton*> window;
      for (const auto& frame : history.frames) window.push_back(&frame);
      if (auto body_score = model_->scoreBody(window, options_.body_min_usable)) {
        history.body_scores.emplace_back(stamp, body_score->similarity);
      }
      // Body sizes do not change: the scores of this body id's recent
      // windows measure the same thing, and their median carries over turns
      // and close approaches, when the window is unusable.
      while (!history.body_scores.empty() &&
             (stamp - history.body_scores.front().first).toSeconds() > options_.body_memory) {
        history.body_scores.pop_front();
      }
      if (!history.body_scores.empty()) {
        person.has_body = true;
        person.body_similarity = medianScore(history.body_scores);
        inputs.body_similarity = person.body_similarity;
      }
      if (seen.dress.valid.any()) {
        if (auto dress = model_->scoreDress(seen.dress)) {
          person.has_dress = true;
          person.dress_similarity = *dress;
          inputs.dress_similarity = person.dress_similarity;
        }
      }
    }
    msg::PersonFusion decision;
    decision.body_id = person.body_id;
    decision.track_id = person.track_id;
    if (auto result = fusion_->fuse(inputs); result.isOk()) {
      decision.score = result.value().score;
      decision.accepted = result.value().accepted;
      decision.rule_block = result.value().rule_block;
      for (const auto& rule : result.value().fired) {
        decision.fired.push_back({rule.rule, rule.activation});
      }
    } else {
      decision.rule_block = "none";  // no modality this frame: no decision
    }
    scores.people.push_back(person);
    fused.people.push_back(std::move(decision));
  }
  // Bodies the tracker has not reported for a while are gone (a re-acquired
  // person gets a new body id from the tracker).
  for (auto it = bodies_.begin(); it != bodies_.end();) {
    if ((stamp - it->second.last_seen).toSeconds() > options_.forget_after) {
      it = bodies_.erase(it);
    } else {
      ++it;
    }
  }
  bus_->publish(topics::kRecognitionScores, std::move(scores));
  bus_->publish(topics::kRecognitionFusion, std::move(fused));
}

}  // namespace attendant::recognition
