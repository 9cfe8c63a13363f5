// The simulated world and its sensors as a Source: the embedded default.
//
// Each step advances the world by one tick (people follow their scripts,
// the robot follows /cmd_vel, the wheelchair moves when pushed) and
// publishes every sensor sample due in the tick. Perception only ever sees
// the sensor topics; /ground_truth is for evaluation.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "backend/core/clock.h"
#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/runtime/bus.h"
#include "backend/runtime/command_queue.h"
#include "backend/runtime/rate_scheduler.h"
#include "backend/runtime/source.h"
#include "backend/sim/arm_model.h"
#include "backend/sim/attitude_model.h"
#include "backend/sim/camera_rig.h"
#include "backend/sim/people_bodies.h"
#include "backend/sim/person_motion.h"
#include "backend/sim/robot_body.h"
#include "backend/sim/scenario.h"
#include "backend/sim/world.h"

namespace attendant::sim {

// Not thread-safe: the pipeline calls it from one thread at a time. Commands
// arriving on /cmd_vel from other threads are handed over through a lock.
class Simulator final : public Source {
 public:
  static Result<std::unique_ptr<Simulator>> fromScenarioFile(const std::string& path,
                                                             std::optional<std::uint64_t> seed,
                                                             const Config& config);
  static Result<std::unique_ptr<Simulator>> fromScenario(Scenario scenario,
                                                         std::optional<std::uint64_t> seed,
                                                         const Config& config);
  ~Simulator() override;

  SourceInfo info() const override;
  Status connect(Bus& bus, CommandQueue& commands) override;
  bool step(Bus& bus) override;
  const Clock& clock() const override { return clock_; }
  Duration tick() const override { return tick_; }

  std::uint64_t seed() const { return seed_; }
  const Scenario& scenario() const { return scenario_; }
  // Problems with the real data the people are made from (none normally).
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The camera rig, for tools that save rendered frames; nullptr when disabled.
  const CameraRig* camera() const { return camera_.get(); }

 private:
  Simulator(Scenario scenario, std::uint64_t seed, Duration tick);

  void issueDueCommands(double t);
  void advanceWorld(double t, double dt);
  void publishDue(Bus& bus, const std::vector<RateScheduler::Due>& due);
  void publishImu(Bus& bus, Stamp stamp);
  void publishHandForce(Bus& bus, Stamp stamp);
  void publishArmState(Bus& bus, Stamp stamp);
  void publishOdometry(Bus& bus, Stamp stamp);
  void publishLaser(Bus& bus, Stamp stamp);
  void publishGroundTruth(Bus& bus, Stamp stamp);
  void publishCamera(Bus& bus, Stamp stamp);
  PersonWorldPose personWorldPose(std::size_t index) const;
  // Legs of standing and walking people as circles at the laser's height.
  std::vector<Circle> legCircles() const;

  Scenario scenario_;
  std::uint64_t seed_;
  Duration tick_;
  SimClock clock_;
  World world_;
  RobotBody robot_;
  ArmModel arms_;
  std::vector<std::unique_ptr<PersonMotion>> people_;
  std::vector<PersonBody> bodies_;
  std::vector<std::string> warnings_;  // missing real data, reported at connect
  std::unique_ptr<CameraRig> camera_;
  AttitudeModel attitude_;
  Rng laser_rng_;
  Rng odometry_rng_;
  RateScheduler scheduler_;
  int imu_stream_ = -1;
  int hand_stream_ = -1;
  int arm_stream_ = -1;
  int odometry_stream_ = -1;
  int laser_stream_ = -1;
  int truth_stream_ = -1;
  int camera_stream_ = -1;

  CommandQueue* commands_ = nullptr;
  std::size_t next_command_ = 0;
  Subscription cmd_vel_subscription_;
  std::mutex cmd_vel_mutex_;
  std::optional<msg::BaseVelocity> pending_cmd_vel_;
  Subscription arm_subscription_;
  std::vector<msg::ArmCommand> pending_arm_commands_;  // guarded by cmd_vel_mutex_

  Pose2D odometry_pose_;
  double odometry_scale_bias_ = 0.0;    // 1, the humanoid's slip (fixed per run)
  double odometry_heading_bias_ = 0.0;  // rad per metre walked
  std::vector<std::string> contacts_;   // every contact so far, "wheelchair:box_1"
  Stamp last_imu_stamp_;
};

}  // namespace attendant::sim
