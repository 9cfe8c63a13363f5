#include "backend/apps/eval/slam_evaluation.h"

#include <algorithm>
#include <cstdio>

#include "backend/apps/eval/eval_paths.h"
#include "backend/core/config/config.h"
#include "backend/core/rng.h"
#include "backend/io/importers/carmen_log_reader.h"
#include "backend/perception/slammot/map_io.h"
#include "backend/perception/slammot/odometry_noise.h"
#include "backend/perception/slammot/slammot.h"

namespace attendant {
namespace {

using perception::Slammot;
using perception::SlammotOptions;
using perception::SlammotResult;

std::string number(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

Status checkNoiseFraction(const char* option, double value) {
  if (value >= 0.0 && value < 1.0) return Status::ok();
  return invalidArgument(std::string(option) + " " + number(value) +
                         ": allowed: a fraction in [0, 1) of each odometry step (e.g. 0.05)");
}

Status checkOptions(const SlamEvalOptions& options) {
  if (Status s = checkNoiseFraction("--odom-noise-trans", options.odom_noise_trans); !s.isOk()) {
    return s;
  }
  if (Status s = checkNoiseFraction("--odom-noise-rot", options.odom_noise_rot); !s.isOk()) {
    return s;
  }
  if (options.max_scans < 0) {
    return invalidArgument("--max-scans " + std::to_string(options.max_scans) +
                           ": allowed: an integer >= 1, or 0 for the whole log");
  }
  if (options.map_out) {
    if (Status s = checkOutputPrefix("--map-out", *options.map_out); !s.isOk()) return s;
  }
  return checkInputFile("--carmen", options.carmen, "a CARMEN log (.log or .log.gz)");
}

// The schema defaults with moving-object exclusion off (see the header),
// then the user's files and assignments, which may switch it back on.
Result<Config> slamConfig(const SlamEvalOptions& options) {
  Config config;
  if (Status s = config.set("slammot.detect_moving", "false", "attendant-eval slam"); !s.isOk()) {
    return s;
  }
  for (const std::string& file : options.config_files) {
    if (Status s = config.loadFile(file); !s.isOk()) return s;
  }
  for (const std::string& assignment : options.assignments) {
    if (Status s = config.applyAssignment(assignment); !s.isOk()) return s;
  }
  return config;
}

// The scan with the laser's mounting in the robot frame (identity when the
// log's laser and robot poses coincide, as in the Radish logs).
msg::LaserScan scanInRobotFrame(const io::CarmenLaser& laser) {
  msg::LaserScan scan = laser.toLaserScan();
  scan.sensor_pose = laser.robot_pose.inverse().compose(laser.laser_pose).toIsometry();
  return scan;
}

}  // namespace

Result<SlamEvalResult> evaluateSlam(const SlamEvalOptions& options) {
  if (Status s = checkOptions(options); !s.isOk()) return s;
  Result<Config> config = slamConfig(options);
  if (!config.isOk()) return config.status();
  const SlammotOptions slam_options = SlammotOptions::fromConfig(config.value());
  if (Status s = slam_options.validate(); !s.isOk()) return s;

  Result<io::CarmenLog> log = io::CarmenLogReader::readFile(options.carmen);
  if (!log.isOk()) return log.status();
  if (log->lasers.size() < 2) {
    return invalidArgument("--carmen '" + options.carmen +
                           "': " + std::to_string(log->lasers.size()) +
                           " FLASER lines; allowed: a CARMEN laser log with at least 2 scans");
  }
  std::size_t n = log->lasers.size();
  if (options.max_scans > 0) n = std::min(n, static_cast<std::size_t>(options.max_scans));

  std::vector<Pose2D> truth;
  truth.reserve(n);
  for (std::size_t i = 0; i < n; ++i) truth.push_back(log->lasers[i].robot_pose);
  Rng rng(options.seed);
  const std::vector<Pose2D> odometry =
      perception::noisyOdometry(truth, options.odom_noise_trans, options.odom_noise_rot, rng);

  SlamEvalResult result;
  result.log = options.carmen;
  result.scans = n;
  result.odom_noise_trans = options.odom_noise_trans;
  result.odom_noise_rot = options.odom_noise_rot;
  result.seed = options.seed;
  result.detect_moving = slam_options.detect_moving;
  Slammot slam(slam_options);
  slam.startMapping(truth.front());
  std::vector<Pose2D> estimate;
  estimate.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SlammotResult r = slam.processScan(scanInRobotFrame(log->lasers[i]), odometry[i]);
    if (i > 0 && !r.match.accepted) ++result.rejected_matches;
    estimate.push_back(r.pose);
  }
  result.slam = perception::compareTrajectories(estimate, truth);
  result.odometry = perception::compareTrajectories(odometry, truth);
  result.map_width = slam.map().width();
  result.map_height = slam.map().height();
  result.map_resolution = slam.map().resolution();
  if (options.map_out) {
    const std::string yaml = *options.map_out + ".yaml";
    if (Status s = perception::saveMap(slam.map(), yaml); !s.isOk()) {
      return invalidArgument("--map-out '" + *options.map_out + "': " + s.message());
    }
    result.map_yaml = yaml;
    result.map_pgm = *options.map_out + ".pgm";
  }
  return result;
}

namespace {

nlohmann::json errorsToJson(const perception::TrajectoryErrors& e) {
  return {{"ate_rmse_m", e.ate_rmse},
          {"ate_max_m", e.ate_max},
          {"ate_unaligned_rmse_m", e.ate_unaligned_rmse},
          {"rpe_trans_rmse_m", e.rpe_trans_rmse},
          {"rpe_rot_rmse_deg", radToDeg(e.rpe_rot_rmse)}};
}

std::string errorsToText(const perception::TrajectoryErrors& e) {
  char text[256];
  std::snprintf(text, sizeof(text),
                "ATE RMSE %.4f m (max %.4f m, unaligned %.4f m), RPE %.4f m / %.3f deg per step",
                e.ate_rmse, e.ate_max, e.ate_unaligned_rmse, e.rpe_trans_rmse,
                radToDeg(e.rpe_rot_rmse));
  return text;
}

}  // namespace

nlohmann::json slamToJson(const SlamEvalResult& result) {
  nlohmann::json j = errorsToJson(result.slam);
  j["log"] = result.log;
  j["scans"] = result.scans;
  j["odom_noise_trans"] = result.odom_noise_trans;
  j["odom_noise_rot"] = result.odom_noise_rot;
  j["seed"] = result.seed;
  j["detect_moving"] = result.detect_moving;
  j["rejected_matches"] = result.rejected_matches;
  j["odometry"] = errorsToJson(result.odometry);
  if (result.map_yaml) {
    j["map"] = {{"yaml", *result.map_yaml},
                {"pgm", *result.map_pgm},
                {"width", result.map_width},
                {"height", result.map_height},
                {"resolution_m", result.map_resolution}};
  } else {
    j["map"] = nullptr;
  }
  return j;
}

std::string slamToText(const SlamEvalResult& result) {
  std::string text = result.log + ": " + std::to_string(result.scans) + " scans, odometry noise " +
                     number(result.odom_noise_trans) + " / " + number(result.odom_noise_rot) +
                     ", seed " + std::to_string(result.seed) +
                     "\n  SLAM:     " + errorsToText(result.slam) + ", " +
                     std::to_string(result.rejected_matches) + " rejected matches\n" +
                     "  odometry: " + errorsToText(result.odometry) + "\n";
  if (result.map_yaml) {
    text += "  map " + std::to_string(result.map_width) + " x " +
            std::to_string(result.map_height) + " cells at " + number(result.map_resolution) +
            " m: " + *result.map_yaml + ", " + *result.map_pgm + "\n";
  }
  return text;
}

}  // namespace attendant
