// SLAMMOT's mapping in the pipeline (seed 001, chapter 3; DESIGN.md 6):
// every laser scan is matched against the occupancy map the robot builds,
// with the odometry at the scan's time as the prior, and integrated into it
// when the match is accepted. The returns that are not part of the static
// world stay out of the map: the moving-object candidates (returns in space
// the map knows to be free) and those near the people the tracker has
// (/perception/people, confirmed tracks). Publishes /slam/pose after every
// scan and the map on /slam/map every slammot.pipeline.map_period.
//
// A scan is matched and mapped only once the odometry has moved
// slammot.pipeline.match_distance or match_angle since the last matched one
// (as gmapping's linearUpdate / angularUpdate): a robot standing still would
// otherwise let its pose creep on the sensor noise and on the people moving
// about it. In between, the pose follows the odometry from the last match.
//
// The people tracker and the follow controller stay in the odometry frame,
// which is smooth: a scan match that corrects the pose would make tracks
// jump. /slam/pose gives map <- odom for whoever wants map coordinates (the
// console's 3D view, the last position where the user was seen).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "backend/msgs/following_msgs.h"
#include "backend/msgs/slam_msgs.h"
#include "backend/perception/slammot/slammot.h"
#include "backend/runtime/odometry_history.h"
#include "backend/runtime/stage.h"

namespace attendant::perception {

// The grid as a ROS-convention map: -1 unknown, else the occupancy
// probability in percent.
msg::OccupancyMap toOccupancyMap(const OccupancyGrid& grid, Stamp stamp);

// Thread-safety: the pipeline calls it from one thread at a time.
class SlamStage final : public Stage {
 public:
  SlamStage() = default;

  std::string name() const override { return "slam"; }
  Status connect(StageContext& context) override;
  void update(Stamp now) override;
  void applyConfig(const Config& config) override;

  const Slammot& slammot() const { return *slammot_; }

 private:
  bool movedEnough(const Pose2D& odometry) const;
  // The confirmed tracks of the newest /perception/people, in the map frame.
  std::vector<Eigen::Vector2d> trackedPeopleInMap() const;

  Bus* bus_ = nullptr;
  std::optional<Slammot> slammot_;
  MailboxHandle<msg::LaserScan> scans_;
  MailboxHandle<msg::Odometry> odometry_;
  MailboxHandle<msg::PeopleTracks> people_;
  OdometryHistory odometry_history_;
  std::shared_ptr<const msg::PeopleTracks> latest_people_;
  Pose2D map_from_odom_;
  std::optional<Pose2D> matched_odometry_;  // odometry of the last scan given to Slammot
  double match_distance_ = 0.1;             // m
  double match_angle_ = 0.05;               // rad
  std::uint32_t scans_done_ = 0;
  double map_period_ = 1.0;
  std::optional<Stamp> last_map_;
};

}  // namespace attendant::perception
