// Trajectory error metrics against a ground-truth trajectory (Sturm et al.,
// IROS 2012, the TUM RGB-D benchmark): the absolute trajectory error (ATE) on
// positions, with or without a rigid alignment, and the relative pose error
// (RPE) of consecutive pose increments.
#pragma once

#include <cstddef>
#include <vector>

#include "backend/core/geometry.h"

namespace attendant::perception {

struct TrajectoryErrors {
  std::size_t poses = 0;            // pairs compared (the shorter trajectory's length)
  double ate_rmse = 0.0;            // m, after the rigid alignment
  double ate_max = 0.0;             // m, after the rigid alignment
  double ate_unaligned_rmse = 0.0;  // m, in the frames as given
  double rpe_trans_rmse = 0.0;      // m, per step (consecutive poses)
  double rpe_rot_rmse = 0.0;        // rad, per step
};

// Pose i of `estimate` is compared with pose i of `truth`; extra poses of
// the longer one are ignored. The alignment is the rigid 2D transform (Horn
// / Umeyama, no scale) that moves the estimated positions closest to the
// true ones: it removes the arbitrary choice of map frame, not drift.
TrajectoryErrors compareTrajectories(const std::vector<Pose2D>& estimate,
                                     const std::vector<Pose2D>& truth);

// RMSE (m) of the positions after the rigid alignment of `estimate` onto
// `truth`; `aligned` false: no alignment. 0 for empty trajectories.
double absoluteTrajectoryError(const std::vector<Pose2D>& estimate,
                               const std::vector<Pose2D>& truth, bool aligned);

}  // namespace attendant::perception
