// The laser people path: legs in a scan -> people -> tracks in a fixed frame.
//
// Per scan: LegDetector (clusters, features, forest), LegPairer (legs to
// people), the people moved into the fixed frame (odom or map) with the
// scan's pose there, then PeopleTracker; the weak legs (scored between the
// maintenance and the detection threshold) go to the tracker unpaired, as
// positions that can only keep a confirmed track. The "who is the user" step (the
// skeleton whose fused score passes 0.75, matched to the nearest track)
// lives with the following behaviour and reads the track ids published here.
#pragma once

#include <vector>

#include "backend/core/geometry.h"
#include "backend/core/status.h"
#include "backend/core/time.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/perception/people/leg_detector.h"
#include "backend/perception/people/leg_pairer.h"
#include "backend/perception/people/people_tracker.h"

namespace attendant {
class Config;
}

namespace attendant::perception {

struct LaserPeopleOptions {
  LegDetectorOptions detector;
  LegPairingOptions pairing;
  PeopleTrackerOptions tracker;
  // m: a weak leg (below the detection threshold) this close to a position
  // where the camera sees a person with no laser track becomes a person
  // detection, so the camera can start a track the laser alone would not:
  // a person standing still with the feet together is one merged cluster
  // that the classifier (trained on walking people) scores low.
  double camera_support_radius = 0.35;

  // Every key under people.*.
  static LaserPeopleOptions fromConfig(const Config& config);
};

// What one scan produced.
struct PeopleFrame {
  Stamp stamp;
  std::vector<LegDetection> legs;       // scan sensor frame
  std::vector<PersonDetection> people;  // fixed frame
  std::vector<LegDetection> weak_legs;  // fixed frame (positions moved there)
  std::vector<PersonTrack> tracks;      // fixed frame, after this scan
};

// Not thread-safe; one instance per laser path (it owns tracker state).
class LaserPeopleTracker {
 public:
  LaserPeopleTracker(const LaserPeopleOptions& options, LegClassifier classifier);
  // Loads the classifier from options.detector.model_path or the built-in model.
  static Result<LaserPeopleTracker> create(const LaserPeopleOptions& options);

  // `frame_in_fixed`: pose of scan.header.frame_id in the fixed frame at
  // scan.header.stamp; the scan's sensor_pose is composed onto it. Scans must
  // come in stamp order (older ones leave the tracks unchanged).
  // `camera_people`: fixed-frame positions where the camera sees a person
  // that no laser track carries (see camera_support_radius).
  const PeopleFrame& process(const msg::LaserScan& scan, const Pose2D& frame_in_fixed,
                             const std::vector<Eigen::Vector2d>& camera_people = {});

  const PeopleFrame& last() const { return frame_; }
  const LegDetector& detector() const { return detector_; }
  const PeopleTracker& tracker() const { return tracker_; }
  // See PeopleTracker::supportByCamera.
  void supportByCamera(std::uint32_t track_id, Stamp stamp) {
    tracker_.supportByCamera(track_id, stamp);
  }
  // See PeopleTracker::correctByCamera.
  void correctByCamera(std::uint32_t track_id, Stamp stamp, const Eigen::Vector2d& position) {
    tracker_.correctByCamera(track_id, stamp, position);
  }
  void reset() { tracker_.reset(); }

 private:
  LegDetector detector_;
  LegPairer pairer_;
  PeopleTracker tracker_;
  double camera_support_radius_;
  PeopleFrame frame_;
  std::vector<PersonDetection> people_sensor_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<Eigen::Vector2d> weak_positions_;
};

}  // namespace attendant::perception
