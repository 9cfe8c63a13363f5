#include "backend/perception/people/stage/people_tracking_stage.h"

#include <algorithm>
#include <cmath>

namespace attendant::perception {
namespace {

constexpr double kUnassigned = 1e6;  // cost of a gated-out pair
// s: camera-only people older than this (relative to a scan) no longer
// support that scan's weak legs (two camera frames at 15 Hz and some margin).
constexpr double kCameraSupportMaxAge = 0.2;

// Track quality in [0, 1]: grows with the hits, falls while coasting.
double confidence(const PersonTrack& track, Stamp now, const PeopleTrackerOptions& options) {
  const double hits = std::min(1.0, track.hits / (2.0 * std::max(1, options.confirm_hits)));
  const double coast = track.coasting() ? (now - track.last_seen).toSeconds() : 0.0;
  const double fade = std::max(0.0, 1.0 - coast / std::max(1e-3, options.confirmed_max_coast));
  return hits * fade;
}

}  // namespace

PeopleTrackingStage::PeopleTrackingStage() = default;
PeopleTrackingStage::~PeopleTrackingStage() = default;

void PeopleTrackingStage::applyConfig(const Config& config) {
  association_distance_ = config.getDouble("following.association.max_distance");
}

Status PeopleTrackingStage::connect(StageContext& context) {
  bus_ = &context.bus();
  auto tracker = LaserPeopleTracker::create(LaserPeopleOptions::fromConfig(context.config()));
  if (!tracker.isOk()) return tracker.status();
  tracker_.emplace(std::move(tracker).value());
  mount_ = CameraMountOptions::fromConfig(context.config());
  applyConfig(context.config());
  scans_ = context.input(topics::kLaserScan, 8);
  odometry_ = context.input(topics::kOdometry, 16);
  skeletons_ = context.input(topics::kSkeletons, 8);
  follow_ = context.input(topics::kFollowState, 4);
  return Status::ok();
}

void PeopleTrackingStage::associate(const msg::Skeletons& skeletons) {
  track_body_.clear();
  camera_only_.clear();
  supported_.clear();
  camera_only_stamp_ = skeletons.header.stamp;
  const auto odom = odometry_history_.latestNotAfter(skeletons.header.stamp);
  if (!odom) return;
  const Eigen::Isometry3d base_from_optical = mount_.baseFromOptical();
  std::vector<std::uint32_t> bodies;
  std::vector<Eigen::Vector2d> hips;
  for (const auto& body : skeletons.bodies) {
    if (body.stateOf(msg::Joint::kHipCenter) == msg::JointState::kNotTracked) continue;
    const Eigen::Vector3d base = base_from_optical * body.at(msg::Joint::kHipCenter);
    bodies.push_back(body.body_id);
    hips.push_back(odom->transformPoint({base.x(), base.y()}));
  }
  std::vector<const PersonTrack*> tracks;
  for (const auto& track : tracker_->tracker().tracks()) {
    if (track.confirmed) tracks.push_back(&track);
  }
  std::vector<bool> matched(bodies.size(), false);
  if (!bodies.empty() && !tracks.empty()) {
    Eigen::MatrixXd cost(bodies.size(), tracks.size());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      for (std::size_t j = 0; j < tracks.size(); ++j) {
        const double d = (hips[i] - tracks[j]->position()).norm();
        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            d <= association_distance_ ? d : kUnassigned;
      }
    }
    // A skeleton may stay without a track at the cost of a pair at the gate
    // (association_distance_), so the nearest pairs are made: a full
    // matching would give a skeleton a farther track so that another
    // skeleton could have its near one.
    const Eigen::VectorXd miss =
        Eigen::VectorXd::Constant(static_cast<Eigen::Index>(bodies.size()), association_distance_);
    std::vector<int> row_to_col;
    solver_.solveWithMisses(cost, miss, &row_to_col);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const int j = row_to_col[i];
      if (j < 0 || cost(static_cast<Eigen::Index>(i), j) >= kUnassigned) continue;
      const std::uint32_t track_id = tracks[static_cast<std::size_t>(j)]->id;
      track_body_[track_id] = bodies[i];
      matched[i] = true;
      // Applied after the assignment, which reads the tracks it matched.
      supported_.emplace_back(track_id, hips[i]);
    }
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!matched[i]) camera_only_[bodies[i]] = hips[i];
  }
  for (const auto& [id, hip] : supported_) {
    tracker_->correctByCamera(id, skeletons.header.stamp, hip);
  }
}

void PeopleTrackingStage::publish(Stamp stamp) {
  msg::PeopleTracks out;
  out.header = {stamp, frames::kOdom};
  const PeopleTrackerOptions& options = tracker_->tracker().options();
  for (const auto& track : tracker_->tracker().tracks()) {
    msg::TrackedPerson person;
    person.id = track.id;
    person.x = track.position().x();
    person.y = track.position().y();
    person.vx = track.velocity().x();
    person.vy = track.velocity().y();
    const auto& p = track.filter.covariance();
    person.cov_xx = p(0, 0);
    person.cov_xy = p(0, 1);
    person.cov_yy = p(1, 1);
    person.confidence = confidence(track, stamp, options);
    person.confirmed = track.confirmed;
    person.coasting = track.coasting();
    const auto body = track_body_.find(track.id);
    person.skeleton_body_id = body != track_body_.end() ? body->second : 0;
    person.source = person.skeleton_body_id != 0 ? msg::TrackedPerson::Source::kFused
                                                 : msg::TrackedPerson::Source::kLaser;
    person.is_user = user_track_ != 0 && track.id == user_track_;
    out.people.push_back(person);
  }
  for (const auto& [body, position] : camera_only_) {
    msg::TrackedPerson person;
    person.x = position.x();
    person.y = position.y();
    person.source = msg::TrackedPerson::Source::kCamera;
    person.skeleton_body_id = body;
    person.confidence = 0.5;
    out.people.push_back(person);
  }
  out.user_track_id = user_track_;
  bus_->publish(topics::kPeople, std::move(out));
}

void PeopleTrackingStage::update(Stamp /*now*/) {
  for (auto& sample : odometry_->drain()) odometry_history_.add(std::move(sample));
  if (auto follow = follow_->takeLatest()) user_track_ = follow->target_track_id;
  for (const auto& scan : scans_->drain()) {
    const auto odom = odometry_history_.latestNotAfter(scan->header.stamp);
    if (!odom) continue;
    // The camera sees people the laser has no track for: their weak legs may
    // start one (LaserPeopleOptions::camera_support_radius).
    std::vector<Eigen::Vector2d> camera_people;
    if (std::abs((scan->header.stamp - camera_only_stamp_).toSeconds()) <= kCameraSupportMaxAge) {
      for (const auto& [body, position] : camera_only_) camera_people.push_back(position);
    }
    tracker_->process(*scan, *odom, camera_people);
    publish(scan->header.stamp);
  }
  for (const auto& skeletons : skeletons_->drain()) {
    associate(*skeletons);
    publish(skeletons->header.stamp);
  }
}

}  // namespace attendant::perception
