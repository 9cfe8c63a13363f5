// Who is the user (DESIGN.md 6, thesis 4.3.2): a skeleton whose fused score
// passes the accept threshold min_accepts times within accept_window gives
// the laser track it is associated with the user's id; the id then stays
// with that track, also when the camera no longer sees the user, until the
// track dies or the skeleton on it is clearly rejected max_rejects frames in
// a row (someone else took over the track). While a live track carries the
// id, no other track can take it; a newly seen skeleton must pass
// recognition again before its track can. The one exception: while
// another person's skeleton is rejected on the user's track, the skeleton
// last recognised there, recognised min_accepts times within accept_window
// on another track, takes the id to that track (the laser tracks of two
// people swapped as they brushed past each other; the camera's body ids
// kept them apart).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>

#include "backend/core/config/config.h"
#include "backend/msgs/following_msgs.h"

namespace attendant::control {

struct UserIdentityOptions {
  int min_accepts = 3;
  double accept_window = 1.0;  // s
  double reject_score = 0.45;  // 1
  int max_rejects = 20;

  static UserIdentityOptions fromConfig(const Config& config);
};

// Not thread-safe.
class UserIdentity {
 public:
  explicit UserIdentity(UserIdentityOptions options = {}) : options_(options) {}

  // Every people message: drops the id when its track is gone.
  void onTracks(const msg::PeopleTracks& tracks);
  // Every fusion result.
  void onFusion(const msg::FusionResult& fusion);

  std::uint32_t userTrack() const { return user_track_; }
  // The user's track in the latest tracks, if bound.
  const msg::TrackedPerson* user() const;
  // Times the id moved to a different track after having been bound.
  int switches() const { return switches_; }
  void setOptions(const UserIdentityOptions& options) { options_ = options; }

 private:
  UserIdentityOptions options_;
  msg::PeopleTracks tracks_;
  std::uint32_t user_track_ = 0;
  std::uint32_t last_user_track_ = 0;
  std::uint32_t user_body_ = 0;  // skeleton body id last recognised on the user's track
  std::optional<double> other_on_user_track_;  // s, last rejection of another body on it
  int rejects_ = 0;
  int switches_ = 0;
  std::map<std::uint32_t, std::deque<double>> accepts_;  // body id -> accept times, s
};

}  // namespace attendant::control
