#include "backend/recognition/stage/recognition_stage.h"

#include <algorithm>
#include <vector>

#include "backend/core/logging.h"
#include "backend/recognition/enrollment/enrollment_store.h"
#include "backend/recognition/enrollment/stored_user_model.h"

namespace attendant::recognition {

RecognitionStage::RecognitionStage(std::vector<EnrollmentFrame> enrollment,
                                   std::string enrollment_name)
    : enrollment_(std::move(enrollment)), enrollment_name_(std::move(enrollment_name)) {}

RecognitionStage::~RecognitionStage() = default;

void RecognitionStage::applyConfig(const Config& config) {
  options_ = PersonScoringOptions::fromConfig(config);
  if (scorer_) scorer_->setOptions(options_);
  if (live_enrollment_) live_enrollment_->setOptions(LiveEnrollmentOptions::fromConfig(config));
}

Status RecognitionStage::connect(StageContext& context) {
  bus_ = &context.bus();
  options_ = PersonScoringOptions::fromConfig(context.config());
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
  if (scorer_) scorer_->setModel(model_.get());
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
  scorer_ = std::make_unique<PersonScorer>(*extractor_, *fusion_, options_);
  // Standalone: live enrollment trains copies of it on a worker thread
  // while this stage's detector is in use.
  training_ = UserModelTraining::standalone(config);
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
  // The scorer lets go of the old model before it is destroyed.
  if (scorer_) scorer_->setModel(model.get());
  model_ = std::move(model);
  report_ = report;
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
  // A live enrollment's model, at its fixed swap point (this may wait for
  // the training worker): the frames of this update are scored with it.
  if (auto trained = live_enrollment_->poll(now)) {
    useModel(std::move(trained->model), trained->report);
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
    live_enrollment_->addFrame(*color, *skeletons);
  }
}

void RecognitionStage::process(const msg::Skeletons& skeletons, const msg::RawImage& color) {
  const Stamp stamp = skeletons.header.stamp;
  msg::ModalityScores scores;
  scores.header = {stamp, frames::kCamera};
  msg::FusionResult fused;
  fused.header = scores.header;
  fused.accept_threshold = fusion_->acceptThreshold();
  auto view = imageView(color);
  const cv::Mat image = view.isOk() ? view.value() : cv::Mat();
  for (const msg::Skeleton& body : skeletons.bodies) {
    PersonScore person;
    if (scorer_) {
      person = scorer_->score(stamp, image, body);
    } else {
      // No face detector: no model either, so no modality and no decision.
      person.scores.body_id = person.fusion.body_id = body.body_id;
      person.fusion.rule_block = "none";
    }
    if (latest_people_) {
      for (const auto& track : latest_people_->people) {
        if (track.skeleton_body_id == body.body_id && track.id != 0) {
          person.scores.track_id = person.fusion.track_id = track.id;
        }
      }
    }
    scores.people.push_back(std::move(person.scores));
    fused.people.push_back(std::move(person.fusion));
  }
  if (scorer_) scorer_->forgetStale(stamp);
  bus_->publish(topics::kRecognitionScores, std::move(scores));
  bus_->publish(topics::kRecognitionFusion, std::move(fused));
}

}  // namespace attendant::recognition
