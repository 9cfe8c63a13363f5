// Simulated wheel odometry from a ground-truth trajectory, for evaluating
// mapping on logs whose odometry is already corrected (the Radish
// "-corrected" CARMEN logs carry the corrected poses in the odometry fields).
#pragma once

#include <vector>

#include "backend/core/geometry.h"
#include "backend/core/rng.h"

namespace attendant::perception {

// Odometry built by composing the ground-truth increments with Gaussian
// noise: per step, sigma = translation_fraction * |dt| on x and y (m) and
// rotation_fraction * |dyaw| on yaw (rad), both in the previous pose's frame.
// The first pose is the first true pose. Fractions >= 0.
std::vector<Pose2D> noisyOdometry(const std::vector<Pose2D>& truth, double translation_fraction,
                                  double rotation_fraction, Rng& rng);

}  // namespace attendant::perception
