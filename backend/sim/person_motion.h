// Moves one simulated person through their script: walking to targets,
// turning, stopping and the timed gestures, with the gait phase the body
// model needs. Walking speed changes by at most PersonSpec::accel: a walker
// speeds up from standing, slows down in a sharp turn and brakes to stand
// at a target where the script does not walk straight on.
#pragma once

#include <cstddef>
#include <functional>

#include "backend/core/geometry.h"
#include "backend/sim/scenario.h"

namespace attendant::sim {

// What the person is doing now, as the body model needs it.
struct PersonActivity {
  bool walking = false;
  double speed = 0.0;       // m/s, along the heading
  double gait_phase = 0.0;  // [0, 1): 0 = left heel strike
  bool sitting = false;
  bool looking_back = false;
  bool raising_hand = false;
  bool pointing = false;
  PointDirection point_direction = PointDirection::kForward;
};

// Not thread-safe; owned by the simulator.
class PersonMotion {
 public:
  // Stride length (m) for a walking speed (m/s): the gait phase advances by
  // speed / stride per second so the body model's feet do not slide.
  using StrideModel = std::function<double(double)>;

  PersonMotion(
      const PersonSpec& spec, Pose2D start,
      StrideModel stride = [](double) { return kDefaultStride; });

  // Advances by dt (s) at simulated time t (s, after the step).
  void step(double t, double dt);

  const Pose2D& pose() const { return pose_; }
  const PersonActivity& activity() const { return activity_; }
  // For wheelchair users, whose pose follows the chair.
  void setPose(const Pose2D& pose) { pose_ = pose; }
  bool scriptDone() const { return next_step_ >= spec_.script.size() && !active_; }

 private:
  void startNextStepIfDue(double t);
  void advanceActive(double t, double dt);
  // Whether the step after the current one is a walk that starts at once
  // (the person walks on through the current target instead of stopping).
  bool walksOn() const;

  static constexpr double kDefaultStride = 1.4;   // m, two steps; typical adult walk
  static constexpr double kMaxTurnRate = 2.5;     // rad/s
  static constexpr double kArrivalRadius = 0.05;  // m

  const PersonSpec& spec_;
  StrideModel stride_;
  Pose2D pose_;
  PersonActivity activity_;
  std::size_t next_step_ = 0;
  bool active_ = false;
  ScriptStep current_;
  double step_started_ = 0.0;  // s
  double speed_ = 0.0;         // m/s, walking speed, changed at most spec_.accel
};

}  // namespace attendant::sim
