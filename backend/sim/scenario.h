// A simulator scenario as plain data: the world, the robot, the people and
// their scripts, timed operator commands, sensor settings and the seed.
// sessions/scenarios/README.md documents the file format.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/operation_msgs.h"

namespace attendant::sim {

using RgbColor = std::array<std::uint8_t, 3>;

// A person's default skin tone (a light one: hue 36 deg, saturation 0.33)
// and hair (near black).
inline constexpr RgbColor kDefaultSkinColor{224, 180, 150};
inline constexpr RgbColor kDefaultHairColor{45, 38, 35};

struct Wall {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double thickness = 0.1;  // m
  double height = 2.5;     // m
};

struct BoxObstacle {
  std::string name;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector3d size{0.5, 0.5, 0.5};  // m; sits on the floor
  double yaw = 0.0;                     // rad
  RgbColor color{150, 120, 90};
};

enum class FloorType { kEven, kRough, kSlope };

// An axis-aligned floor patch with its own surface.
struct FloorRegion {
  std::string name;
  FloorType type = FloorType::kEven;
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  double roughness = 0.0;             // rad, std of the pitch disturbance it causes
  double slope = 0.0;                 // rad, uphill along +x
  double rolling_resistance = 0.015;  // 1, coefficient of rolling resistance
};

// Something the humanoid can pick up and hand over.
struct PickableObject {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.04;  // m
  double height = 0.2;   // m
  RgbColor color{40, 120, 200};
};

enum class RobotType { kHumanoidWheelchair, kDiffDrive };

struct RobotSpec {
  RobotType type = RobotType::kDiffDrive;
  Pose2D pose;
  double max_linear_speed = 1.2;   // m/s
  double max_angular_speed = 1.5;  // rad/s
  double max_linear_accel = 1.0;   // m/s^2
  // m/s^2, slowing down; unset: max_linear_accel. The scenario loader sets
  // 2 for the diff-drive base, which like most wheeled bases brakes harder
  // than it accelerates (motor braking plus rolling losses).
  std::optional<double> max_linear_decel;
  double max_angular_accel = 3.0;  // rad/s^2
  double odometry_drift = 0.02;    // 1, std of the relative error of travelled distance
  // Humanoid only: the feet slip, so the footstep odometry is off by a scale
  // and a heading drift drawn once per run (std of both, 1 and rad/m).
  double walking_slip = 0.02;
  // Humanoid only: the wheelchair it pushes, with its seated user.
  double wheelchair_mass = 95.0;  // kg, chair and user
  // m, robot base to the back of the wheelchair's footprint, along the heading;
  // the grip bar is 0.075 m ahead of it (RobotBody::kGripBarBehindSeat).
  double push_distance = 0.55;
};

enum class PersonRole { kUser, kPedestrian, kWheelchairUser };

enum class ActionType {
  kWalkTo,
  kStop,
  kTurn,
  kLookBack,
  kPoint,
  kRaiseHand,
  kWait,
  kSit,
};

enum class PointDirection { kLeft, kRight, kForward };

struct ScriptStep {
  ActionType action = ActionType::kWait;
  double at = -1.0;  // s; start no earlier than this time (-1: right after the previous)
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // walk_to
  double speed = 1.0;                                // m/s, walk_to
  double yaw = 0.0;                                  // rad, turn: the heading to turn to
  double duration = 1.0;                             // s, timed actions
  PointDirection direction = PointDirection::kForward;
};

struct PersonSpec {
  std::string name;
  PersonRole role = PersonRole::kPedestrian;
  int face_subject = 1;  // ORL subject number (faces/orl/sN)
  int body_subject = 1;  // UTKinect subject number (joints_sNN_e01.txt)
  RgbColor upper_color{200, 40, 40};
  RgbColor lower_color{40, 40, 60};
  // Skin tone (face, neck, forearms; the face's chroma, its brightness comes
  // from the ORL image) and hair (the skull).
  RgbColor skin_color = kDefaultSkinColor;
  RgbColor hair_color = kDefaultHairColor;
  Pose2D pose;
  // m/s^2: the largest change of walking speed, starting, slowing for a turn
  // and stopping alike (people reach or leave walking speed in about one
  // step, 0.5-1 s; they do not stop dead).
  double accel = 1.5;
  bool enroll = false;  // enroll at start (the user)
  std::vector<ScriptStep> script;
};

struct TimedCommand {
  double at = 0.0;  // s
  msg::CommandKind kind = ::attendant::Command_Kind_KIND_UNSPECIFIED;
};

struct CameraSettings {
  bool enabled = true;
  double rate_hz = 30.0;
  double depth_noise_k = 1.43e-3;  // 1/m: sigma(z) = k z^2 (Khoshelham and Elberink 2012)
  double skeleton_noise = 0.015;   // m, std of joint noise
};

struct LaserSettings {
  bool enabled = true;
  double rate_hz = 37.5;
  double range_noise = 0.01;  // m
  double max_range = 8.0;     // m
  double height = 0.3;        // m, above the floor (leg height)
};

struct ImuSettings {
  double rate_hz = 100.0;
  double noise = 0.001;  // rad, std of pitch/roll noise
};

struct Scenario {
  std::string name;
  std::string description;
  std::string file;  // where it was loaded from
  std::uint64_t seed = 1;
  double duration = 60.0;  // s
  RobotSpec robot;
  std::vector<Wall> walls;
  std::vector<BoxObstacle> boxes;
  std::vector<FloorRegion> floor;
  std::vector<PickableObject> objects;
  std::vector<PersonSpec> people;
  std::vector<TimedCommand> commands;
  CameraSettings camera;
  LaserSettings laser;
  ImuSettings imu;
};

}  // namespace attendant::sim
