#include "backend/perception/escort/escort_perception_stage.h"

#include <algorithm>
#include <cstdio>

#include "backend/core/logging.h"
#include "backend/msgs/manipulation_topics.h"

namespace attendant::perception {
namespace {

msg::GestureKind kindOf(EscortGesture gesture) {
  switch (gesture) {
    case EscortGesture::kGoForward:
      return msg::GestureKind::kGoForward;
    case EscortGesture::kTurnLeft:
      return msg::GestureKind::kTurnLeft;
    case EscortGesture::kTurnRight:
      return msg::GestureKind::kTurnRight;
    case EscortGesture::kEmergencyStop:
      return msg::GestureKind::kRaiseHand;
    case EscortGesture::kNone:
      break;
  }
  return msg::GestureKind::kNone;
}

msg::CommandKind commandOf(msg::GestureKind kind) {
  switch (kind) {
    case msg::GestureKind::kGoForward:
      return ::attendant::Command_Kind_GO_FORWARD;
    case msg::GestureKind::kTurnLeft:
      return ::attendant::Command_Kind_TURN_LEFT;
    case msg::GestureKind::kTurnRight:
      return ::attendant::Command_Kind_TURN_RIGHT;
    case msg::GestureKind::kRaiseHand:
      return ::attendant::Command_Kind_EMERGENCY_STOP;
    case msg::GestureKind::kNone:
      break;
  }
  return ::attendant::Command_Kind_KIND_UNSPECIFIED;
}

// Away from the chair (or not yet holding it again) the seated user is not
// in front of the camera: gestures and the face filter would read the room.
bool awayFromUser(const std::string& state) {
  return state == "walking_to_object" || state == "picking_up" || state == "returning" ||
         state == "recognising_bar" || state == "grasping";
}

// The longest `max` of the bar filter's straight edges, as the message carries them.
std::vector<msg::ImageSegment> longestEdges(const std::vector<cv::Vec4i>& lines, std::size_t max) {
  std::vector<msg::ImageSegment> edges;
  edges.reserve(lines.size());
  for (const cv::Vec4i& l : lines) {
    edges.push_back({Eigen::Vector2f(static_cast<float>(l[0]), static_cast<float>(l[1])),
                     Eigen::Vector2f(static_cast<float>(l[2]), static_cast<float>(l[3]))});
  }
  if (edges.size() > max) {
    const auto longer = [](const msg::ImageSegment& a, const msg::ImageSegment& b) {
      return (a.to - a.from).squaredNorm() > (b.to - b.from).squaredNorm();
    };
    std::nth_element(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(max), edges.end(),
                     longer);
    edges.resize(max);
  }
  return edges;
}

// Walking away with the hands off the bar: no bar to track.
bool barOutOfSight(const std::string& state) {
  return state == "walking_to_object" || state == "picking_up" || state == "returning";
}

}  // namespace

EscortPerceptionOptions EscortPerceptionOptions::fromConfig(const Config& c) {
  EscortPerceptionOptions o;
  o.camera_offset = {c.getDouble("escort.camera_x"), c.getDouble("escort.camera_y"),
                     c.getDouble("escort.camera_z")};
  o.camera_pitch = degToRad(c.getDouble("escort.camera_pitch_deg"));
  o.bar_prior = {c.getDouble("escort.bar_prior_x"), c.getDouble("escort.bar_prior_y"), 0.0};
  o.bar_prior_sigma_xy = c.getDouble("escort.bar_prior_sigma_xy");
  o.bar_prior_sigma_yaw = c.getDouble("escort.bar_prior_sigma_yaw");
  o.bar_search_sigma_xy = c.getDouble("escort.bar_search_sigma_xy");
  o.bar_search_sigma_yaw = c.getDouble("escort.bar_search_sigma_yaw");
  o.bar_restart_frames = static_cast<int>(c.getInt("escort.bar_restart_frames"));
  o.bar_every_frames = static_cast<int>(c.getInt("escort.bar_every_frames"));
  o.face_confirm_frames = static_cast<int>(c.getInt("escort.face_confirm_frames"));
  o.look_back_is_go_backward = c.getBool("escort.look_back_is_go_backward");
  o.gesture_release_frames = static_cast<int>(c.getInt("escort.gesture_release_frames"));
  o.particles_every_frames = static_cast<int>(c.getInt("escort.particles_every_frames"));
  return o;
}

Status EscortPerceptionStage::connect(StageContext& context) {
  bus_ = &context.bus();
  const Config& config = context.config();
  options_ = EscortPerceptionOptions::fromConfig(config);
  Result<WheelchairModel> model = WheelchairModel::builtin();
  if (!model.isOk()) return model.status();
  obstacle_options_ = VisualObstacleOptions::fromConfig(config);
  obstacle_ = std::make_unique<VisualObstacleDetector>(obstacle_options_);
  bar_ = std::make_unique<BarParticleFilter>(BarParticleFilterOptions::fromConfig(config),
                                             std::move(model).value(), context.rng().fork("bar"));
  bar_->reset(options_.bar_prior, options_.bar_prior_sigma_xy, options_.bar_prior_sigma_yaw);
  const FaceParticleFilterOptions face_options = FaceParticleFilterOptions::fromConfig(config);
  face_threshold_ = face_options.found_weight_sum;
  face_ = std::make_unique<FaceParticleFilter>(face_options, context.rng().fork("face"));
  gestures_ = std::make_unique<GestureRecognizer>(GestureOptions::fromConfig(config));
  objects_ = std::make_unique<FloorObjectDetector>(FloorObjectOptions::fromConfig(config));
  behavior_in_ = context.input(topics::kBehaviorState, 16);
  // Latest values only: a frame that is not processed in time is skipped.
  color_in_ = context.input(topics::kCameraColor, 1);
  depth_in_ = context.input(topics::kCameraDepth, 1);
  return Status::ok();
}

void EscortPerceptionStage::applyConfig(const Config& config) {
  // The live obstacle thresholds; a new detector starts without a held stop.
  const VisualObstacleOptions updated = VisualObstacleOptions::fromConfig(config);
  if (updated.stop_distance != obstacle_options_.stop_distance ||
      updated.hysteresis != obstacle_options_.hysteresis) {
    obstacle_options_ = updated;
    obstacle_ = std::make_unique<VisualObstacleDetector>(obstacle_options_);
  }
}

void EscortPerceptionStage::resetBarFilter() {
  // Back from a walk the chair is near, not where the hands hold it.
  const bool searching = behavior_state_ == "recognising_bar";
  bar_->reset(options_.bar_prior,
              searching ? options_.bar_search_sigma_xy : options_.bar_prior_sigma_xy,
              searching ? options_.bar_search_sigma_yaw : options_.bar_prior_sigma_yaw);
  bar_unconverged_ = 0;
}

void EscortPerceptionStage::followBehavior() {
  for (const auto& state : behavior_in_->drain()) {
    if (state->behavior != "escort" || state->state == behavior_state_) continue;
    behavior_state_ = state->state;
    if (behavior_state_ == "recognising_bar") resetBarFilter();
  }
}

void EscortPerceptionStage::update(Stamp now) {
  followBehavior();
  if (auto color = color_in_->takeLatest()) color_ = std::move(color);
  if (auto depth = depth_in_->takeLatest()) depth_ = std::move(depth);
  // Colour and depth of one capture share a stamp; wait for the pair.
  if (!color_ || !depth_ || color_->header.stamp != depth_->header.stamp) return;
  if (color_->header.stamp == last_processed_) return;
  last_processed_ = color_->header.stamp;
  process(now, *color_, *depth_);
}

void EscortPerceptionStage::process(Stamp now, const msg::RawImage& color,
                                    const msg::RawImage& depth) {
  Result<RgbdImages> wrapped = wrapImages(color, depth);
  if (!wrapped.isOk()) {
    if (!warned_) {
      moduleLogger("escort_perception")
          ->warn("camera frame skipped: {}", wrapped.status().message());
      warned_ = true;
    }
    return;
  }
  const RgbdImages& images = wrapped.value();
  const int width = static_cast<int>(color.width), height = static_cast<int>(color.height);
  if (!geometry_ || geometry_->intrinsics().width != width ||
      geometry_->intrinsics().height != height) {
    PinholeIntrinsics intrinsics;
    intrinsics.width = width;
    intrinsics.height = height;
    geometry_.emplace(intrinsics,
                      baseFromOpticalMount(options_.camera_offset, options_.camera_pitch));
  }
  const msg::Header header{depth.header.stamp, frames::kBase};
  const bool publish_particles =
      frames_ % static_cast<std::uint64_t>(options_.particles_every_frames) == 0;
  // The corridor is the chair's: without the chair in front it means nothing.
  if (!awayFromUser(behavior_state_)) {
    publishObstacle(header, obstacle_->update(images.depth_mm, *geometry_));
  }
  // Coming back to the chair the robot stands still until it finds the bar:
  // every frame then, so the estimate settles sooner.
  const bool recognising = behavior_state_ == "recognising_bar";
  if (!barOutOfSight(behavior_state_) &&
      (recognising || frames_ % static_cast<std::uint64_t>(options_.bar_every_frames) == 0)) {
    runBarFilter(header, images, publish_particles);
  }
  if (!awayFromUser(behavior_state_)) {
    runFaceFilter(now, header, images, publish_particles);
    runGestures(now, header, images);
  }
  if (behavior_state_ == "walking_to_object") runObjects(header, images);
  ++frames_;
}

void EscortPerceptionStage::publishObstacle(const msg::Header& header,
                                            const VisualObstacleResult& result) {
  msg::ObstacleEstimate out;
  out.header = header;
  out.found = result.found;
  out.nearest = result.nearest.cast<double>();
  out.distance = result.distance;
  out.stop = result.stop;
  out.points = static_cast<std::uint32_t>(result.points);
  out.stop_distance = obstacle_options_.stop_distance;
  bus_->publish(topics::kObstacle, std::move(out));
}

void EscortPerceptionStage::runBarFilter(const msg::Header& header, const RgbdImages& images,
                                         bool publish_particles) {
  const BarEstimate estimate = bar_->update(images, *geometry_);
  msg::WheelchairEstimate out;
  out.header = header;
  out.pose = estimate.pose;
  const Eigen::Vector3d centre = bar_->model().gripBarCentre().cast<double>();
  out.grip_bar = estimate.pose.toIsometry() * makeTransform(centre, 0.0, 0.0, 0.0);
  out.confidence = estimate.best_likelihood;
  out.converged = estimate.converged;
  out.spread_xy = estimate.spread_xy;
  out.spread_yaw = estimate.spread_yaw;
  out.points = static_cast<std::uint32_t>(estimate.points);
  out.lines = static_cast<std::uint32_t>(estimate.lines);
  out.edges = longestEdges(bar_->lines(), msg::kMaxWheelchairEdges);
  bus_->publish(topics::kWheelchair, std::move(out));
  if (publish_particles) {
    msg::ParticleSet set;
    set.header = header;
    set.filter = "wheelchair_bar";
    set.has_yaw = true;
    set.particles.reserve(bar_->particles().size());
    for (const BarParticle& p : bar_->particles()) {
      set.particles.push_back({Eigen::Vector3d(p.pose.x, p.pose.y, 0.0), p.pose.yaw, p.weight});
    }
    set.estimate = estimate.pose.toIsometry();
    bus_->publish(topics::kWheelchairParticles, std::move(set));
  }
  // A filter that lost the bar (or never found it) starts again from the prior.
  bar_unconverged_ = estimate.converged ? 0 : bar_unconverged_ + 1;
  if (bar_unconverged_ >= options_.bar_restart_frames) resetBarFilter();
}

void EscortPerceptionStage::runObjects(const msg::Header& header, const RgbdImages& images) {
  msg::DetectedObjects out;
  out.header = header;
  int candidates = 0;
  out.objects = objects_->detect(images.depth_mm, *geometry_, &candidates);
  out.candidate_points = static_cast<std::uint32_t>(candidates);
  bus_->publish(topics::kObjects, std::move(out));
}

void EscortPerceptionStage::runFaceFilter(Stamp now, const msg::Header& header,
                                          const RgbdImages& images, bool publish_particles) {
  const FaceEstimate estimate = face_->update(images, *geometry_);
  face_streak_ = estimate.found ? face_streak_ + 1 : 0;
  face_absent_ = estimate.found ? 0 : face_absent_ + 1;
  msg::FaceEstimate out;
  out.header = header;
  out.position = estimate.position.cast<double>();
  out.found = estimate.found;
  out.looking_back = face_streak_ >= options_.face_confirm_frames;
  out.weight_sum = estimate.weight_sum;
  out.threshold = face_threshold_;
  const bool looking_back = out.looking_back;
  bus_->publish(topics::kFace, std::move(out));
  if (publish_particles) {
    msg::ParticleSet set;
    set.header = header;
    set.filter = "face";
    const auto& particles = face_->particles();
    const double weight = particles.empty() ? 0.0 : 1.0 / static_cast<double>(particles.size());
    set.particles.reserve(particles.size());
    for (const Eigen::Vector3f& p : particles) {
      set.particles.push_back({p.cast<double>(), 0.0, weight});
    }
    set.estimate = makeTransform(estimate.position.cast<double>(), 0.0, 0.0, 0.0);
    bus_->publish(topics::kFaceParticles, std::move(set));
  }
  if (look_back_sent_ && face_absent_ >= options_.gesture_release_frames) look_back_sent_ = false;
  // One look back is one instruction. Holding an object for the user it
  // means "give it to me" (the behaviour hands it over), not Go Backward.
  if (looking_back && !look_back_sent_) {
    look_back_sent_ = true;
    const bool handing_over = behavior_state_ == "waiting_for_face";
    if (options_.look_back_is_go_backward && !handing_over) {
      sendCommand(now, ::attendant::Command_Kind_GO_BACKWARD, "looking back");
    }
  }
}

void EscortPerceptionStage::runGestures(Stamp now, const msg::Header& header,
                                        const RgbdImages& images) {
  const GestureObservation o = gestures_->update(images, *geometry_);
  msg::Gesture out;
  out.header = header;
  out.kind = kindOf(o.confirmed);
  out.raw = kindOf(o.raw);
  out.phi_deg = o.phi_deg;
  out.hand = o.hand.cast<double>();
  out.shoulder = o.shoulder.cast<double>();
  out.head = o.head.cast<double>();
  out.user_points = static_cast<std::uint32_t>(o.user_points);
  out.robot_points = static_cast<std::uint32_t>(o.robot_points);
  out.points = gestures_->points();
  const msg::GestureKind kind = out.kind;
  const double phi = out.phi_deg;
  bus_->publish(topics::kGesture, std::move(out));
  // A held gesture is one instruction: it is sent again only after it has
  // been absent for gesture_release_frames frames (or another one came).
  if (kind == msg::GestureKind::kNone) {
    if (++gesture_absent_ >= options_.gesture_release_frames) gesture_sent_ = kind;
    return;
  }
  gesture_absent_ = 0;
  if (kind == gesture_sent_) return;
  gesture_sent_ = kind;
  char why[64];
  std::snprintf(why, sizeof(why), "%s, phi %.0f deg", msg::gestureKindName(kind), phi);
  sendCommand(now, commandOf(kind), why);
}

void EscortPerceptionStage::sendCommand(Stamp now, msg::CommandKind kind, const std::string& why) {
  msg::Command command;
  command.id = kGestureCommandIdBase + ++commands_sent_;
  command.stamp = now;
  command.kind = kind;
  command.source = ::attendant::Command_Source_GESTURE;
  command.issuer = "user";
  bus_->publish(topics::kCommand, std::move(command));
  msg::Event event;
  event.header.stamp = now;
  event.kind = "recognition";
  event.detail = msg::commandKindName(kind) + " recognised (" + why + ")";
  event.source = name();
  bus_->publish(topics::kEvents, std::move(event));
}

}  // namespace attendant::perception
