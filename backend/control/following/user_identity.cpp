#include "backend/control/following/user_identity.h"

namespace attendant::control {

UserIdentityOptions UserIdentityOptions::fromConfig(const Config& config) {
  UserIdentityOptions options;
  options.min_accepts = static_cast<int>(config.getInt("following.identity.min_accepts"));
  options.accept_window = config.getDouble("following.identity.accept_window");
  options.reject_score = config.getDouble("following.identity.reject_score");
  options.max_rejects = static_cast<int>(config.getInt("following.identity.max_rejects"));
  return options;
}

const msg::TrackedPerson* UserIdentity::user() const {
  if (user_track_ == 0) return nullptr;
  for (const auto& person : tracks_.people) {
    if (person.id == user_track_) return &person;
  }
  return nullptr;
}

void UserIdentity::onTracks(const msg::PeopleTracks& tracks) {
  tracks_ = tracks;
  if (user_track_ != 0 && user() == nullptr) {
    user_track_ = 0;  // the track died: the id goes with it
    rejects_ = 0;
  }
}

void UserIdentity::onFusion(const msg::FusionResult& fusion) {
  const double t = fusion.header.stamp.toSeconds();
  for (const auto& person : fusion.people) {
    if (person.rule_block == "none") continue;  // no modality: no evidence either way
    if (user_track_ != 0 && person.track_id == user_track_) {
      const bool rejected = person.score <= options_.reject_score;
      rejects_ = rejected ? rejects_ + 1 : 0;
      if (person.accepted) user_body_ = person.body_id;
      if (rejected && person.body_id != user_body_) other_on_user_track_ = t;
      if (rejects_ >= options_.max_rejects) {
        user_track_ = 0;
        rejects_ = 0;
        accepts_.erase(person.body_id);
      }
      continue;
    }
    auto& times = accepts_[person.body_id];
    if (person.accepted) times.push_back(t);
    while (!times.empty() && t - times.front() > options_.accept_window) times.pop_front();
    const bool recognised =
        person.track_id != 0 && static_cast<int>(times.size()) >= options_.min_accepts;
    // Free to bind, or the skeleton recognised on the user's track now
    // recognised on another one while someone else is rejected on hers: the
    // laser tracks swapped as she passed that person, and the camera, which
    // told the two apart, has her there. (Her skeleton merely moving to a
    // second track on her, with nobody else on the first, is no swap.)
    const bool swapped = user_track_ != 0 && person.body_id == user_body_ && other_on_user_track_ &&
                         t - *other_on_user_track_ <= options_.accept_window;
    if (recognised && (user_track_ == 0 || swapped)) {
      user_track_ = person.track_id;
      user_body_ = person.body_id;
      times.clear();  // a later hand-over needs fresh recognitions elsewhere
      other_on_user_track_.reset();
      rejects_ = 0;
      if (last_user_track_ != 0 && last_user_track_ != user_track_) ++switches_;
      last_user_track_ = user_track_;
    }
  }
}

}  // namespace attendant::control
