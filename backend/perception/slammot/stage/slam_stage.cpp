#include "backend/perception/slammot/stage/slam_stage.h"

#include <cmath>

#include "backend/msgs/slam_topics.h"

namespace attendant::perception {

msg::OccupancyMap toOccupancyMap(const OccupancyGrid& grid, Stamp stamp) {
  msg::OccupancyMap map;
  map.header = {stamp, frames::kMap};
  map.resolution = grid.resolution();
  map.origin_x = grid.origin().x();
  map.origin_y = grid.origin().y();
  map.width = static_cast<std::uint32_t>(grid.width());
  map.height = static_cast<std::uint32_t>(grid.height());
  map.cells.resize(static_cast<std::size_t>(grid.width()) * grid.height());
  std::size_t i = 0;
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix, ++i) {
      // Never updated (log-odds 0) is unknown, as map_server writes it.
      map.cells[i] = grid.logOdds(ix, iy) == 0.0f
                         ? std::int8_t{-1}
                         : static_cast<std::int8_t>(std::lround(100.0 * grid.probability(ix, iy)));
    }
  }
  return map;
}

void SlamStage::applyConfig(const Config& config) {
  map_period_ = config.getDouble("slammot.pipeline.map_period");
  match_distance_ = config.getDouble("slammot.pipeline.match_distance");
  match_angle_ = degToRad(config.getDouble("slammot.pipeline.match_angle"));
}

Status SlamStage::connect(StageContext& context) {
  bus_ = &context.bus();
  SlammotOptions options = SlammotOptions::fromConfig(context.config());
  // Its own cell size: a grid map's estimate is biased by up to half a cell
  // (where the first scan's walls fall in their cells), which finer cells
  // cut at a cost in time per matched scan (see the parameter's doc).
  options.grid.resolution = context.config().getDouble("slammot.pipeline.resolution");
  if (Status valid = options.validate(); !valid.isOk()) return valid;
  slammot_.emplace(options);
  applyConfig(context.config());
  scans_ = context.input(topics::kLaserScan, 8);
  odometry_ = context.input(topics::kOdometry, 16);
  people_ = context.input(topics::kPeople, 4);
  return Status::ok();
}

std::vector<Eigen::Vector2d> SlamStage::trackedPeopleInMap() const {
  std::vector<Eigen::Vector2d> out;
  if (!latest_people_) return out;
  for (const auto& person : latest_people_->people) {
    if (!person.confirmed || person.id == 0) continue;  // camera-only people are not in the scan
    out.push_back(map_from_odom_.transformPoint({person.x, person.y}));
  }
  return out;
}

bool SlamStage::movedEnough(const Pose2D& odometry) const {
  if (!matched_odometry_) return true;  // the first scan starts the map
  const Pose2D moved = matched_odometry_->inverse().compose(odometry);
  return moved.position().norm() >= match_distance_ ||
         std::abs(normalizeAngle(moved.yaw)) >= match_angle_;
}

void SlamStage::update(Stamp /*now*/) {
  for (auto& sample : odometry_->drain()) odometry_history_.add(std::move(sample));
  if (auto people = people_->takeLatest()) latest_people_ = std::move(people);
  for (const auto& scan : scans_->drain()) {
    // Interpolated: at 1 m/s the newest sample alone (50 Hz) lags the scan
    // by up to 2 cm, and a match would fold that lag into map <- odom.
    const auto odom = odometry_history_.at(scan->header.stamp);
    if (!odom) continue;
    // The map frame is where the robot started: the first scan is placed at
    // the odometry pose of its time (odom and map coincide at the start).
    if (scans_done_ == 0) slammot_->startMapping(*odom);
    ++scans_done_;
    msg::MapPose pose;
    pose.header = {scan->header.stamp, frames::kMap};
    pose.odometry = *odom;
    if (movedEnough(*odom)) {
      const SlammotResult result = slammot_->processScan(*scan, *odom, trackedPeopleInMap());
      matched_odometry_ = *odom;
      map_from_odom_ = result.pose.compose(odom->inverse());
      pose.matched = result.match.accepted;
      pose.match_score = result.match.score;
    }
    pose.pose = map_from_odom_.compose(*odom);
    pose.scans = scans_done_;
    pose.localising = slammot_->localising();
    bus_->publish(topics::kMapPose, std::move(pose));
    if (!last_map_ || (scan->header.stamp - *last_map_).toSeconds() >= map_period_) {
      last_map_ = scan->header.stamp;
      bus_->publish(topics::kMap, toOccupancyMap(slammot_->map(), scan->header.stamp));
    }
  }
}

}  // namespace attendant::perception
