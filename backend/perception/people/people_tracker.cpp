#include "backend/perception/people/people_tracker.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "backend/core/config/config.h"

namespace attendant::perception {

namespace {

// Cost of a gated-out pair: larger than any feasible cost (feasible costs are
// bounded by the gate plus ln det S of a metre-scale covariance).
constexpr double kInfeasible = 1e6;

}  // namespace

PeopleTrackerOptions PeopleTrackerOptions::fromConfig(const Config& config) {
  PeopleTrackerOptions o;
  o.process_noise = config.getDouble("people.tracker.process_noise");
  o.measurement_sigma = config.getDouble("people.tracker.measurement_sigma");
  o.initial_velocity_sigma = config.getDouble("people.tracker.initial_velocity_sigma");
  o.gate_mahalanobis_sq = config.getDouble("people.tracker.gate_mahalanobis_sq");
  o.max_gate_distance = config.getDouble("people.tracker.max_gate_distance");
  o.confirm_hits = static_cast<int>(config.getInt("people.tracker.confirm_hits"));
  o.tentative_max_coast = config.getDouble("people.tracker.tentative_max_coast");
  o.confirmed_max_coast = config.getDouble("people.tracker.confirmed_max_coast");
  o.birth_min_separation = config.getDouble("people.tracker.birth_min_separation");
  o.weak_max_duration = config.getDouble("people.tracker.weak_max_duration");
  o.camera_sigma = config.getDouble("people.tracker.camera_sigma");
  return o;
}

PeopleTracker::PeopleTracker(const PeopleTrackerOptions& options) : options_(options) {}

void PeopleTracker::reset() {
  tracks_.clear();
  detection_ids_.clear();
  next_id_ = 1;
  has_stamp_ = false;
}

bool PeopleTracker::update(Stamp stamp, const std::vector<Eigen::Vector2d>& detections,
                           const std::vector<Eigen::Vector2d>& weak_detections) {
  if (has_stamp_ && stamp < last_stamp_) return false;
  const double dt = has_stamp_ ? (stamp - last_stamp_).toSeconds() : 0.0;
  last_stamp_ = stamp;
  has_stamp_ = true;

  for (PersonTrack& t : tracks_) {
    t.filter.predict(dt, options_.process_noise);
    t.detection_index = -1;
    t.weak_update = false;
  }

  const double sigma_sq = options_.measurement_sigma * options_.measurement_sigma;
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sigma_sq;
  const int n_tracks = static_cast<int>(tracks_.size());
  const int n_dets = static_cast<int>(detections.size());
  const double max_dist_sq = options_.max_gate_distance * options_.max_gate_distance;
  detection_ids_.assign(n_dets, 0);

  // Gated cost of updating track i with detection z: d^2 + ln det S, or
  // kInfeasible outside the gates.
  auto pairCost = [&](const PersonTrack& track, const Eigen::Vector2d& z) {
    const ConstantVelocityKalman& f = track.filter;
    const Eigen::Matrix2d s = f.innovationCovariance(r);
    const Eigen::Vector2d nu = f.innovation(z);
    const double d_sq = nu.dot(Eigen::LDLT<Eigen::Matrix2d>(s).solve(nu));
    const bool gated = d_sq <= options_.gate_mahalanobis_sq && nu.squaredNorm() <= max_dist_sq;
    return gated ? d_sq + std::log(s.determinant()) : kInfeasible;
  };
  // Cost of a track going without a detection this step: that of one on the
  // edge of its gate, so a lone gated pair is always made, and a track is
  // left to coast rather than given a far detection so that another track
  // can take its near one.
  auto missCost = [&](const PersonTrack& track) {
    return options_.gate_mahalanobis_sq +
           std::log(track.filter.innovationCovariance(r).determinant());
  };

  if (n_tracks > 0 && n_dets > 0) {
    cost_.resize(n_tracks, n_dets);
    miss_.resize(n_tracks);
    for (int i = 0; i < n_tracks; ++i) {
      for (int j = 0; j < n_dets; ++j) cost_(i, j) = pairCost(tracks_[i], detections[j]);
      miss_(i) = missCost(tracks_[i]);
    }
    solver_.solveWithMisses(cost_, miss_, &assignment_);
    for (int i = 0; i < n_tracks; ++i) {
      const int j = assignment_[i];
      if (j < 0 || cost_(i, j) >= kInfeasible) continue;
      PersonTrack& t = tracks_[i];
      t.filter.update(detections[j], r);
      t.detection_index = j;
      t.last_seen = stamp;
      t.last_strong = stamp;
      ++t.hits;
      if (t.hits >= options_.confirm_hits) t.confirmed = true;
      detection_ids_[j] = t.id;
    }
  }

  // Second stage: weak detections for the confirmed tracks left over, except
  // those near a track the first stage updated (that person's other leg).
  const double sep_sq = options_.birth_min_separation * options_.birth_min_separation;
  weak_tracks_.clear();
  weak_dets_.clear();
  for (int i = 0; i < n_tracks; ++i) {
    if (tracks_[i].confirmed && tracks_[i].coasting()) weak_tracks_.push_back(i);
  }
  for (int j = 0; j < static_cast<int>(weak_detections.size()) && !weak_tracks_.empty(); ++j) {
    const bool taken = std::any_of(tracks_.begin(), tracks_.end(), [&](const PersonTrack& t) {
      return !t.coasting() && (t.position() - weak_detections[j]).squaredNorm() < sep_sq;
    });
    if (!taken) weak_dets_.push_back(j);
  }
  if (!weak_tracks_.empty() && !weak_dets_.empty()) {
    const int rows = static_cast<int>(weak_tracks_.size());
    const int cols = static_cast<int>(weak_dets_.size());
    cost_.resize(rows, cols);
    miss_.resize(rows);
    for (int a = 0; a < rows; ++a) {
      for (int b = 0; b < cols; ++b) {
        cost_(a, b) = pairCost(tracks_[weak_tracks_[a]], weak_detections[weak_dets_[b]]);
      }
      miss_(a) = missCost(tracks_[weak_tracks_[a]]);
    }
    solver_.solveWithMisses(cost_, miss_, &assignment_);
    for (int a = 0; a < rows; ++a) {
      const int b = assignment_[a];
      if (b < 0 || cost_(a, b) >= kInfeasible) continue;
      PersonTrack& t = tracks_[weak_tracks_[a]];
      t.filter.update(weak_detections[weak_dets_[b]], r);
      t.detection_index = weak_dets_[b];
      t.weak_update = true;
      t.last_seen = stamp;
    }
  }

  // Deaths: tracks that coasted too long.
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const PersonTrack& t) {
                                 const double unseen = (stamp - t.last_seen).toSeconds();
                                 const double limit = t.confirmed ? options_.confirmed_max_coast
                                                                  : options_.tentative_max_coast;
                                 const double weak_only = (stamp - t.last_strong).toSeconds();
                                 return unseen > limit || weak_only > options_.weak_max_duration;
                               }),
                tracks_.end());

  // Births from unassigned detections, unless a track updated in this step
  // (or born in it) is that close: then it is a second detection of the same
  // person (two lone legs). Coasting tracks do not block births, so a stale
  // prediction cannot keep a newcomer from being tracked.
  for (int j = 0; j < n_dets; ++j) {
    if (detection_ids_[j] != 0) continue;
    const bool crowded = std::any_of(tracks_.begin(), tracks_.end(), [&](const PersonTrack& t) {
      return !t.coasting() && (t.position() - detections[j]).squaredNorm() < sep_sq;
    });
    if (crowded) continue;
    PersonTrack t;
    t.id = next_id_++;
    t.filter = ConstantVelocityKalman(detections[j], options_.measurement_sigma,
                                      options_.initial_velocity_sigma);
    t.hits = 1;
    t.confirmed = t.hits >= options_.confirm_hits;
    t.born = stamp;
    t.last_seen = stamp;
    t.last_strong = stamp;
    t.detection_index = j;
    detection_ids_[j] = t.id;
    tracks_.push_back(t);
  }
  return true;
}

void PeopleTracker::supportByCamera(std::uint32_t id, Stamp stamp) {
  for (PersonTrack& t : tracks_) {
    if (t.id == id && t.last_strong < stamp) t.last_strong = stamp;
  }
}

void PeopleTracker::correctByCamera(std::uint32_t id, Stamp stamp,
                                    const Eigen::Vector2d& position) {
  supportByCamera(id, stamp);
  if (options_.camera_sigma <= 0.0) return;
  const Eigen::Matrix2d r =
      Eigen::Matrix2d::Identity() * (options_.camera_sigma * options_.camera_sigma);
  for (PersonTrack& t : tracks_) {
    if (t.id == id) t.filter.update(position, r);
  }
}

std::uint32_t PeopleTracker::nearestConfirmedTrack(const Eigen::Vector2d& position,
                                                   double max_distance) const {
  std::uint32_t best = 0;
  double best_distance = max_distance;
  for (const PersonTrack& t : tracks_) {
    const double d = (t.position() - position).norm();
    if (t.confirmed && d <= best_distance) {
      best = t.id;
      best_distance = d;
    }
  }
  return best;
}

}  // namespace attendant::perception
