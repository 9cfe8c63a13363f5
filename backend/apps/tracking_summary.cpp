#include "backend/apps/tracking_summary.h"

#include <algorithm>
#include <cmath>

namespace attendant {
namespace {

// m: a return this close to a person's centre (in range) is on her: her
// legs are up to a stride apart, and her near leg is nearer than her centre.
constexpr double kVisibleBand = 0.35;
constexpr double kPersonRadius = 0.25;  // m, her angular extent seen from the laser

}  // namespace

double TrackingCounts::mota() const {
  if (visible == 0) return 0.0;
  return 1.0 -
         static_cast<double>(misses + false_positives + id_switches) / static_cast<double>(visible);
}

double TrackingCounts::motp() const {
  return matches > 0 ? distance_sum / static_cast<double>(matches) : 0.0;
}

void TrackingSummary::subscribe(Backend& backend, std::vector<Subscription>* subscriptions) {
  subscriptions->push_back(backend.subscribe(
      topics::kGroundTruth,
      [this](const std::shared_ptr<const msg::GroundTruth>& truth) { onTruth(*truth); }));
  subscriptions->push_back(backend.subscribe(
      topics::kPeople,
      [this](const std::shared_ptr<const msg::PeopleTracks>& tracks) { onTracks(tracks); }));
  subscriptions->push_back(backend.subscribe(
      topics::kLaserScan,
      [this](const std::shared_ptr<const msg::LaserScan>& scan) { onScan(scan); }));
  subscriptions->push_back(backend.subscribe(
      topics::kOdometry,
      [this](const std::shared_ptr<const msg::Odometry>& odometry) { onOdometry(*odometry); }));
}

void TrackingSummary::onTracks(std::shared_ptr<const msg::PeopleTracks> tracks) {
  std::lock_guard<std::mutex> lock(mutex_);
  tracks_ = std::move(tracks);
}

void TrackingSummary::onScan(std::shared_ptr<const msg::LaserScan> scan) {
  std::lock_guard<std::mutex> lock(mutex_);
  scan_ = std::move(scan);
}

void TrackingSummary::onOdometry(const msg::Odometry& odometry) {
  std::lock_guard<std::mutex> lock(mutex_);
  odometry_ = odometry.pose;
}

bool TrackingSummary::laserSees(const msg::LaserScan& scan, const Pose2D& robot,
                                const Eigen::Vector2d& person) {
  if (scan.ranges.size() < 2) return false;
  const Pose2D sensor = robot.compose(toPose2D(scan.sensor_pose));
  const Eigen::Vector2d local = sensor.inverse().transformPoint(person);
  const double range = local.norm();
  if (range < 1e-6) return false;
  const double bearing = std::atan2(local.y(), local.x());
  const double half_width = std::atan2(kPersonRadius, range);
  const double step =
      (scan.end_angle - scan.start_angle) / static_cast<double>(scan.ranges.size() - 1);
  const auto beam = [&](double angle) {
    return static_cast<long>(std::lround((angle - scan.start_angle) / step));
  };
  const long last = static_cast<long>(scan.ranges.size()) - 1;
  const long from = std::max(0L, beam(bearing - half_width));
  const long to = std::min(last, beam(bearing + half_width));
  for (long i = from; i <= to; ++i) {
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    if (r > 0.0 && std::isfinite(r) && std::abs(r - range) <= kVisibleBand) return true;
  }
  return false;
}

void TrackingSummary::onTruth(const msg::GroundTruth& truth) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!tracks_ || !scan_ || !odometry_) return;
  const Pose2D robot = toPose2D(truth.robot);
  // The tracks live in odom: the people go there through the robot's two poses.
  const Pose2D odom_from_world = odometry_->compose(robot.inverse());
  std::vector<Eigen::Vector2d> people;
  std::vector<bool> seen;
  for (const msg::GroundTruthPerson& person : truth.people) {
    const Eigen::Vector2d world = person.pose.translation().head<2>();
    people.push_back(odom_from_world.transformPoint(world));
    seen.push_back(laserSees(*scan_, robot, world));
  }
  std::vector<Eigen::Vector2d> estimates;
  std::vector<std::uint32_t> ids;
  for (const msg::TrackedPerson& track : tracks_->people) {
    if (track.id == 0 || !track.confirmed) continue;  // camera-only people, tentative tracks
    estimates.emplace_back(track.x, track.y);
    ids.push_back(track.id);
  }
  std::vector<int> person_to_track;
  perception::matchPoints(estimates, people, kMatchRadius, &person_to_track);
  std::vector<bool> on_someone(estimates.size(), false);
  ++counts_.samples;
  for (std::size_t j = 0; j < people.size(); ++j) {
    const int k = person_to_track[j];
    if (k >= 0) on_someone[static_cast<std::size_t>(k)] = true;
    if (!seen[j]) continue;
    ++counts_.visible;
    const std::uint32_t person_id = truth.people[j].person_id;
    if (k >= 0) {
      ++counts_.matches;
      counts_.distance_sum += (estimates[static_cast<std::size_t>(k)] - people[j]).norm();
      fragmentation_.observe(person_id, ids[static_cast<std::size_t>(k)]);
    } else {
      ++counts_.misses;
      fragmentation_.observe(person_id, 0);
    }
  }
  counts_.false_positives +=
      static_cast<std::size_t>(std::count(on_someone.begin(), on_someone.end(), false));
  counts_.id_switches = fragmentation_.idSwitches();
}

TrackingCounts TrackingSummary::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void TrackingSummary::addTo(nlohmann::json* metrics) const {
  const TrackingCounts c = counts();
  if (c.visible == 0) return;
  auto& m = *metrics;
  m["mota_frac"] = c.mota();
  m["motp_m"] = c.motp();
  m["id_switches_count"] = static_cast<double>(c.id_switches);
  m["tracking_misses_count"] = static_cast<double>(c.misses);
  m["tracking_false_positives_count"] = static_cast<double>(c.false_positives);
  m["tracking_visible_count"] = static_cast<double>(c.visible);
}

}  // namespace attendant
