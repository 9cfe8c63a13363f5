// Native enrollment messages: the progress of an enrollment started with
// ENROLL_START. Converters in enrollment_convert.h; schema in
// proto/attendant/enrollment.proto.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "backend/msgs/header.h"

namespace attendant::msg {

// The validation scores of one modality, for drawing their distributions:
// what the FAR/FRR beside them were counted from. At most
// kMaxValidationScores each; a producer with more keeps an even subsample.
struct ValidationScores {
  static constexpr std::size_t kMaxValidationScores = 256;
  std::vector<double> genuine;   // 1, the user's held-out samples
  std::vector<double> impostor;  // 1, held-out samples of other people
  double threshold = 0.0;        // 1, the acceptance threshold
  bool accept_below = false;     // accepted at or below (a distance), else at or above
};

struct EnrollmentStatus {
  enum class State { kIdle = 0, kCapturing = 1, kTraining = 2, kDone = 3, kFailed = 4 };
  Header header;
  State state = State::kIdle;
  std::uint64_t command_id = 0;
  std::string person;
  std::uint32_t body_id = 0;  // 0: no person chosen yet
  int frames_seen = 0;
  int frames_target = 0;
  int frames_rejected = 0;
  std::string last_rejection;
  int face_samples = 0;
  int skeleton_samples = 0;
  double face_far = 0.0;         // 1
  double face_frr = 0.0;         // 1
  double body_far = 0.0;         // 1
  double body_frr = 0.0;         // 1
  ValidationScores face_scores;  // DONE only; face: normalised distance
  ValidationScores body_scores;  // DONE only; upper body: similarity
  std::int64_t user_id = 0;      // enrollment store id; 0 when not stored
  std::string detail;
};

// "CAPTURING"
const char* enrollmentStateName(EnrollmentStatus::State state);

}  // namespace attendant::msg
