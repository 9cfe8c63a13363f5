#include "backend/apps/eval/laser_eval_commands.h"

#include <CLI/CLI.hpp>

#include <iostream>

#include "backend/apps/eval/eval_status.h"

namespace attendant {
namespace {

constexpr int kExitOk = kEvalExitOk;
constexpr int kExitInternal = kEvalExitInternal;
constexpr int kExitUsage = kEvalExitUsage;

int fail(const Status& status) { return evalFailure(status); }

template <typename T>
int print(const Result<T>& result, bool json, nlohmann::json (*to_json)(const T&),
          std::string (*to_text)(const T&)) {
  if (!result.isOk()) return fail(result.status());
  if (json) {
    std::cout << to_json(result.value()).dump(2) << "\n";
  } else {
    std::cout << to_text(result.value());
  }
  return kExitOk;
}

void addConfig(CLI::App* command, std::vector<std::string>* files,
               std::vector<std::string>* assignments) {
  command->add_option("--config", *files, "Config YAML overriding the defaults; may repeat");
  command->add_option("--set", *assignments, "Override one parameter: key=value; may repeat");
}

}  // namespace

LaserEvalCommands::LaserEvalCommands(CLI::App& app) {
  legs_ = app.add_subcommand(
      "legs", "Laser leg detection on a ROS 1 bag, scored against its PoseArray annotation");
  legs_->add_option("--bag", legs_options_.bag, "ROS 1 bag with sensor_msgs/LaserScan")->required();
  legs_->add_option("--scan-topic", legs_options_.scan_topic,
                    "LaserScan topic (default /training_scan if present, else /scan)");
  legs_->add_option("--truth-topic", legs_options_.truth_topic,
                    "geometry_msgs/PoseArray of the true leg positions (default "
                    "/leg_cluster_positions if present, else none: every detection is false)");
  legs_
      ->add_option("--match-radius", legs_options_.match_radius,
                   "m, largest detection to annotation distance of a match (> 0)")
      ->capture_default_str();
  legs_->add_flag("--json", json_, "Print the result as JSON on stdout");
  addConfig(legs_, &legs_options_.config_files, &legs_options_.assignments);

  slam_ = app.add_subcommand(
      "slam", "Mapping on a corrected CARMEN log from noisy odometry, vs the corrected poses");
  slam_->add_option("--carmen", slam_options_.carmen, "CARMEN log (.log or .log.gz)")->required();
  slam_
      ->add_option("--odom-noise-trans", slam_options_.odom_noise_trans,
                   "Odometry noise sigma per step, fraction of the step length, [0, 1)")
      ->capture_default_str();
  slam_
      ->add_option("--odom-noise-rot", slam_options_.odom_noise_rot,
                   "Odometry noise sigma per step, fraction of the step rotation, [0, 1)")
      ->capture_default_str();
  slam_->add_option("--seed", slam_options_.seed, "Seed of the odometry noise")
      ->capture_default_str();
  slam_
      ->add_option("--max-scans", slam_options_.max_scans,
                   "Use only the first N scans (0: the whole log)")
      ->capture_default_str();
  slam_->add_option("--map-out", slam_options_.map_out,
                    "Write the map as PATH_PREFIX.yaml + PATH_PREFIX.pgm (ROS map_server)");
  slam_->add_flag("--json", json_, "Print the result as JSON on stdout");
  addConfig(slam_, &slam_options_.config_files, &slam_options_.assignments);
}

bool LaserEvalCommands::chosen() const { return legs_->parsed() || slam_->parsed(); }

int LaserEvalCommands::run() const {
  if (legs_->parsed()) return print(evaluateLegs(legs_options_), json_, legsToJson, legsToText);
  return print(evaluateSlam(slam_options_), json_, slamToJson, slamToText);
}

}  // namespace attendant
