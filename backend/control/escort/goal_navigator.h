// Walking to a pose on odometry, for the humanoid away from the wheelchair:
// turn towards the goal, walk with heading correction, slow down near it,
// then turn to the goal's heading. A goal marked backward is reached by
// walking backward (backing away from the grip bar, stepping back a little)
// instead of turning round. Pure logic on poses; the caller feeds odometry.
#pragma once

#include "backend/core/geometry.h"

namespace attendant::control {

struct NavigatorLimits {
  double max_linear = 0.25;           // m/s
  double min_linear = 0.05;           // m/s, so the last centimetres are covered
  double max_angular = 0.35;          // rad/s
  double min_angular = 0.05;          // rad/s
  double linear_gain = 1.5;           // 1/s, speed per metre left
  double angular_gain = 2.0;          // 1/s, turn rate per radian of heading error
  double walk_heading_window = 0.25;  // rad: larger errors are turned away on the spot
  double position_tolerance = 0.015;  // m
  double heading_tolerance = 0.015;   // rad
};

struct NavigationGoal {
  Pose2D pose;                // odometry frame
  bool final_heading = true;  // also turn to pose.yaw on arrival
  bool backward = false;      // walk there backward (goal behind, short)
};

class GoalNavigator {
 public:
  explicit GoalNavigator(NavigatorLimits limits = {}) : limits_(limits) {}

  struct Command {
    double linear = 0.0;   // m/s
    double angular = 0.0;  // rad/s
    bool arrived = false;
  };
  // The velocity towards `goal` from `pose` (both in the odometry frame).
  Command update(const Pose2D& pose, const NavigationGoal& goal);
  // Whether the next update starts from the approach again (a new goal).
  void reset() { at_position_ = false; }

 private:
  double turnRate(double error) const;

  NavigatorLimits limits_;
  bool at_position_ = false;  // position reached; only the final turn is left
};

}  // namespace attendant::control
