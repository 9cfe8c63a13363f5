// The last odometry samples a stage has received, to look up the robot's
// odometry pose at the stamp of another sensor's message (laser scans and
// camera frames are not in step with the 50 Hz odometry).
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>

#include "backend/core/geometry.h"
#include "backend/core/time.h"
#include "backend/msgs/sensor_msgs.h"

namespace attendant {

// Not thread-safe: one per stage.
class OdometryHistory {
 public:
  // 64 samples: about 1.3 s at 50 Hz.
  explicit OdometryHistory(std::size_t capacity = 64) : capacity_(capacity) {}

  void add(std::shared_ptr<const msg::Odometry> sample);
  bool empty() const { return samples_.empty(); }

  // The newest sample not after `stamp` (at most one odometry period old),
  // the oldest if all are newer; nullopt with no samples.
  std::optional<Pose2D> latestNotAfter(Stamp stamp) const;
  // The pose at `stamp`: interpolated between the samples either side, or
  // carried forward from the newest with its velocity when the next has not
  // arrived yet; the oldest if all are newer; nullopt with no samples.
  std::optional<Pose2D> at(Stamp stamp) const;

 private:
  std::size_t capacity_;
  std::deque<std::shared_ptr<const msg::Odometry>> samples_;  // in arrival (= stamp) order
};

}  // namespace attendant
