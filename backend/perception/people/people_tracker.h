// Multi-person tracking in a fixed frame (odom or map).
//
// Each track is a constant-velocity Kalman filter. Per update: predict every
// track to the detections' stamp; gate track/detection pairs by squared
// Mahalanobis distance and by Euclidean distance; assign with global nearest
// neighbour (Hungarian method on d^2 + ln det S, the negative log-likelihood
// up to a constant, so uncertain coasting tracks do not steal detections from
// well-localised ones), where a track may also go without a detection at the
// cost of one on the edge of its gate (gate + ln det S): a full matching
// would instead maximise the number of pairs and push a track onto a far
// detection so that another track can take its near one (the user standing
// by a wall, her track pushed onto the wall 0.5 m away so that a new track
// on a door jamb could take her legs); update assigned tracks; let the
// others coast. An
// unassigned detection starts a tentative track, confirmed after
// confirm_hits associations; tentative tracks die after missing for
// tentative_max_coast, confirmed ones after confirmed_max_coast, so a person
// hidden for a moment (someone passing between robot and user) keeps the id.
// Ids start at 1, increase and are never reused.
//
// Weak detections (clusters the leg classifier scores below its detection
// threshold but above a lower maintenance threshold) are associated in a
// second stage, only with confirmed tracks that no detection updated, and
// never start tracks (the two-threshold idea of ByteTrack, Zhang et al.
// 2022). A person standing close in front of furniture is scored low because
// the jump distances to the furniture are short (the training rooms had
// people in open space); the weak stage keeps that person's track. A weak
// detection near a track the first stage updated is that person's other leg
// and is dropped. A track that only weak detections keep alive dies after
// weak_max_duration, so a track that slid onto leg-like clutter cannot live
// on it for ever.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "backend/core/time.h"
#include "backend/perception/people/constant_velocity_kalman.h"
#include "backend/perception/people/hungarian_solver.h"

namespace attendant {
class Config;
}

namespace attendant::perception {

struct PeopleTrackerOptions {
  double process_noise = 1.0;           // m^2/s^3, white-noise acceleration density
  double measurement_sigma = 0.2;       // m, person position noise per axis
  double initial_velocity_sigma = 1.0;  // m/s, velocity uncertainty of a new track
  double gate_mahalanobis_sq = 9.21;    // 1, chi-square 2 dof (9.21: 99 %)
  double max_gate_distance = 1.0;       // m, Euclidean cap on any association
  int confirm_hits = 3;                 // associations before a track is confirmed
  double tentative_max_coast = 0.25;    // s without detection before a tentative track dies
  double confirmed_max_coast = 2.0;     // s without detection before a confirmed track dies
  double birth_min_separation = 0.4;    // m, no new track this close to an updated one
  double weak_max_duration = 4.0;       // s a confirmed track may live on weak detections alone
  // m per axis: the skeleton's hip centre as a position measurement of the
  // track it is associated with (correctByCamera); 0 uses the camera only
  // to keep tracks alive (the default; see people.yaml for why).
  double camera_sigma = 0.0;

  // Keys under people.tracker.
  static PeopleTrackerOptions fromConfig(const Config& config);
};

struct PersonTrack {
  std::uint32_t id = 0;
  bool confirmed = false;
  ConstantVelocityKalman filter;  // fixed frame
  int hits = 0;                   // detections associated so far
  Stamp born;
  Stamp last_seen;  // stamp of the last associated detection (strong or weak)
  // Stamp of the last associated strong detection, or of the last time the
  // camera saw a person's skeleton on this track (supportByCamera).
  Stamp last_strong;
  int detection_index = -1;  // detection used in the last update, -1 if coasting
  bool weak_update = false;  // the last update used a weak detection (index into those)

  bool coasting() const { return detection_index < 0; }
  Eigen::Vector2d position() const { return filter.position(); }
  Eigen::Vector2d velocity() const { return filter.velocity(); }
};

// Not thread-safe; one instance per laser path.
class PeopleTracker {
 public:
  explicit PeopleTracker(const PeopleTrackerOptions& options = PeopleTrackerOptions());

  // One step with the person detections (m, fixed frame) measured at `stamp`
  // and the weak detections that may only maintain confirmed tracks. Stamps
  // must not decrease; an update older than the last one is ignored and
  // returns false.
  bool update(Stamp stamp, const std::vector<Eigen::Vector2d>& detections,
              const std::vector<Eigen::Vector2d>& weak_detections = {});

  // Live tracks in order of creation (ascending id).
  const std::vector<PersonTrack>& tracks() const { return tracks_; }
  // For each detection of the last update, the id of the track it updated or
  // started; 0 if it was dropped (unassigned but too close to a track to
  // start one).
  const std::vector<std::uint32_t>& detectionTrackIds() const { return detection_ids_; }
  // The confirmed track nearest to `position` (fixed frame) within
  // max_distance (m), or 0: how a person recognised by the camera (the
  // skeleton's hip centre) is bound to a laser track id.
  std::uint32_t nearestConfirmedTrack(const Eigen::Vector2d& position, double max_distance) const;
  // The camera sees a person on track `id` at `stamp`: as good as a strong
  // detection for weak_max_duration, so a person standing with the feet
  // together (weak legs only) keeps their track while in view, and a track
  // that slid onto clutter (a door jamb, no skeleton there) does not.
  void supportByCamera(std::uint32_t id, Stamp stamp);
  // supportByCamera, and the hip centre `position` (m, fixed frame) as a
  // measurement of track `id` with camera_sigma. A person standing in
  // front of a wall has weak, broken leg clusters, and the wall seen
  // between and beside the legs makes leg-like ones: without the camera's
  // fix the track slides from the person onto the wall behind her. The
  // skeleton frame lies within one laser period of the track's state, so
  // it is applied without prediction (at 1.5 m/s that is under 4 cm, well
  // inside camera_sigma).
  void correctByCamera(std::uint32_t id, Stamp stamp, const Eigen::Vector2d& position);
  const PeopleTrackerOptions& options() const { return options_; }
  void reset();

 private:
  PeopleTrackerOptions options_;
  std::vector<PersonTrack> tracks_;
  std::vector<std::uint32_t> detection_ids_;
  std::uint32_t next_id_ = 1;
  bool has_stamp_ = false;
  Stamp last_stamp_;
  HungarianSolver solver_;
  Eigen::MatrixXd cost_;
  Eigen::VectorXd miss_;  // per track row of cost_: see the class comment
  std::vector<int> assignment_;
  std::vector<int> weak_tracks_;  // track indices taking part in the weak stage
  std::vector<int> weak_dets_;    // weak detection indices taking part in it
};

}  // namespace attendant::perception
