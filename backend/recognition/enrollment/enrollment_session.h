// The enrollment procedure (issue: begin enrollment of a tracked person,
// capture samples with quality checks, finish): frames from the camera are
// offered one by one; the person being enrolled is the skeleton with the
// given body id, or, when none is given, the one nearest the optical axis
// inside the distance band (the user standing in front of the robot). Every
// frame is checked: a face sample needs a face found near the head joint and
// sharp enough; a skeleton sample needs the upper body fully tracked (the
// legs too, for the full-body method) and the hip inside the distance band.
// With lockPerson(), the first person chosen so is kept for the rest of the
// capture (a live enrollment must not drift to someone walking past).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "backend/core/config/config.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/recognition/enrollment/enrollment_types.h"
#include "backend/recognition/enrollment/person_observation.h"

namespace attendant::recognition {

struct EnrollmentQuality {
  double min_distance = 1.0;    // m, HipCenter depth
  double max_distance = 3.6;    // m
  double min_sharpness = 20.0;  // grey levels^2, variance of the Laplacian of the face patch
  int max_faces = 60;           // face samples kept, 1
  int max_skeletons = 600;      // skeleton samples kept, 1

  // enrollment.*
  static EnrollmentQuality fromConfig(const Config& config);
};

// Not thread-safe.
class EnrollmentSession {
 public:
  EnrollmentSession(std::string name, const ObservationExtractor& extractor,
                    EnrollmentQuality quality, std::optional<std::uint32_t> body_id = {});

  // Returns true when the frame gave at least one sample; otherwise
  // lastRejection() says why not.
  bool addFrame(const msg::RawImage& color, const msg::Skeletons& skeletons);

  // Keeps the first person chosen (by body id) from then on.
  void lockPerson() { lock_person_ = true; }
  // The body id captured: the one given or locked; nullopt before a lock.
  std::optional<std::uint32_t> personId() const { return body_id_; }
  const std::string& lastRejection() const { return last_rejection_; }

  // The samples with Z(0) as the per-joint mean of the dress signatures.
  EnrollmentSamples finish(std::int64_t created_ns, bool consent) const;

  int framesSeen() const { return frames_seen_; }
  int framesRejected() const { return frames_rejected_; }
  int faceSamples() const { return static_cast<int>(samples_.faces.size()); }
  int skeletonSamples() const { return static_cast<int>(samples_.skeletons.size()); }

 private:
  const msg::Skeleton* selectPerson(const msg::Skeletons& skeletons) const;

  const ObservationExtractor& extractor_;
  EnrollmentQuality quality_;
  std::optional<std::uint32_t> body_id_;
  EnrollmentSamples samples_;
  std::array<double, kDressFeatureCount> dress_sum_{};
  std::array<int, msg::kJointCount> dress_count_{};
  int frames_seen_ = 0;
  int frames_rejected_ = 0;
  bool lock_person_ = false;
  std::string last_rejection_;
};

}  // namespace attendant::recognition
