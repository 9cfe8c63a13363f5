// The escort perception of seed 000 in the pipeline: runs the visual
// obstacle check, the grip-bar particle filter, the face particle filter and
// the gesture recognizer on every registered colour + depth frame of the
// humanoid's head camera and publishes
//   /perception/obstacle, /perception/wheelchair (+ /particles),
//   /perception/face (+ /particles), /perception/gesture, and while the
//   robot walks to fetch something /perception/objects.
// What runs follows the escort behaviour (/behavior/state): the grip-bar
// filter while the hands are on the bar and when coming back to it (started
// afresh, wider, on arrival); the obstacle check, the face filter and
// gestures only while the robot holds the chair (the corridor is the chair's,
// the seated user is in view); the floor object detector while walking to
// the object.
// Recognised gestures are instructions: each new one is published on
// /command with source GESTURE (Go Forward, Turn Left, Turn Right; a raised
// hand is an Emergency Stop; looking back is Go Backward as in the paper's
// experiment VI.B), so they take exactly the path of an operator's command.
// Gesture command ids are taken from their own range (kGestureCommandIdBase
// and up) so they never collide with the command queue's ids.
//
// Frames: the camera's pose on the robot comes from config (escort.camera_*),
// intrinsics are Kinect v1's (PinholeIntrinsics); outputs in the base frame.
// Thread-safety: the pipeline calls it from one thread at a time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "backend/perception/escort/bar_particle_filter.h"
#include "backend/perception/escort/face_particle_filter.h"
#include "backend/perception/escort/floor_object_detector.h"
#include "backend/perception/escort/gesture_recognizer.h"
#include "backend/perception/escort/visual_obstacle_detector.h"
#include "backend/runtime/stage.h"

namespace attendant::perception {

inline constexpr std::uint64_t kGestureCommandIdBase = std::uint64_t{1} << 40;

struct EscortPerceptionOptions {
  Eigen::Vector3d camera_offset{0.05, 0.0, 1.45};  // m, base frame
  double camera_pitch = degToRad(28.0);            // rad, positive looking down
  Pose2D bar_prior{0.625, 0.0, 0.0};               // the bar model frame when holding the bar
  double bar_prior_sigma_xy = 0.05;                // m
  double bar_prior_sigma_yaw = 0.08;               // rad
  double bar_search_sigma_xy = 0.08;               // m, coming back to the chair
  double bar_search_sigma_yaw = 0.1;               // rad
  int bar_restart_frames = 60;
  int bar_every_frames = 3;
  int face_confirm_frames = 5;
  bool look_back_is_go_backward = true;
  int gesture_release_frames = 10;
  int particles_every_frames = 3;

  static EscortPerceptionOptions fromConfig(const Config& config);
};

class EscortPerceptionStage final : public Stage {
 public:
  std::string name() const override { return "escort_perception"; }
  Status connect(StageContext& context) override;
  void update(Stamp now) override;
  void applyConfig(const Config& config) override;

  // Camera frames processed so far.
  std::uint64_t framesProcessed() const { return frames_; }

 private:
  void process(Stamp now, const msg::RawImage& color, const msg::RawImage& depth);
  void publishObstacle(const msg::Header& header, const VisualObstacleResult& result);
  void runBarFilter(const msg::Header& header, const RgbdImages& images, bool publish_particles);
  void runFaceFilter(Stamp now, const msg::Header& header, const RgbdImages& images,
                     bool publish_particles);
  void runGestures(Stamp now, const msg::Header& header, const RgbdImages& images);
  void runObjects(const msg::Header& header, const RgbdImages& images);
  // Follows the behaviour's state; restarts the bar filter on arrival at the chair.
  void followBehavior();
  void resetBarFilter();
  void sendCommand(Stamp now, msg::CommandKind kind, const std::string& why);

  Bus* bus_ = nullptr;
  EscortPerceptionOptions options_;
  VisualObstacleOptions obstacle_options_;
  std::unique_ptr<VisualObstacleDetector> obstacle_;
  std::unique_ptr<BarParticleFilter> bar_;
  std::unique_ptr<FaceParticleFilter> face_;
  std::unique_ptr<GestureRecognizer> gestures_;
  std::unique_ptr<FloorObjectDetector> objects_;
  std::optional<RgbdGeometry> geometry_;

  MailboxHandle<msg::RawImage> color_in_;
  MailboxHandle<msg::RawImage> depth_in_;
  MailboxHandle<msg::BehaviorState> behavior_in_;
  std::string behavior_state_;  // the escort's state name; empty before the first
  std::shared_ptr<const msg::RawImage> color_;
  std::shared_ptr<const msg::RawImage> depth_;
  Stamp last_processed_ = Stamp::fromNanoseconds(-1);
  bool warned_ = false;

  std::uint64_t frames_ = 0;
  int bar_unconverged_ = 0;
  double face_threshold_ = 0.0;  // summed weight for "face found"
  int face_streak_ = 0;          // consecutive frames with the face found
  bool look_back_sent_ = false;
  int face_absent_ = 0;  // consecutive frames without the face, to re-arm
  msg::GestureKind gesture_sent_ = msg::GestureKind::kNone;
  int gesture_absent_ = 0;  // consecutive frames without a confirmed gesture
  std::uint64_t commands_sent_ = 0;
};

}  // namespace attendant::perception
