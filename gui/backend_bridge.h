// Collects what the backend publishes for the console. Bus callbacks run on
// backend threads and only store into latest-value slots and bounded queues;
// the GUI thread takes everything at once on its refresh timer.
#pragma once

#include <memory>
#include <vector>

#include "backend/msgs/enrollment_msgs.h"
#include "backend/msgs/escort_msgs.h"
#include "backend/msgs/following_msgs.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/msgs/slam_msgs.h"
#include "backend/runtime/subscription.h"
#include "gui/latest_slot.h"

namespace attendant {
class Backend;
}

namespace attendant::gui {

// Everything that arrived since the previous take.
struct BridgeFrame {
  std::shared_ptr<const msg::RawImage> color;
  std::shared_ptr<const msg::RawImage> depth;
  std::shared_ptr<const msg::Skeletons> skeletons;
  std::shared_ptr<const msg::LaserScan> laser;
  std::shared_ptr<const msg::Odometry> odometry;
  std::shared_ptr<const msg::Diagnostics> diagnostics;
  std::shared_ptr<const msg::ModalityScores> scores;
  std::shared_ptr<const msg::FusionResult> fusion;
  // For the 3D scene.
  std::shared_ptr<const msg::PeopleTracks> people;
  std::shared_ptr<const msg::WheelchairEstimate> wheelchair;
  std::shared_ptr<const msg::ParticleSet> wheelchair_particles;
  std::shared_ptr<const msg::ParticleSet> face_particles;
  std::shared_ptr<const msg::FollowState> follow;
  std::shared_ptr<const msg::MapPose> map_pose;  // the newest map <- odom
  std::shared_ptr<const msg::OccupancyMap> map;  // 1 Hz
  // For the camera overlays (with the wheelchair and particles above).
  std::shared_ptr<const msg::FaceEstimate> face;
  std::shared_ptr<const msg::Gesture> gesture;
  std::shared_ptr<const msg::ObstacleEstimate> obstacle;
  std::vector<std::shared_ptr<const msg::BehaviorState>> states;
  std::vector<std::shared_ptr<const msg::Event>> events;
  std::vector<std::shared_ptr<const msg::Speech>> speech;
  std::vector<std::shared_ptr<const msg::CommandReply>> replies;
  std::vector<std::shared_ptr<const msg::AttitudeMonitor>> attitude;
  std::vector<std::shared_ptr<const msg::GaitState>> gait;
  std::vector<std::shared_ptr<const msg::EnrollmentStatus>> enrollment;
};

// Thread-safe. The subscriptions end with the bridge; callbacks already in
// flight only touch the shared inbox, which they keep alive.
class BackendBridge {
 public:
  explicit BackendBridge(Backend& backend);
  ~BackendBridge();
  BackendBridge(const BackendBridge&) = delete;
  BackendBridge& operator=(const BackendBridge&) = delete;

  BridgeFrame take();
  // Queued messages dropped because the GUI did not keep up.
  std::uint64_t dropped() const;

  struct Inbox;  // defined in the .cpp: the slots and queues the callbacks fill

 private:
  // The 3D scene's topics (people, wheelchair, particles, follow state, SLAM
  // pose and map).
  void subscribeScene(Backend& backend);
  // The escort estimates only the camera overlays draw (face, gesture, obstacle).
  void subscribeOverlays(Backend& backend);

  std::shared_ptr<Inbox> inbox_;
  std::vector<Subscription> subscriptions_;
};

}  // namespace attendant::gui
