#include "backend/perception/people/laser_people_tracker.h"

#include "backend/core/config/config.h"

namespace attendant::perception {

LaserPeopleOptions LaserPeopleOptions::fromConfig(const Config& config) {
  LaserPeopleOptions o;
  o.detector = LegDetectorOptions::fromConfig(config);
  o.pairing = LegPairingOptions::fromConfig(config);
  o.tracker = PeopleTrackerOptions::fromConfig(config);
  o.camera_support_radius = config.getDouble("people.camera_support.radius");
  return o;
}

LaserPeopleTracker::LaserPeopleTracker(const LaserPeopleOptions& options, LegClassifier classifier)
    : detector_(options.detector, std::move(classifier)),
      pairer_(options.pairing),
      tracker_(options.tracker),
      camera_support_radius_(options.camera_support_radius) {}

Result<LaserPeopleTracker> LaserPeopleTracker::create(const LaserPeopleOptions& options) {
  Result<LegClassifier> classifier = loadLegClassifier(options.detector.model_path);
  if (!classifier.isOk()) return classifier.status();
  return LaserPeopleTracker(options, std::move(classifier).value());
}

const PeopleFrame& LaserPeopleTracker::process(const msg::LaserScan& scan,
                                               const Pose2D& frame_in_fixed,
                                               const std::vector<Eigen::Vector2d>& camera_people) {
  frame_.stamp = scan.header.stamp;
  detector_.detect(scan, &frame_.legs, &frame_.weak_legs);
  pairer_.pair(frame_.legs, &people_sensor_);
  const Pose2D sensor_in_fixed = frame_in_fixed.compose(toPose2D(scan.sensor_pose));
  frame_.people = people_sensor_;
  positions_.clear();
  for (PersonDetection& p : frame_.people) {
    p.position = sensor_in_fixed.transformPoint(p.position);
    positions_.push_back(p.position);
  }
  weak_positions_.clear();
  for (LegDetection& leg : frame_.weak_legs) {
    leg.position = sensor_in_fixed.transformPoint(leg.position);
    weak_positions_.push_back(leg.position);
  }
  // Camera support: per camera-seen person without a laser detection near
  // it, the nearest weak leg within the radius counts as that person.
  for (const Eigen::Vector2d& seen : camera_people) {
    if (camera_support_radius_ <= 0.0) break;
    bool detected = false;
    for (const Eigen::Vector2d& p : positions_) {
      detected = detected || (p - seen).norm() <= camera_support_radius_;
    }
    if (detected) continue;
    int best = -1;
    double best_distance = camera_support_radius_;
    for (std::size_t i = 0; i < weak_positions_.size(); ++i) {
      const double d = (weak_positions_[i] - seen).norm();
      if (d <= best_distance) {
        best_distance = d;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) continue;
    positions_.push_back(weak_positions_[static_cast<std::size_t>(best)]);
    weak_positions_.erase(weak_positions_.begin() + best);
  }
  tracker_.update(scan.header.stamp, positions_, weak_positions_);
  frame_.tracks = tracker_.tracks();
  return frame_;
}

}  // namespace attendant::perception
