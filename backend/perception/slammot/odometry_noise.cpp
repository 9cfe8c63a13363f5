#include "backend/perception/slammot/odometry_noise.h"

#include <cmath>

namespace attendant::perception {

std::vector<Pose2D> noisyOdometry(const std::vector<Pose2D>& truth, double translation_fraction,
                                  double rotation_fraction, Rng& rng) {
  std::vector<Pose2D> out;
  if (truth.empty()) return out;
  out.reserve(truth.size());
  out.push_back(truth.front());
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const Pose2D d = truth[i - 1].inverse().compose(truth[i]);
    const double trans = std::hypot(d.x, d.y);
    const double rot = std::abs(normalizeAngle(d.yaw));
    const Pose2D noisy{d.x + rng.normal(0.0, translation_fraction * trans),
                       d.y + rng.normal(0.0, translation_fraction * trans),
                       d.yaw + rng.normal(0.0, rotation_fraction * rot)};
    Pose2D next = out.back().compose(noisy);
    next.yaw = normalizeAngle(next.yaw);
    out.push_back(next);
  }
  return out;
}

}  // namespace attendant::perception
