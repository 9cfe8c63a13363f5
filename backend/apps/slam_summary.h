// SLAMMOT's part of --summary-json: how far the pipeline's map pose
// (/slam/pose) and the odometry it started from were from the true robot
// pose over the run. The truth is interpolated to each scan's stamp (the
// laser and the ground truth run at different rates), and the map frame is
// tied to the world by the first pose, so a drifting map shows as error.
#pragma once

#include <nlohmann/json.hpp>

#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "backend/msgs/slam_msgs.h"
#include "backend/runtime/backend.h"

namespace attendant {

struct SlamErrors {
  std::size_t poses = 0;
  std::size_t matched = 0;  // scans matched and accepted
  double ate_rmse_m = 0.0;  // map pose against the truth
  double ate_max_m = 0.0;
  double odometry_ate_rmse_m = 0.0;  // the odometry against the truth, the same way
};

// Thread-safe: bus callbacks may arrive on backend threads.
class SlamSummary {
 public:
  // Subscribes to /slam/pose and /ground_truth.
  void subscribe(Backend& backend, std::vector<Subscription>* subscriptions);
  void onTruth(Stamp stamp, const Pose2D& robot);
  void onMapPose(const msg::MapPose& pose);
  SlamErrors errors() const;
  // Adds slam_* metrics; nothing when no map pose came with a truth.
  void addTo(nlohmann::json* metrics) const;

 private:
  struct StampedPose {
    Stamp stamp;
    Pose2D pose;
  };
  static constexpr std::size_t kTruthHistory = 64;  // about 2 s at 30 Hz
  void pairWaiting();                               // with mutex_ held
  // Scores one scan's pose against the truth at its stamp (mutex_ held).
  void add(const msg::MapPose& estimate, const Pose2D& truth);

  mutable std::mutex mutex_;
  std::deque<StampedPose> truths_;
  std::vector<msg::MapPose> waiting_;  // not yet bracketed by two truths
  // map <- world and odom <- world, tied at the first scored pose.
  std::optional<Pose2D> map_from_world_;
  Pose2D odom_from_world_;
  SlamErrors sums_;  // ate_rmse_m / odometry_ate_rmse_m hold sums of squares here
};

}  // namespace attendant
