#include "backend/sim/simulator.h"

#include <cmath>

#include "backend/core/logging.h"
#include "backend/msgs/manipulation_topics.h"
#include "backend/sim/scenario_loader.h"

namespace attendant::sim {
namespace {

constexpr double kHandForceRate = 100.0;     // Hz
constexpr double kArmStateRate = 10.0;       // Hz
constexpr double kOdometryRate = 50.0;       // Hz
constexpr double kGroundTruthRate = 30.0;    // Hz
constexpr int kLaserBeams = 361;             // 180 deg at 0.5 deg
constexpr double kLaserForwardOffset = 0.2;  // m, laser ahead of the base centre
constexpr double kLegRadius = 0.055;         // m, shin cross-section at laser height

// Where a leg crosses the horizontal plane at `height`: on the shin or the
// thigh, whichever spans it; the ankle when the whole leg is above it.
Eigen::Vector2d legAtHeight(const Eigen::Vector3d& hip, const Eigen::Vector3d& knee,
                            const Eigen::Vector3d& ankle, double height) {
  for (const auto& [top, bottom] : {std::pair{knee, ankle}, std::pair{hip, knee}}) {
    if (top.z() >= height && bottom.z() <= height && top.z() > bottom.z()) {
      const double t = (top.z() - height) / (top.z() - bottom.z());
      const Eigen::Vector3d p = top + t * (bottom - top);
      return {p.x(), p.y()};
    }
  }
  return {ankle.x(), ankle.y()};
}

Pose2D wheelchairUserPose(const RobotBody& robot) { return robot.wheelchairPose(); }

}  // namespace

Result<std::unique_ptr<Simulator>> Simulator::fromScenarioFile(const std::string& path,
                                                               std::optional<std::uint64_t> seed,
                                                               const Config& config) {
  auto scenario = loadScenarioFile(path);
  if (!scenario.isOk()) return scenario.status();
  return fromScenario(std::move(scenario.value()), seed, config);
}

Result<std::unique_ptr<Simulator>> Simulator::fromScenario(Scenario scenario,
                                                           std::optional<std::uint64_t> seed,
                                                           const Config& config) {
  const std::uint64_t used_seed = seed.value_or(scenario.seed);
  const Duration tick = Duration::seconds(config.getDouble("runtime.tick"));
  return std::unique_ptr<Simulator>(new Simulator(std::move(scenario), used_seed, tick));
}

Simulator::Simulator(Scenario scenario, std::uint64_t seed, Duration tick)
    : scenario_(std::move(scenario)),
      seed_(seed),
      tick_(tick),
      world_(scenario_),
      robot_(scenario_.robot, world_),
      arms_(scenario_.objects),
      attitude_(scenario_.imu, scenario_.robot.type == RobotType::kHumanoidWheelchair,
                Rng(seed).fork("sim/imu")),
      laser_rng_(Rng(seed).fork("sim/laser")),
      odometry_rng_(Rng(seed).fork("sim/odometry")) {
  bodies_ = loadPeopleBodies(scenario_, &warnings_);
  for (std::size_t i = 0; i < scenario_.people.size(); ++i) {
    const PersonSpec& spec = scenario_.people[i];
    const Pose2D start =
        spec.role == PersonRole::kWheelchairUser ? wheelchairUserPose(robot_) : spec.pose;
    const HumanKinematics* kinematics = bodies_[i].kinematics.get();
    people_.push_back(std::make_unique<PersonMotion>(
        spec, start, [kinematics](double speed) { return kinematics->strideLength(speed); }));
  }
  if (scenario_.robot.type == RobotType::kHumanoidWheelchair) {
    Rng slip = Rng(seed).fork("sim/walking_slip");
    odometry_scale_bias_ = slip.normal(0.0, scenario_.robot.walking_slip);
    odometry_heading_bias_ = slip.normal(0.0, scenario_.robot.walking_slip);
  }
  imu_stream_ = scheduler_.addStream("imu", scenario_.imu.rate_hz);
  odometry_stream_ = scheduler_.addStream("odometry", kOdometryRate);
  if (robot_.hasWheelchair()) {
    hand_stream_ = scheduler_.addStream("hand_force", kHandForceRate);
    arm_stream_ = scheduler_.addStream("arm_state", kArmStateRate);
  }
  if (scenario_.robot.type == RobotType::kDiffDrive && scenario_.laser.enabled) {
    laser_stream_ = scheduler_.addStream("laser", scenario_.laser.rate_hz);
  }
  truth_stream_ = scheduler_.addStream("ground_truth", kGroundTruthRate);
  if (scenario_.camera.enabled) {
    camera_ = std::make_unique<CameraRig>(scenario_, Rng(seed).fork("sim/camera"));
    camera_stream_ = scheduler_.addStream("camera", scenario_.camera.rate_hz);
  }
}

Simulator::~Simulator() = default;

SourceInfo Simulator::info() const {
  SourceInfo info;
  info.kind = "simulator";
  info.description = scenario_.name + " (" + scenario_.file + ")";
  info.behavior = scenario_.robot.type == RobotType::kHumanoidWheelchair ? "escort" : "following";
  info.duration = Duration::seconds(scenario_.duration);
  return info;
}

Status Simulator::connect(Bus& bus, CommandQueue& commands) {
  commands_ = &commands;
  for (const auto& warning : warnings_) moduleLogger("sim")->warn("{}", warning);
  cmd_vel_subscription_ =
      bus.subscribe(topics::kCmdVel, [this](const std::shared_ptr<const msg::BaseVelocity>& cmd) {
        std::lock_guard<std::mutex> lock(cmd_vel_mutex_);
        pending_cmd_vel_ = *cmd;
      });
  arm_subscription_ =
      bus.subscribe(topics::kArmCommand, [this](const std::shared_ptr<const msg::ArmCommand>& cmd) {
        std::lock_guard<std::mutex> lock(cmd_vel_mutex_);
        pending_arm_commands_.push_back(*cmd);
      });
  // The first sample of every stream is at t = 0.
  publishDue(bus, scheduler_.advanceTo(clock_.now()));
  return Status::ok();
}

void Simulator::issueDueCommands(double t) {
  while (next_command_ < scenario_.commands.size() && scenario_.commands[next_command_].at <= t) {
    msg::Command command;
    command.kind = scenario_.commands[next_command_].kind;
    command.source = ::attendant::Command_Source_SCENARIO;
    command.issuer = scenario_.name;
    commands_->submit(std::move(command));
    ++next_command_;
  }
}

bool Simulator::step(Bus& bus) {
  const Stamp next = clock_.now() + tick_;
  if (next.toSeconds() > scenario_.duration + 1e-9) return false;
  const double dt = tick_.toSeconds();
  clock_.advanceTo(next);
  const double t = next.toSeconds();
  issueDueCommands(t);
  advanceWorld(t, dt);
  publishDue(bus, scheduler_.advanceTo(next));
  return true;
}

void Simulator::advanceWorld(double t, double dt) {
  {
    std::lock_guard<std::mutex> lock(cmd_vel_mutex_);
    if (pending_cmd_vel_) {
      robot_.command(pending_cmd_vel_->linear, pending_cmd_vel_->angular, t);
      pending_cmd_vel_.reset();
    }
    for (const msg::ArmCommand& command : pending_arm_commands_) arms_.command(command, t);
    pending_arm_commands_.clear();
  }
  arms_.step(t, robot_);
  const FloorRegion* floor = world_.floorAt(robot_.pose().position());
  const double resistance = floor != nullptr ? floor->rolling_resistance : 0.015;
  const double slope = floor != nullptr && floor->type == FloorType::kSlope ? floor->slope : 0.0;
  if (auto contact = robot_.step(t, dt, resistance, slope)) {
    attitude_.onContact(t, std::abs(contact->speed_before));
    contacts_.push_back((robot_.holdingBar() ? "wheelchair:" : "robot:") + contact->obstacle);
  }
  for (std::size_t i = 0; i < people_.size(); ++i) {
    if (scenario_.people[i].role == PersonRole::kWheelchairUser) {
      people_[i]->setPose(wheelchairUserPose(robot_));
    }
    people_[i]->step(t, dt);
  }
  // Odometry integrates the true motion with a relative error on distance
  // and a small heading error: it drifts away from the map frame. The
  // humanoid's slip adds a systematic part that does not average out.
  const double distance = robot_.linearVelocity() * dt;
  const double noisy_distance =
      distance *
      (1.0 + odometry_scale_bias_ + odometry_rng_.normal(0.0, scenario_.robot.odometry_drift));
  const double noisy_turn =
      robot_.angularVelocity() * dt * (1.0 + odometry_scale_bias_) +
      std::abs(distance) * (odometry_heading_bias_ +
                            odometry_rng_.normal(0.0, 0.5 * scenario_.robot.odometry_drift));
  odometry_pose_ = odometry_pose_.compose({noisy_distance, 0.0, noisy_turn});
}

void Simulator::publishDue(Bus& bus, const std::vector<RateScheduler::Due>& due) {
  for (const auto& sample : due) {
    if (sample.stream == imu_stream_) {
      publishImu(bus, sample.stamp);
    } else if (sample.stream == hand_stream_) {
      publishHandForce(bus, sample.stamp);
    } else if (sample.stream == arm_stream_) {
      publishArmState(bus, sample.stamp);
    } else if (sample.stream == odometry_stream_) {
      publishOdometry(bus, sample.stamp);
    } else if (sample.stream == laser_stream_) {
      publishLaser(bus, sample.stamp);
    } else if (sample.stream == truth_stream_) {
      publishGroundTruth(bus, sample.stamp);
    } else if (sample.stream == camera_stream_) {
      publishCamera(bus, sample.stamp);
    }
  }
}

void Simulator::publishImu(Bus& bus, Stamp stamp) {
  AttitudeInputs inputs;
  inputs.t = stamp.toSeconds();
  inputs.speed = robot_.linearVelocity();
  inputs.angular_speed = robot_.angularVelocity();
  inputs.acceleration = robot_.linearAcceleration();
  inputs.floor = world_.floorAt(robot_.pose().position());
  const double dt = last_imu_stamp_ < stamp ? (stamp - last_imu_stamp_).toSeconds() : 0.0;
  last_imu_stamp_ = stamp;
  msg::Imu imu = attitude_.sample(inputs, dt);
  imu.header.stamp = stamp;
  bus.publish(topics::kImu, std::move(imu));
}

void Simulator::publishHandForce(Bus& bus, Stamp stamp) {
  msg::HandForce force;
  force.header = {stamp, frames::kBase};
  force.grasping = robot_.holdingBar();
  // The push is shared by both hands.
  force.left = {0.5 * robot_.pushForce(), 0.0, 0.0};
  force.right = force.left;
  bus.publish(topics::kHandForce, std::move(force));
}

void Simulator::publishArmState(Bus& bus, Stamp stamp) {
  msg::ArmState state = arms_.state(robot_);
  state.header = {stamp, frames::kBase};
  bus.publish(topics::kArmState, std::move(state));
}

void Simulator::publishOdometry(Bus& bus, Stamp stamp) {
  msg::Odometry odometry;
  odometry.header = {stamp, frames::kOdom};
  odometry.pose = odometry_pose_;
  odometry.linear_velocity = robot_.linearVelocity();
  odometry.angular_velocity = robot_.angularVelocity();
  bus.publish(topics::kOdometry, std::move(odometry));
}

PersonWorldPose Simulator::personWorldPose(std::size_t index) const {
  return worldPose(bodies_[index], people_[index]->pose(), people_[index]->activity());
}

std::vector<Circle> Simulator::legCircles() const {
  using msg::Joint;
  std::vector<Circle> legs;
  const double height = scenario_.laser.height;
  for (std::size_t i = 0; i < people_.size(); ++i) {
    if (scenario_.people[i].role == PersonRole::kWheelchairUser) continue;
    const JointPositions joints = personWorldPose(i).joints;
    const auto at = [&](Joint j) { return joints[static_cast<int>(j)]; };
    legs.push_back(
        {legAtHeight(at(Joint::kHipLeft), at(Joint::kKneeLeft), at(Joint::kAnkleLeft), height),
         kLegRadius});
    legs.push_back(
        {legAtHeight(at(Joint::kHipRight), at(Joint::kKneeRight), at(Joint::kAnkleRight), height),
         kLegRadius});
  }
  return legs;
}

void Simulator::publishCamera(Bus& bus, Stamp stamp) {
  std::vector<VisiblePerson> people;
  people.reserve(people_.size());
  for (std::size_t i = 0; i < people_.size(); ++i) {
    people.push_back(visiblePerson(static_cast<std::uint32_t>(i + 1), scenario_.people[i],
                                   bodies_[i], personWorldPose(i)));
  }
  std::optional<Pose2D> chair;
  if (robot_.hasWheelchair()) chair = robot_.wheelchairPose();
  // Held objects are out of the head camera's view (at the robot's side, or
  // in the user's lap below the backrest).
  std::vector<std::optional<Eigen::Vector3d>> objects;
  for (const ObjectPlacement& object : arms_.objects()) {
    objects.push_back(object.holder == ObjectPlacement::Holder::kWorld
                          ? std::optional<Eigen::Vector3d>(object.position)
                          : std::nullopt);
  }
  camera_->setObjectPositions(objects);
  CameraCapture capture =
      camera_->capture(stamp, robot_.pose(), chair, RobotBody::kGripBarHeight, people);
  bus.publish(topics::kCameraColor, std::move(capture.color));
  bus.publish(topics::kCameraDepth, std::move(capture.depth));
  bus.publish(topics::kSkeletons, std::move(capture.skeletons));
}

void Simulator::publishLaser(Bus& bus, Stamp stamp) {
  const Pose2D laser_pose = robot_.pose().compose({kLaserForwardOffset, 0.0, 0.0});
  const std::vector<Circle> legs = legCircles();
  msg::LaserScan scan;
  scan.header = {stamp, frames::kBase};
  scan.sensor_pose = makeTransform({kLaserForwardOffset, 0.0, scenario_.laser.height}, 0, 0, 0);
  scan.start_angle = -0.5 * kPi;
  scan.end_angle = 0.5 * kPi;
  scan.ranges.resize(kLaserBeams);
  const double increment = (scan.end_angle - scan.start_angle) / (kLaserBeams - 1);
  for (int i = 0; i < kLaserBeams; ++i) {
    const double angle = laser_pose.yaw + scan.start_angle + i * increment;
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const double max_range = scenario_.laser.max_range;
    const double hit =
        castRay(laser_pose.position(), direction, world_.segments(), legs, max_range);
    // No return beyond the maximum range: reported as 0.
    scan.ranges[i] = hit >= max_range
                         ? 0.0
                         : std::max(0.0, hit + laser_rng_.normal(0.0, scenario_.laser.range_noise));
  }
  bus.publish(topics::kLaserScan, std::move(scan));
}

void Simulator::publishGroundTruth(Bus& bus, Stamp stamp) {
  msg::GroundTruth truth;
  truth.header = {stamp, frames::kMap};
  truth.robot = robot_.pose().toIsometry();
  truth.has_wheelchair = robot_.hasWheelchair();
  if (truth.has_wheelchair) {
    const Eigen::Vector3d bar = robot_.gripBarPosition();
    truth.wheelchair = makeTransform(bar, 0.0, 0.0, robot_.wheelchairPose().yaw);
  }
  for (std::size_t i = 0; i < people_.size(); ++i) {
    msg::GroundTruthPerson person;
    person.person_id = static_cast<std::uint32_t>(i + 1);
    person.name = scenario_.people[i].name;
    person.pose = people_[i]->pose().toIsometry();
    person.is_user = scenario_.people[i].role != PersonRole::kPedestrian;
    person.skeleton_body_id = camera_ ? camera_->bodyIdOf(person.person_id) : 0;
    truth.people.push_back(std::move(person));
  }
  truth.contacts = contacts_;
  bus.publish(topics::kGroundTruth, std::move(truth));
}

}  // namespace attendant::sim
