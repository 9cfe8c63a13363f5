// Backend messages -> the 3D scene view's plain data: the depth image as a
// thinned coloured cloud in the robot base frame, laser points, poses,
// people with trails (the user orange-red, others dark slate with light
// rings and trails, as the thesis draws them: user red, others dark), the
// wheelchair, particle sets, footsteps and the SLAM occupancy map.
#pragma once

#include <Eigen/Geometry>
#include <QPointF>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/msgs/escort_msgs.h"
#include "backend/msgs/following_msgs.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/msgs/slam_msgs.h"
#include "gui/camera_projection.h"
#include "widgets/scene3d_types.h"

namespace attendant::gui {

// The person colours of the 3D scene (thesis: the user red/orange, other
// people dark, the robot white, the goal yellow). Others are a dark slate,
// with rings and a trail in a light slate that stand out from the
// background (28, 31, 36) where the translucent body barely does.
inline const QColor kUserColor(255, 90, 40);
inline const QColor kOtherPersonColor(52, 60, 76);
inline const QColor kOtherPersonOutline(150, 166, 192);

struct DepthCloudOptions {
  Eigen::Isometry3d base_from_optical = Eigen::Isometry3d::Identity();
  std::size_t max_points = 20000;  // the cloud is thinned on a pixel grid to at most this
  double min_depth = 0.3;          // m; nearer measurements are dropped
  double max_depth = 8.0;          // m; farther ones too (the Kinect v1's useful range)
};

// Pixel stride that keeps a width x height grid at or below max_points.
int depthStride(int width, int height, std::size_t max_points);

// A 16UC1 depth image (mm, 0 = none) back-projected with the Kinect v1
// intrinsics scaled to its size (as the skeleton overlay projects) into the
// base frame. Colours come from `color` when it is an rgb8 image of the same
// size (registered), else from the height above the floor. Empty for other
// encodings or inconsistent sizes.
widgets::SceneCloud depthCloud(const msg::RawImage& depth, const msg::RawImage* color,
                               const DepthCloudOptions& options);

// Laser returns as points in the scan's frame (the base frame), at the
// sensor's height; beams without a return (0, non-finite or beyond
// max_range) are left out.
std::vector<float> laserPoints(const msg::LaserScan& scan, double max_range = 30.0);

widgets::ScenePose scenePose(const Pose2D& pose);

// Keeps each track's recent positions for its trail. Not thread-safe.
class PeopleTrails {
 public:
  explicit PeopleTrails(double trail_seconds = 10.0, double forget_seconds = 3.0)
      : trail_seconds_(trail_seconds), forget_seconds_(forget_seconds) {}

  // The people of a tracks message (odom frame) as cylinders with trails; a
  // track is the user when flagged or when it is the message's user track.
  std::vector<widgets::ScenePerson> update(const msg::PeopleTracks& tracks);

 private:
  struct Trail {
    std::deque<std::pair<double, QPointF>> points;  // (stamp s, position m)
    double last_seen = 0.0;                         // s
  };
  double trail_seconds_;
  double forget_seconds_;
  std::map<std::uint32_t, Trail> trails_;
};

// The chair model frame in the base frame; nothing before the filter has
// converged.
std::optional<widgets::ScenePose> wheelchairPose(const msg::WheelchairEstimate& estimate);
// Particle positions (base frame), cyan for the grip-bar filter (with each
// particle's heading when the set has one, drawn as pose arrows), magenta for
// the face filter.
widgets::SceneParticles particlePoints(const msg::ParticleSet& set);
// The feet standing now and the planned steps (odom frame).
std::vector<widgets::SceneFootstep> footsteps(const msg::GaitState& gait);

// map <- odom from a SLAM pose: the base in the map and in odom at the same
// scan, so map <- odom = pose * odometry^-1.
Pose2D mapFromOdom(const msg::MapPose& pose);
// Where the map goes in the scene, whose frame is odom: odom <- map.
widgets::ScenePose sceneFromMap(const msg::MapPose& pose);
// The occupancy map in its own (map) frame; empty when its size and cells
// disagree.
widgets::SceneOccupancyGrid occupancyGrid(const msg::OccupancyMap& map);

}  // namespace attendant::gui
