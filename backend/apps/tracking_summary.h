// The people tracker's part of --summary-json: CLEAR MOT (Bernardin and
// Stiefelhagen 2008) of the confirmed laser tracks against the simulator's
// ground truth, scored at every ground-truth sample.
//
// A person counts only while the laser can see her: some return of the
// newest scan lies within kVisibleBand of her, in her angular extent (a
// person behind a wall, out of range or behind the robot is not one the
// tracker could find). A track on a person the laser cannot see (coasting
// through an occlusion) is neither a hit nor a false positive, and an id
// switch is a change of the track id on a person between two times she was
// seen and matched, so coasting through an occlusion with the same id costs
// nothing and coming out with a new one costs a switch.
//   MOTA = 1 - (misses + false positives + id switches) / visible people,
//   MOTP = mean distance of the matched pairs (m).
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/following_msgs.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/perception/people/people_evaluation.h"
#include "backend/runtime/backend.h"

namespace attendant {

struct TrackingCounts {
  std::size_t samples = 0;          // ground-truth samples scored
  std::size_t visible = 0;          // visible people summed over the samples
  std::size_t matches = 0;          // visible people with a track within the match radius
  std::size_t misses = 0;           // visible people without one
  std::size_t false_positives = 0;  // confirmed tracks on nobody
  std::size_t id_switches = 0;
  double distance_sum = 0.0;  // m, over the matches

  double mota() const;
  double motp() const;  // m; 0 without matches
};

// Thread-safe: bus callbacks may arrive on backend threads.
class TrackingSummary {
 public:
  // m: a track this close to a person is on her (CLEAR MOT's threshold).
  static constexpr double kMatchRadius = 0.5;

  // Subscribes to /ground_truth, /perception/people, /laser/scan and /odom.
  void subscribe(Backend& backend, std::vector<Subscription>* subscriptions);
  void onTruth(const msg::GroundTruth& truth);
  void onTracks(std::shared_ptr<const msg::PeopleTracks> tracks);
  void onScan(std::shared_ptr<const msg::LaserScan> scan);
  void onOdometry(const msg::Odometry& odometry);

  TrackingCounts counts() const;
  // Adds mota_frac, motp_m, id_switches_count and the counts behind them;
  // nothing when no person was ever visible.
  void addTo(nlohmann::json* metrics) const;

  // Whether `scan`, taken with the robot at `robot` (world), has a return
  // on a person standing at `person` (world).
  static bool laserSees(const msg::LaserScan& scan, const Pose2D& robot,
                        const Eigen::Vector2d& person);

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const msg::PeopleTracks> tracks_;
  std::shared_ptr<const msg::LaserScan> scan_;
  std::optional<Pose2D> odometry_;
  TrackingCounts counts_;
  perception::TrackFragmentation fragmentation_;
};

}  // namespace attendant
