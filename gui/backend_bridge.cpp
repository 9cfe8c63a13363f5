#include "gui/backend_bridge.h"

#include "backend/msgs/slam_topics.h"
#include "backend/runtime/backend.h"

namespace attendant::gui {
namespace {

// Events and replies are rare; the attitude monitor runs at the IMU rate, so
// its queue holds several seconds of samples in case the GUI stalls.
constexpr std::size_t kEventCapacity = 1000;
constexpr std::size_t kAttitudeCapacity = 2000;

}  // namespace

struct BackendBridge::Inbox {
  LatestSlot<msg::RawImage> color;
  LatestSlot<msg::RawImage> depth;
  LatestSlot<msg::Skeletons> skeletons;
  LatestSlot<msg::LaserScan> laser;
  LatestSlot<msg::Odometry> odometry;
  LatestSlot<msg::Diagnostics> diagnostics;
  LatestSlot<msg::ModalityScores> scores;
  LatestSlot<msg::FusionResult> fusion;
  LatestSlot<msg::PeopleTracks> people;
  LatestSlot<msg::WheelchairEstimate> wheelchair;
  LatestSlot<msg::ParticleSet> wheelchair_particles;
  LatestSlot<msg::ParticleSet> face_particles;
  LatestSlot<msg::FollowState> follow;
  LatestSlot<msg::MapPose> map_pose;
  LatestSlot<msg::OccupancyMap> map;
  LatestSlot<msg::FaceEstimate> face;
  LatestSlot<msg::Gesture> gesture;
  LatestSlot<msg::ObstacleEstimate> obstacle;
  BoundedQueue<msg::BehaviorState> states{kEventCapacity};
  BoundedQueue<msg::Event> events{kEventCapacity};
  BoundedQueue<msg::Speech> speech{kEventCapacity};
  BoundedQueue<msg::CommandReply> replies{kEventCapacity};
  BoundedQueue<msg::AttitudeMonitor> attitude{kAttitudeCapacity};
  BoundedQueue<msg::GaitState> gait{kAttitudeCapacity};
  // One per captured frame (up to 30 Hz) while enrolling.
  BoundedQueue<msg::EnrollmentStatus> enrollment{kEventCapacity};
};

namespace {

template <typename T, typename Store>
Subscription into(Backend& backend, Topic<T> topic, std::shared_ptr<BackendBridge::Inbox> inbox,
                  Store store) {
  return backend.subscribe(
      topic, [inbox, store](const std::shared_ptr<const T>& message) { store(*inbox, message); });
}

}  // namespace

BackendBridge::BackendBridge(Backend& backend) : inbox_(std::make_shared<Inbox>()) {
  using M = std::shared_ptr<const msg::RawImage>;
  subscriptions_.push_back(
      into(backend, topics::kCameraColor, inbox_, [](Inbox& in, const M& m) { in.color.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kCameraDepth, inbox_, [](Inbox& in, const M& m) { in.depth.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kSkeletons, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::Skeletons>& m) { in.skeletons.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kLaserScan, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::LaserScan>& m) { in.laser.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kOdometry, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::Odometry>& m) { in.odometry.put(m); }));
  subscriptions_.push_back(into(
      backend, topics::kDiagnostics, inbox_,
      [](Inbox& in, const std::shared_ptr<const msg::Diagnostics>& m) { in.diagnostics.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kGaitState, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::GaitState>& m) { in.gait.push(m); }));
  subscriptions_.push_back(into(
      backend, topics::kRecognitionScores, inbox_,
      [](Inbox& in, const std::shared_ptr<const msg::ModalityScores>& m) { in.scores.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kRecognitionFusion, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::FusionResult>& m) { in.fusion.put(m); }));
  subscriptions_.push_back(into(
      backend, topics::kBehaviorState, inbox_,
      [](Inbox& in, const std::shared_ptr<const msg::BehaviorState>& m) { in.states.push(m); }));
  subscriptions_.push_back(
      into(backend, topics::kEvents, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::Event>& m) { in.events.push(m); }));
  subscriptions_.push_back(
      into(backend, topics::kSpeech, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::Speech>& m) { in.speech.push(m); }));
  subscriptions_.push_back(into(
      backend, topics::kCommandReply, inbox_,
      [](Inbox& in, const std::shared_ptr<const msg::CommandReply>& m) { in.replies.push(m); }));
  subscriptions_.push_back(
      into(backend, topics::kAttitude, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::AttitudeMonitor>& m) {
             in.attitude.push(m);
           }));
  subscriptions_.push_back(
      into(backend, topics::kEnrollmentStatus, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::EnrollmentStatus>& m) {
             in.enrollment.push(m);
           }));
  subscribeScene(backend);
  subscribeOverlays(backend);
}

BackendBridge::~BackendBridge() = default;

void BackendBridge::subscribeScene(Backend& backend) {
  subscriptions_.push_back(
      into(backend, topics::kPeople, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::PeopleTracks>& m) { in.people.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kWheelchair, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::WheelchairEstimate>& m) {
             in.wheelchair.put(m);
           }));
  using Particles = std::shared_ptr<const msg::ParticleSet>;
  subscriptions_.push_back(
      into(backend, topics::kWheelchairParticles, inbox_,
           [](Inbox& in, const Particles& m) { in.wheelchair_particles.put(m); }));
  subscriptions_.push_back(into(backend, topics::kFaceParticles, inbox_,
                                [](Inbox& in, const Particles& m) { in.face_particles.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kFollowState, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::FollowState>& m) { in.follow.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kMapPose, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::MapPose>& m) { in.map_pose.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kMap, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::OccupancyMap>& m) { in.map.put(m); }));
}

void BackendBridge::subscribeOverlays(Backend& backend) {
  subscriptions_.push_back(
      into(backend, topics::kFace, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::FaceEstimate>& m) { in.face.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kGesture, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::Gesture>& m) { in.gesture.put(m); }));
  subscriptions_.push_back(
      into(backend, topics::kObstacle, inbox_,
           [](Inbox& in, const std::shared_ptr<const msg::ObstacleEstimate>& m) {
             in.obstacle.put(m);
           }));
}

BridgeFrame BackendBridge::take() {
  BridgeFrame frame;
  frame.color = inbox_->color.take();
  frame.depth = inbox_->depth.take();
  frame.skeletons = inbox_->skeletons.take();
  frame.laser = inbox_->laser.take();
  frame.odometry = inbox_->odometry.take();
  frame.diagnostics = inbox_->diagnostics.take();
  frame.scores = inbox_->scores.take();
  frame.fusion = inbox_->fusion.take();
  frame.people = inbox_->people.take();
  frame.wheelchair = inbox_->wheelchair.take();
  frame.wheelchair_particles = inbox_->wheelchair_particles.take();
  frame.face_particles = inbox_->face_particles.take();
  frame.follow = inbox_->follow.take();
  frame.map_pose = inbox_->map_pose.take();
  frame.map = inbox_->map.take();
  frame.face = inbox_->face.take();
  frame.gesture = inbox_->gesture.take();
  frame.obstacle = inbox_->obstacle.take();
  frame.states = inbox_->states.drain();
  frame.events = inbox_->events.drain();
  frame.speech = inbox_->speech.drain();
  frame.replies = inbox_->replies.drain();
  frame.attitude = inbox_->attitude.drain();
  frame.gait = inbox_->gait.drain();
  frame.enrollment = inbox_->enrollment.drain();
  return frame;
}

std::uint64_t BackendBridge::dropped() const {
  return inbox_->states.dropped() + inbox_->events.dropped() + inbox_->speech.dropped() +
         inbox_->replies.dropped() + inbox_->attitude.dropped() + inbox_->gait.dropped() +
         inbox_->enrollment.dropped();
}

}  // namespace attendant::gui
