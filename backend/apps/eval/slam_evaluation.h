// attendant-eval slam: occupancy-grid mapping (Slammot in mapping mode: scan
// matching on the odometry prior, backend/perception/slammot) over a CARMEN
// log, compared with the log's corrected poses.
//
// The Radish "-corrected" logs carry the corrected poses in the odometry
// fields too, so raw odometry is simulated: the corrected increments with
// seeded Gaussian noise (odometry_noise.h). Mapping starts at the first
// corrected pose; errors are trajectory_error.h's (ATE after the rigid
// alignment, RPE per scan step). The same seed gives the same odometry, so
// `--seed 20260314 --odom-noise-trans 0.10` reproduces the slammot
// evaluation tests' odometry.
//
// Moving-object exclusion (slammot.detect_moving) is off unless a config
// file or --set turns it on, as in the slammot evaluation tests: these are
// recordings of static buildings, so the figures measure the mapping alone.
// On the Intel log (5 % / 3 % noise, seeds 1-8) turning it on gives ATE
// 0.043-0.076 m against 0.043-0.089 m off (tests/backend/apps).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/status.h"
#include "backend/perception/slammot/trajectory_error.h"

namespace attendant {

struct SlamEvalOptions {
  std::string carmen;                  // CARMEN log, plain or gzip
  double odom_noise_trans = 0.05;      // sigma per step as a fraction of the step length, [0, 1)
  double odom_noise_rot = 0.03;        // sigma per step as a fraction of the step rotation, [0, 1)
  std::uint64_t seed = 1;              // of the odometry noise
  long long max_scans = 0;             // the first N scans; 0: the whole log
  std::optional<std::string> map_out;  // writes <prefix>.yaml and <prefix>.pgm
  std::vector<std::string> config_files;  // slammot.* overrides
  std::vector<std::string> assignments;   // "key=value"
};

struct SlamEvalResult {
  std::string log;
  std::size_t scans = 0;
  double odom_noise_trans = 0.0;
  double odom_noise_rot = 0.0;
  std::uint64_t seed = 0;
  bool detect_moving = false;             // slammot.detect_moving in force
  perception::TrajectoryErrors slam;      // mapping estimate vs corrected poses
  perception::TrajectoryErrors odometry;  // the noisy odometry alone, for reference
  std::size_t rejected_matches = 0;       // scans after the first whose match was rejected
  std::optional<std::string> map_yaml;    // written map files
  std::optional<std::string> map_pgm;
  int map_width = 0;  // cells
  int map_height = 0;
  double map_resolution = 0.0;  // m per cell
};

// Input errors (missing or foreign log, noise outside [0, 1), bad
// --max-scans, an output folder that does not exist, bad config) come back
// as kNotFound / kInvalidArgument / kDataLoss naming what was wrong and
// what is allowed; they are found before the mapping runs.
Result<SlamEvalResult> evaluateSlam(const SlamEvalOptions& options);

// {"log", "scans", "odom_noise_trans", "odom_noise_rot", "seed", "ate_rmse_m",
//  "ate_max_m", "ate_unaligned_rmse_m", "rpe_trans_rmse_m", "rpe_rot_rmse_deg",
//  "detect_moving", "rejected_matches", "odometry": {the same errors of the noisy odometry},
//  "map": null or {"yaml", "pgm", "width", "height", "resolution_m"}}.
nlohmann::json slamToJson(const SlamEvalResult& result);
std::string slamToText(const SlamEvalResult& result);

}  // namespace attendant
