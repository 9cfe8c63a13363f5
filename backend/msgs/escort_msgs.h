// Native messages of the wheelchair escort (seed 000): the escort
// perception's estimates and the gait state. Immutable once published;
// escort_convert.cpp maps them to proto/attendant/escort.proto.
// Frames: base frame ("base_link": x forward, y left, z up) unless stated;
// metres, radians, seconds.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/header.h"

namespace attendant::msg {

struct ObstacleEstimate {
  Header header;
  bool found = false;
  Eigen::Vector3d nearest = Eigen::Vector3d::Zero();  // m, base frame
  double distance = 0.0;                              // m, ahead of the chair's front
  bool stop = false;
  std::uint32_t points = 0;
  double stop_distance = 0.0;  // m
};

struct Particle {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  double yaw = 0.0;                                    // rad; 0 for position-only filters
  double weight = 0.0;                                 // 1
};

struct ParticleSet {
  Header header;
  std::string filter;  // "wheelchair_bar" or "face"
  bool has_yaw = false;
  std::vector<Particle> particles;
  Eigen::Isometry3d estimate = Eigen::Isometry3d::Identity();  // base frame
};

// A straight edge in the colour image: pixels, u right, v down, pixel
// centres at integer coordinates (the camera overlay's convention).
struct ImageSegment {
  Eigen::Vector2f from = Eigen::Vector2f::Zero();
  Eigen::Vector2f to = Eigen::Vector2f::Zero();
};

// At most this many straight edges go into a WheelchairEstimate (the
// longest), so the message stays small (16 bytes each).
inline constexpr std::size_t kMaxWheelchairEdges = 64;

struct WheelchairEstimate {
  Header header;
  Pose2D pose;  // the bar model frame (floor below the bar's centre) in the base frame
  Eigen::Isometry3d grip_bar = Eigen::Isometry3d::Identity();  // bar centre at its height
  double confidence = 0.0;                                     // 1, best likelihood
  bool converged = false;
  double spread_xy = 0.0;   // m
  double spread_yaw = 0.0;  // rad
  std::uint32_t points = 0;
  std::uint32_t lines = 0;  // straight edges found (also those beyond `edges`)
  // The longest of them, at most kMaxWheelchairEdges, in the colour image
  // the filter processed.
  std::vector<ImageSegment> edges;
};

struct FaceEstimate {
  Header header;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  bool found = false;
  bool looking_back = false;
  double weight_sum = 0.0;
  double threshold = 0.0;
};

enum class GestureKind : std::uint8_t {
  kNone = 0,
  kGoForward = 1,
  kTurnLeft = 2,
  kTurnRight = 3,
  kRaiseHand = 4
};
// "none", "go_forward", "turn_left", "turn_right", "raise_hand".
const char* gestureKindName(GestureKind kind);

struct Gesture {
  Header header;
  GestureKind kind = GestureKind::kNone;  // confirmed
  GestureKind raw = GestureKind::kNone;   // this frame
  double phi_deg = 0.0;                   // deg
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();
  Eigen::Vector3d head = Eigen::Vector3d::Zero();
  std::uint32_t user_points = 0;
  std::uint32_t robot_points = 0;
  std::vector<Eigen::Vector3f> points;  // m, the frame's 3D feature points
};

struct GaitFootstep {
  bool left = true;
  Pose2D pose;     // walking frame
  int index = -1;  // -1 for a standing foot
};

struct GaitState {
  Header header;  // frame_id "odom"
  bool walking = false;
  bool single_support = false;  // else double support
  enum class Support : std::uint8_t { kBoth = 0, kLeft = 1, kRight = 2 };
  Support support = Support::kBoth;
  int step_index = -1;
  double swing_progress = 0.0;
  GaitFootstep left_foot;
  GaitFootstep right_foot;
  std::vector<GaitFootstep> footsteps;
  Eigen::Vector2d zmp_planned = Eigen::Vector2d::Zero();          // m
  Eigen::Vector2d zmp_reference = Eigen::Vector2d::Zero();        // m
  Eigen::Vector2d zmp_actual = Eigen::Vector2d::Zero();           // m
  Eigen::Vector2d zmp_with_hand_force = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d cog_position = Eigen::Vector2d::Zero();         // m
  Eigen::Vector2d cog_velocity = Eigen::Vector2d::Zero();         // m/s
  Eigen::Vector2d cog_acceleration = Eigen::Vector2d::Zero();     // m/s^2
  double com_height = 0.0;                                        // m
  Eigen::Vector2d push_offset = Eigen::Vector2d::Zero();          // m
  double hand_force = 0.0;                                        // N, filtered
  double hand_force_raw = 0.0;                                    // N
  bool push_offset_limited = false;
  std::string motion;              // "stop", "forward", "backward", "turn_left", "turn_right"
  double commanded_linear = 0.0;   // m/s
  double commanded_angular = 0.0;  // rad/s
  double heading = 0.0;            // rad
};

}  // namespace attendant::msg
