// The escort behaviour in the pipeline: answers every command, publishes
// its state, what it says and the walking velocity (/cmd_vel) for the gait.
// Perception events: an attitude outlier (/perception/attitude) is a
// collision; a held visual obstacle stop (/perception/obstacle) stops the
// walk towards it for as long as it holds; a user looking back
// (/perception/face) is the cue to hand an object over. Recognised gestures
// arrive as commands on /command with source GESTURE; the pointing gesture's
// hand and shoulder (/perception/gesture) say where to fetch something.
// Away from the chair the fetch task walks on odometry (/odom), finds the
// object (/perception/objects) and the grip bar (/perception/wheelchair) and
// drives the arms (/arm/command, answered on /arm/state).
#pragma once

#include "backend/control/escort/escort_state_machine.h"
#include "backend/control/escort/fetch_task.h"
#include "backend/runtime/stage.h"

namespace attendant::control {

struct EscortOptions {
  double push_speed = 0.25;  // m/s, walking speed while pushing forward
  double turn_rate = 0.25;   // rad/s, while turning in place
  static EscortOptions fromConfig(const Config& config);
};

// Thread-safety: the pipeline calls it from one thread at a time.
class EscortStage final : public Stage {
 public:
  std::string name() const override { return "escort"; }
  bool handlesCommands() const override { return true; }
  Status connect(StageContext& context) override;
  void update(Stamp now) override;
  void applyConfig(const Config& config) override { options_ = EscortOptions::fromConfig(config); }

  // For tests: events as if perception had reported them.
  void injectEvent(EscortEvent event) { pending_events_.push_back(event); }

 private:
  void handle(Stamp now, const Transition& transition);
  void announce(Stamp now, const Transition& transition);
  void publishState(Stamp now);
  // The ray the user pointed along, in the base frame: from the newest
  // pointing gesture, else the pad's direction from the seat.
  PointedRay pointedRay(msg::CommandKind kind) const;

  Bus* bus_ = nullptr;
  EscortOptions options_;
  FetchOptions fetch_options_;
  EscortStateMachine machine_;
  FetchTask fetch_;
  MailboxHandle<msg::Command> commands_;
  MailboxHandle<msg::Imu> imu_;  // the newest sensor stamp, for /cmd_vel's header
  MailboxHandle<msg::AttitudeMonitor> attitude_;
  MailboxHandle<msg::ObstacleEstimate> obstacle_;
  MailboxHandle<msg::FaceEstimate> face_;
  MailboxHandle<msg::Odometry> odometry_in_;
  MailboxHandle<msg::Gesture> gesture_in_;
  MailboxHandle<msg::DetectedObjects> objects_in_;
  MailboxHandle<msg::WheelchairEstimate> bar_in_;
  MailboxHandle<msg::ArmState> arm_in_;
  bool obstacle_stop_ = false;  // the newest obstacle estimate asks for a stop
  bool looking_back_ = false;   // the newest face estimate sees the user looking back
  std::optional<Pose2D> odometry_;
  std::shared_ptr<const msg::Gesture> pointing_;  // the newest gesture with a direction
  std::shared_ptr<const msg::ArmState> arm_;
  std::vector<EscortEvent> pending_events_;
  Stamp since_;
  Stamp latest_sensor_;
  bool state_published_ = false;
};

}  // namespace attendant::control
