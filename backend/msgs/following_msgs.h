// Native messages of user following (seed 001): people tracks, recognition
// modality scores and fusion results per person, and the follow state.
// Converters in following_convert.h; schema in proto/attendant/following.proto.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "backend/msgs/header.h"

namespace attendant::msg {

struct TrackedPerson {
  enum class Source { kUnspecified = 0, kLaser = 1, kCamera = 2, kFused = 3 };
  std::uint32_t id = 0;     // laser track id; 0 for a camera-only person
  double x = 0.0;           // m, PeopleTracks.header.frame_id
  double y = 0.0;           // m
  double vx = 0.0;          // m/s
  double vy = 0.0;          // m/s
  double cov_xx = 0.0;      // m^2
  double cov_xy = 0.0;      // m^2
  double cov_yy = 0.0;      // m^2
  double confidence = 0.0;  // 1, [0, 1]
  Source source = Source::kUnspecified;
  bool confirmed = false;
  bool coasting = false;
  std::uint32_t skeleton_body_id = 0;  // 0: no skeleton associated now
  bool is_user = false;
};

struct PeopleTracks {
  Header header;  // frame_id: the fixed frame of the tracks ("odom")
  std::vector<TrackedPerson> people;
  std::uint32_t user_track_id = 0;
};

struct PersonModalityScores {
  std::uint32_t body_id = 0;
  std::uint32_t track_id = 0;
  bool has_face = false;
  double face_distance = 0.0;      // 1, normalised, low = match
  double face_raw_distance = 0.0;  // OpenCV units
  bool has_body = false;
  double body_similarity = 0.0;  // 1
  bool has_dress = false;
  double dress_similarity = 0.0;  // 1
  int face_x = 0;                 // px
  int face_y = 0;
  int face_width = 0;
  int face_height = 0;
};

struct ModalityScores {
  Header header;  // stamp of the camera frame
  std::vector<PersonModalityScores> people;
};

struct FiredRule {
  std::string rule;
  double activation = 0.0;
};

struct PersonFusion {
  std::uint32_t body_id = 0;
  std::uint32_t track_id = 0;
  double score = 0.0;
  bool accepted = false;
  std::string rule_block;
  std::vector<FiredRule> fired;
};

struct FusionResult {
  Header header;
  double accept_threshold = 0.75;
  std::vector<PersonFusion> people;
};

struct FollowState {
  enum class State { kIdle = 0, kTracking = 1, kFollowing = 2, kLost = 3, kSearching = 4 };
  Header header;
  State state = State::kIdle;
  std::uint32_t target_track_id = 0;
  double distance = 0.0;       // m
  double heading_error = 0.0;  // rad
  double linear = 0.0;         // m/s
  double angular = 0.0;        // rad/s
  double user_speed = 0.0;     // m/s
  // m, odom: where the robot is trying to get to. Following: on the user's
  // trail, the distance kept behind her (follow_distance) back from her;
  // searching: the last position seen (the search goal).
  double goal_x = 0.0;
  double goal_y = 0.0;
  bool user_in_camera = false;
  bool user_in_laser = false;
  double safety_scale = 1.0;  // 1
  std::string search_phase;
  double target_x = 0.0;  // m, odom: the user's track
  double target_y = 0.0;  // m
  // m, odom: the point the controller steers at (pure pursuit, lookahead
  // along the trail; the user while waiting). Set while following and in a
  // search's drive; zero otherwise.
  double steer_x = 0.0;
  double steer_y = 0.0;
};

// "FOLLOWING" and so on, as in the schema.
const char* followStateName(FollowState::State state);

}  // namespace attendant::msg
