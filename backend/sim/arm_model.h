// The humanoid's arms in the simulator: let go of the grip bar, grasp it
// again, pick up an object, hand it to the seated user. Each action takes
// the time a real arm would; its outcome depends on the true geometry, so a
// grasp aimed at a badly estimated bar misses and a pick at the wrong place
// closes on air. The backend commands them on /arm/command and learns the
// outcome from /arm/state, as it would from the grippers' sensors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend/msgs/manipulation_msgs.h"
#include "backend/sim/robot_body.h"
#include "backend/sim/scenario.h"

namespace attendant::sim {

struct ArmLimits {
  double release_s = 1.0;
  double grasp_s = 1.5;
  double pick_s = 2.5;
  double hand_over_s = 1.5;
  // The hands close on the bar when the commanded bar pose is this close to
  // the true one...
  double grasp_position_tolerance = 0.03;  // m
  double grasp_yaw_tolerance = 0.07;       // rad (4 deg)
  // ...and the true bar is within the arms' reach of where they hold it.
  double bar_reach = 0.10;      // m, from the nominal holding position
  double bar_reach_yaw = 0.17;  // rad (10 deg)
  // A pick closes on an object within this distance of the commanded point...
  double pick_tolerance = 0.08;  // m, horizontal
  // ...standing in front of the robot between these distances.
  double pick_reach_min = 0.25;      // m, horizontal from the base centre
  double pick_reach_max = 0.80;      // m
  double pick_reach_bearing = 1.05;  // rad (60 deg) either side of straight ahead
};

// Where an object is and who holds it.
struct ObjectPlacement {
  enum class Holder { kWorld, kRobot, kUser };
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, base of the object
  Holder holder = Holder::kWorld;
};

// Not thread-safe; owned by the simulator.
class ArmModel {
 public:
  ArmModel(const std::vector<PickableObject>& objects, ArmLimits limits = {});

  // Starts an action; refused (reported in the state) while another runs.
  void command(const msg::ArmCommand& command, double t);
  // Finishes the action whose time is up, changing the robot (bar) and objects.
  void step(double t, RobotBody& robot);

  msg::ArmState state(const RobotBody& robot) const;
  const std::vector<ObjectPlacement>& objects() const { return objects_; }

 private:
  void finish(RobotBody& robot);
  bool succeed(std::string result);
  bool fail(std::string result);
  bool graspBar(const msg::ArmCommand& command, RobotBody& robot);
  bool pick(const msg::ArmCommand& command, const RobotBody& robot);
  bool handOver(const RobotBody& robot);
  bool holdingAnything() const;

  ArmLimits limits_;
  std::vector<ObjectPlacement> objects_;
  std::vector<std::string> names_;  // parallel to objects_
  std::optional<msg::ArmCommand> running_;
  double done_at_ = 0.0;
  std::uint64_t last_id_ = 0;
  bool last_succeeded_ = false;
  std::string last_result_;
};

}  // namespace attendant::sim
