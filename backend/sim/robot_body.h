// The robot's motion in the world: a velocity-commanded base with speed and
// acceleration limits (the differential-drive base, or the humanoid's
// walking realised by its gait), and for the humanoid the wheelchair it
// pushes, which moves only when pushed and stops dead on obstacles. The
// humanoid can let go of the chair (it then stays where it is, an obstacle
// like any other) and grasp it again wherever it finds it.
#pragma once

#include <optional>
#include <string>

#include "backend/core/geometry.h"
#include "backend/sim/scenario.h"
#include "backend/sim/world.h"

namespace attendant::sim {

// A collision of the wheelchair (or the base) with an obstacle.
struct ContactEvent {
  std::string obstacle;
  double speed_before = 0.0;  // m/s, forward speed when it hit
};

// Not thread-safe; owned by the simulator.
class RobotBody {
 public:
  RobotBody(const RobotSpec& spec, const World& world);

  // The commanded velocity; held until the next command or until it is
  // older than the command timeout, then the robot brakes to a stop.
  void command(double linear, double angular, double t);
  // Advances by dt (s). Returns the contact if the wheelchair or the base
  // hit something during this step.
  std::optional<ContactEvent> step(double t, double dt, double rolling_resistance, double slope);

  const Pose2D& pose() const { return pose_; }
  double linearVelocity() const { return linear_; }
  double angularVelocity() const { return angular_; }
  double linearAcceleration() const { return accel_; }
  bool hasWheelchair() const { return spec_.type == RobotType::kHumanoidWheelchair; }
  // The hands are on the grip bar: the chair moves with the robot.
  bool holdingBar() const { return hasWheelchair() && holding_bar_; }
  // Lets go of the bar: the chair stays where it is.
  void releaseBar();
  // Closes the hands on the bar where it is now: from here on the chair keeps
  // its present pose relative to the robot.
  void graspBar();
  // Centre of the wheelchair's seat frame and the chair's heading.
  Pose2D wheelchairPose() const;
  // The bar model frame (floor below the bar's centre, x along the chair's
  // heading) in the robot's base frame: what the bar filter estimates.
  Pose2D barInBaseFrame() const;
  // The bar model frame in the base frame while holding the chair as at the start.
  Pose2D nominalBarInBaseFrame() const;
  // The grip bar centre (where the hands are), at the bar height:
  // kGripBarBehindSeat behind the seat centre.
  Eigen::Vector3d gripBarPosition() const;
  // Force the hands exert on the bar along the robot's heading (N): what the
  // wrist sensors measure. Zero without a wheelchair.
  double pushForce() const { return push_force_; }
  bool inContact() const { return in_contact_; }
  const std::string& contactObstacle() const { return contact_obstacle_; }

  static constexpr double kWheelchairLength = 0.95;  // m
  static constexpr double kWheelchairWidth = 0.62;   // m
  static constexpr double kGripBarHeight = 0.92;     // m
  // m, the grip bar's centre behind the seat centre along the chair's heading:
  // the one place the bar's position is defined (rendered, ground truth).
  static constexpr double kGripBarBehindSeat = 0.40;
  static constexpr double kBaseRadius = 0.25;      // m, diff-drive footprint
  static constexpr double kHumanoidRadius = 0.25;  // m, the walking humanoid's footprint
  static constexpr double kCommandTimeout = 0.5;   // s

 private:
  // The outlines that must stay clear of obstacles at a robot pose.
  std::vector<std::vector<Eigen::Vector2d>> footprintsAt(const Pose2D& pose) const;
  // The obstacle name a robot pose would hit, or empty.
  std::string hitAt(const Pose2D& pose) const;

  const RobotSpec spec_;
  const World& world_;
  Pose2D pose_;
  bool holding_bar_ = true;
  Pose2D chair_in_base_;  // the seat centre in the base frame while holding
  Pose2D chair_;          // the seat centre in the world while not holding
  double linear_ = 0.0;
  double angular_ = 0.0;
  double accel_ = 0.0;
  double commanded_linear_ = 0.0;
  double commanded_angular_ = 0.0;
  double command_time_ = -1.0;
  double push_force_ = 0.0;
  bool in_contact_ = false;
  std::string contact_obstacle_;
};

}  // namespace attendant::sim
