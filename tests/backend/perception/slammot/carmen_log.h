// Test-only reader of CARMEN logs (FLASER and ODOM lines, gzip or plain text)
// shared by the slammot tests. Not the project's importer: kept private on
// purpose. The evaluation helpers (noisy odometry, ATE) are the library's
// (backend/perception/slammot/odometry_noise.h, trajectory_error.h), the same
// ones attendant-eval slam uses.
#pragma once

#include <string>
#include <vector>

#include "backend/core/geometry.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/perception/slammot/odometry_noise.h"
#include "backend/perception/slammot/trajectory_error.h"

namespace attendant::perception::testing {

struct CarmenScan {
  double stamp = 0.0;          // s, logger timestamp
  std::vector<double> ranges;  // m
  Pose2D pose;                 // FLASER x y theta (the corrected pose in -corrected logs)
  Pose2D odometry;             // FLASER odom_x odom_y odom_theta
};

// Reads every FLASER line; empty on failure.
std::vector<CarmenScan> readCarmenLog(const std::string& path);

// The scan as a LaserScan in the laser (= base) frame: beams from -90 deg in
// steps of 180 deg / n (the CARMEN front-laser convention).
msg::LaserScan toLaserScan(const CarmenScan& scan);

}  // namespace attendant::perception::testing
