// Laser people tracking in the pipeline (DESIGN.md 6, SLAMMOT's people
// part): every scan through LaserPeopleTracker in the odometry frame, and
// every skeleton frame's hip centres associated with the confirmed tracks
// (gated Euclidean distance, Hungarian assignment), so recognition results
// on a skeleton can be carried by a laser track. A skeleton no track
// carries lends its position to the next scans: a weak leg near it may start
// a track (a user standing still, found again by the camera while the
// search turns on the spot). Publishes
// /perception/people after every scan and every skeleton frame; the track
// the following behaviour follows (from /following/state) is marked as the
// user.
//
// The fixed frame is "odom": over a follow of a few minutes the odometry's
// drift (a few per cent of distance) moves the whole frame, not the tracks
// relative to the robot, which is what following needs.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "backend/perception/people/hungarian_solver.h"
#include "backend/perception/people/laser_people_tracker.h"
#include "backend/perception/people/stage/camera_mount.h"
#include "backend/runtime/odometry_history.h"
#include "backend/runtime/stage.h"

namespace attendant::perception {

// Thread-safety: the pipeline calls it from one thread at a time.
class PeopleTrackingStage final : public Stage {
 public:
  PeopleTrackingStage();
  ~PeopleTrackingStage() override;

  std::string name() const override { return "people"; }
  Status connect(StageContext& context) override;
  void update(Stamp now) override;
  void applyConfig(const Config& config) override;

 private:
  void associate(const msg::Skeletons& skeletons);
  void publish(Stamp stamp);

  Bus* bus_ = nullptr;
  std::optional<LaserPeopleTracker> tracker_;
  CameraMountOptions mount_;
  double association_distance_ = 0.6;
  MailboxHandle<msg::LaserScan> scans_;
  MailboxHandle<msg::Odometry> odometry_;
  MailboxHandle<msg::Skeletons> skeletons_;
  MailboxHandle<msg::FollowState> follow_;
  OdometryHistory odometry_history_;
  std::map<std::uint32_t, std::uint32_t> track_body_;     // track id -> body id seen with it
  std::map<std::uint32_t, Eigen::Vector2d> camera_only_;  // body id -> odom position, no track
  // Tracks a skeleton was associated with, and its hip centre (odom).
  std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> supported_;
  Stamp camera_only_stamp_;  // the skeleton frame camera_only_ is from
  std::uint32_t user_track_ = 0;
  HungarianSolver solver_;
};

}  // namespace attendant::perception
