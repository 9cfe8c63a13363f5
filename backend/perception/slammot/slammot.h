// SLAMMOT front end: occupancy-grid mapping with scan matching on an odometry
// prior, or localisation in a frozen map, plus the moving-object candidates
// (returns the static map does not explain) for the people tracker. Candidates
// never mark the map occupied (their beams still free the space before them).
#pragma once

#include <optional>
#include <vector>

#include "backend/core/config/config.h"
#include "backend/core/geometry.h"
#include "backend/core/status.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/perception/slammot/likelihood_field.h"
#include "backend/perception/slammot/moving_object_detector.h"
#include "backend/perception/slammot/occupancy_grid.h"
#include "backend/perception/slammot/scan_matcher.h"

namespace attendant::perception {

// How far the odometry increment between two scans may be off: the prior of
// each match (and so its search window) comes from it. Per step, the sigma on
// x and on y is hypot(min_xy, trans * |translation|), on yaw
// hypot(min_yaw, rot * |rotation|); while matches are rejected the variances
// add up.
struct OdometryNoiseModel {
  double trans = 0.1;      // fraction of the step length
  double rot = 0.05;       // fraction of the step rotation
  double min_xy = 0.01;    // m per step (slip, timing)
  double min_yaw = 0.005;  // rad per step

  PriorSigma of(const Pose2D& increment) const;
};

struct SlammotOptions {
  OccupancyGridOptions grid;
  ScanMatcherOptions matcher;
  OdometryNoiseModel odometry;
  MovingObjectOptions moving;
  double field_sigma = 0.1;  // m, width of the likelihood field's Gaussian
  int field_block = 8;       // cells per side of the coarse (max-pooled) level
  // m: the mapping-mode field covers at most the prior pose +- this (it is
  // rebuilt every scan, over the cells the scan can reach in the search).
  double field_radius = 32.0;
  bool detect_moving = true;
  // m: returns this close to a tracked person (the people tracker's
  // confirmed tracks, given to processScan) do not mark the map either, so
  // a user standing still for a while is not mapped as a wall.
  double people_clearance = 0.35;

  static SlammotOptions fromConfig(const Config& config);
  Status validate() const;
};

struct SlammotResult {
  Pose2D pose;        // matched base pose, map frame
  Pose2D predicted;   // odometry prediction the match started from
  MatchResult match;  // match.accepted false: pose is the prediction
  MovingObjectCandidates moving;
  std::size_t people_returns = 0;  // returns left out of the map near tracked people
};

// Not thread-safe: one instance per scan stream.
class Slammot {
 public:
  explicit Slammot(const SlammotOptions& options = {});

  // Mapping mode (the default): the map grows from an empty grid; the first
  // scan is placed at `initial_pose`.
  void startMapping(const Pose2D& initial_pose = {});
  // Localisation mode: `map` is frozen; matching only.
  void startLocalisation(OccupancyGrid map, const Pose2D& initial_pose);

  // One scan with the odometry pose (odom frame) read at the scan's time;
  // `tracked_people` (map frame) are where the people tracker has people.
  SlammotResult processScan(const msg::LaserScan& scan, const Pose2D& odometry,
                            const std::vector<Eigen::Vector2d>& tracked_people = {});

  const OccupancyGrid& map() const { return map_; }
  const Pose2D& pose() const { return pose_; }
  bool localising() const { return localising_; }

 private:
  // Mapping mode: the likelihood field of the map around the scan.
  // The beams that must not mark the map: the moving-object candidates and
  // the returns near tracked people (counted in result.people_returns).
  std::vector<int> withoutPeople(const std::vector<Eigen::Vector2d>& points,
                                 const std::vector<int>& beams, SlammotResult& result,
                                 const std::vector<Eigen::Vector2d>& tracked_people) const;
  void buildLocalField(const std::vector<Eigen::Vector2d>& points, const Pose2D& predicted,
                       const PriorSigma& sigma);

  SlammotOptions options_;
  OccupancyGrid map_;
  LikelihoodField field_;
  ScanMatcher matcher_;
  MovingObjectDetector detector_;
  Pose2D pose_;
  std::optional<Pose2D> last_odometry_;
  // Prior variances (m^2, rad^2) gathered since the last accepted match.
  double pending_var_xy_ = 0.0;
  double pending_var_yaw_ = 0.0;
  bool localising_ = false;
};

}  // namespace attendant::perception
