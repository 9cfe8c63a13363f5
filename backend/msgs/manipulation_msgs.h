// Native messages of the humanoid's arms and of the objects it fetches
// (seed 000, experiment VI.A). Immutable once published;
// manipulation_convert.cpp maps them to proto/attendant/manipulation.proto.
// Frames: base frame ("base_link": x forward, y left, z up); metres, radians.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/header.h"

namespace attendant::msg {

struct DetectedObject {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // m, base frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      // m, axis-aligned extent
  std::uint32_t points = 0;
};

struct DetectedObjects {
  Header header;
  std::vector<DetectedObject> objects;
  std::uint32_t candidate_points = 0;
};

enum class ArmAction : std::uint8_t {
  kNone = 0,
  kReleaseBar = 1,
  kGraspBar = 2,
  kPick = 3,
  kHandOver = 4
};
// "none", "release_bar", "grasp_bar", "pick", "hand_over".
const char* armActionName(ArmAction action);

struct ArmCommand {
  Header header;
  std::uint64_t id = 0;
  ArmAction action = ArmAction::kNone;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // m, base frame (pick)
  Pose2D bar;                                        // the bar model frame to grasp, base frame
};

struct ArmState {
  Header header;
  bool holding_bar = false;
  bool holding_object = false;
  bool busy = false;
  std::uint64_t last_command_id = 0;
  bool last_succeeded = false;
  std::string last_result;
};

}  // namespace attendant::msg
