#include "backend/perception/slammot/slammot.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace attendant::perception {

PriorSigma OdometryNoiseModel::of(const Pose2D& increment) const {
  return {std::hypot(min_xy, trans * std::hypot(increment.x, increment.y)),
          std::hypot(min_yaw, rot * std::abs(normalizeAngle(increment.yaw)))};
}

SlammotOptions SlammotOptions::fromConfig(const Config& config) {
  SlammotOptions o;
  o.grid.resolution = config.getDouble("slammot.resolution");
  o.grid.log_odds_hit = config.getDouble("slammot.log_odds_hit");
  o.grid.log_odds_miss = config.getDouble("slammot.log_odds_miss");
  o.grid.log_odds_min = config.getDouble("slammot.log_odds_min");
  o.grid.log_odds_max = config.getDouble("slammot.log_odds_max");
  o.grid.occupied_thresh = config.getDouble("slammot.occupied_thresh");
  o.grid.free_thresh = config.getDouble("slammot.free_thresh");
  o.grid.max_range = config.getDouble("slammot.max_range");
  o.grid.min_range = config.getDouble("slammot.min_range");
  o.matcher.linear_window = config.getDouble("slammot.linear_window");
  o.matcher.angular_window = config.getDouble("slammot.angular_window");
  o.matcher.angular_step = config.getDouble("slammot.angular_step");
  o.matcher.point_spacing = config.getDouble("slammot.point_spacing");
  o.matcher.window_sigmas = config.getDouble("slammot.window_sigmas");
  o.matcher.point_weight = config.getDouble("slammot.point_weight");
  o.odometry.trans = config.getDouble("slammot.odometry_sigma_trans");
  o.odometry.rot = config.getDouble("slammot.odometry_sigma_rot");
  o.odometry.min_xy = config.getDouble("slammot.odometry_sigma_min_xy");
  o.odometry.min_yaw = config.getDouble("slammot.odometry_sigma_min_yaw");
  o.matcher.gauss_newton_iterations =
      static_cast<int>(config.getInt("slammot.gauss_newton_iterations"));
  o.matcher.min_score = config.getDouble("slammot.min_score");
  o.moving.free_log_odds = config.getDouble("slammot.moving_free_log_odds");
  o.moving.clearance = config.getDouble("slammot.moving_clearance");
  o.moving.segment_gap = config.getDouble("slammot.moving_segment_gap");
  o.moving.max_size = config.getDouble("slammot.moving_max_size");
  o.field_sigma = config.getDouble("slammot.field_sigma");
  o.field_block = static_cast<int>(config.getInt("slammot.field_block"));
  o.field_radius = config.getDouble("slammot.field_radius");
  o.detect_moving = config.getBool("slammot.detect_moving");
  o.people_clearance = config.getDouble("slammot.people_clearance");
  return o;
}

Status SlammotOptions::validate() const {
  if (grid.resolution <= 0.0) return invalidArgument("slammot.resolution must be > 0");
  if (grid.log_odds_min >= 0.0 || grid.log_odds_max <= 0.0) {
    return invalidArgument("slammot: log_odds_min must be < 0 < log_odds_max");
  }
  if (!(grid.free_thresh < 0.5 && grid.occupied_thresh > 0.5)) {
    return invalidArgument("slammot: free_thresh < 0.5 < occupied_thresh required");
  }
  if (grid.min_range >= grid.max_range) return invalidArgument("slammot: min_range >= max_range");
  if (moving.free_log_odds < grid.log_odds_min) {
    return invalidArgument("slammot.moving_free_log_odds is below log_odds_min: never reached");
  }
  if (field_block < 1 || field_sigma <= 0.0) return invalidArgument("slammot: bad field options");
  if (odometry.min_xy <= 0.0 || odometry.min_yaw <= 0.0) {
    return invalidArgument("slammot: odometry_sigma_min_xy and _min_yaw must be > 0");
  }
  if (matcher.window_sigmas <= 0.0 || matcher.point_weight <= 0.0) {
    return invalidArgument("slammot: window_sigmas and point_weight must be > 0");
  }
  return Status::ok();
}

Slammot::Slammot(const SlammotOptions& options)
    : options_(options), map_(options.grid), matcher_(options.matcher), detector_(options.moving) {}

void Slammot::startMapping(const Pose2D& initial_pose) {
  map_ = OccupancyGrid(options_.grid);
  field_ = LikelihoodField();
  pose_ = initial_pose;
  last_odometry_.reset();
  pending_var_xy_ = pending_var_yaw_ = 0.0;
  localising_ = false;
}

void Slammot::startLocalisation(OccupancyGrid map, const Pose2D& initial_pose) {
  map_ = std::move(map);
  field_.build(map_, options_.field_sigma, options_.field_block);
  pose_ = initial_pose;
  last_odometry_.reset();
  pending_var_xy_ = pending_var_yaw_ = 0.0;
  localising_ = true;
}

void Slammot::buildLocalField(const std::vector<Eigen::Vector2d>& points, const Pose2D& predicted,
                              const PriorSigma& sigma) {
  // Only the cells the search can reach: every point moved by at most the
  // linear window plus the angular window times its range, plus the field's
  // reach (4 sigma) and the max-pooled block; within field_radius.
  const SearchWindow half = matcher_.window(sigma, map_.resolution());
  const double reach = 4.0 * options_.field_sigma + options_.field_block * map_.resolution();
  Eigen::Vector2d lo = predicted.position();
  Eigen::Vector2d hi = lo;
  for (const auto& p : points) {
    const Eigen::Vector2d w = predicted.transformPoint(p);
    const double m = half.linear + half.angular * (w - predicted.position()).norm() + reach;
    lo = lo.cwiseMin(w - Eigen::Vector2d(m, m));
    hi = hi.cwiseMax(w + Eigen::Vector2d(m, m));
  }
  const Eigen::Vector2d r(options_.field_radius, options_.field_radius);
  field_.build(map_, options_.field_sigma, options_.field_block,
               lo.cwiseMax(predicted.position() - r), hi.cwiseMin(predicted.position() + r));
}

std::vector<int> Slammot::withoutPeople(const std::vector<Eigen::Vector2d>& points,
                                        const std::vector<int>& beams, SlammotResult& result,
                                        const std::vector<Eigen::Vector2d>& tracked_people) const {
  std::vector<int> no_hit = result.moving.beams;
  if (tracked_people.empty() || options_.people_clearance <= 0.0) return no_hit;
  const double clearance_sq = options_.people_clearance * options_.people_clearance;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d at = result.pose.transformPoint(points[i]);
    for (const Eigen::Vector2d& person : tracked_people) {
      if ((at - person).squaredNorm() <= clearance_sq) {
        no_hit.push_back(beams[i]);
        ++result.people_returns;
        break;
      }
    }
  }
  std::sort(no_hit.begin(), no_hit.end());
  no_hit.erase(std::unique(no_hit.begin(), no_hit.end()), no_hit.end());
  return no_hit;
}

SlammotResult Slammot::processScan(const msg::LaserScan& scan, const Pose2D& odometry,
                                   const std::vector<Eigen::Vector2d>& tracked_people) {
  SlammotResult out;
  // Predict with the odometry increment expressed in the previous base frame.
  const Pose2D increment = last_odometry_ ? last_odometry_->inverse().compose(odometry) : Pose2D{};
  Pose2D predicted = pose_.compose(increment);
  predicted.yaw = normalizeAngle(predicted.yaw);
  const PriorSigma step = options_.odometry.of(increment);
  pending_var_xy_ += step.xy * step.xy;
  pending_var_yaw_ += step.yaw * step.yaw;
  const PriorSigma sigma{std::sqrt(pending_var_xy_), std::sqrt(pending_var_yaw_)};
  last_odometry_ = odometry;
  out.predicted = predicted;
  out.pose = predicted;

  std::vector<int> beams;
  const std::vector<Eigen::Vector2d> points =
      scanToPoints(scan, options_.grid.min_range, options_.grid.max_range, &beams);
  const bool have_map = !map_.empty();
  if (have_map) {
    if (!localising_) buildLocalField(points, predicted, sigma);
    out.match = matcher_.match(field_, points, predicted, sigma);
    if (out.match.accepted) {
      out.pose = out.match.pose;
      pending_var_xy_ = pending_var_yaw_ = 0.0;
    }
  }
  pose_ = out.pose;
  if (have_map && options_.detect_moving) {
    out.moving = detector_.detect(map_, points, beams, out.pose);
  }
  // Only a well matched (or the first) scan goes into the map, without the
  // returns of moving objects.
  if (!localising_ && (!have_map || out.match.accepted)) {
    map_.integrateScan(scan, out.pose, withoutPeople(points, beams, out, tracked_people));
  }
  if (!have_map) pending_var_xy_ = pending_var_yaw_ = 0.0;  // the first pose is given
  return out;
}

}  // namespace attendant::perception
