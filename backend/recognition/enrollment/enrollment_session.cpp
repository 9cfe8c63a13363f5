#include "backend/recognition/enrollment/enrollment_session.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace attendant::recognition {
namespace {

using msg::Joint;

constexpr std::array<Joint, 12> kUpperJoints = {
    Joint::kHead,         Joint::kShoulderCenter, Joint::kSpine,     Joint::kHipCenter,
    Joint::kShoulderLeft, Joint::kShoulderRight,  Joint::kElbowLeft, Joint::kElbowRight,
    Joint::kWristLeft,    Joint::kWristRight,     Joint::kHipLeft,   Joint::kHipRight};

bool upperBodyTracked(const msg::Skeleton& s) {
  for (Joint j : kUpperJoints) {
    if (s.stateOf(j) != msg::JointState::kTracked) return false;
  }
  return true;
}

std::string metres(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f m", v);
  return text;
}

}  // namespace

EnrollmentQuality EnrollmentQuality::fromConfig(const Config& config) {
  EnrollmentQuality q;
  q.min_distance = config.getDouble("enrollment.min_distance");
  q.max_distance = config.getDouble("enrollment.max_distance");
  q.min_sharpness = config.getDouble("enrollment.min_face_sharpness");
  q.max_faces = static_cast<int>(config.getInt("enrollment.max_face_samples"));
  q.max_skeletons = static_cast<int>(config.getInt("enrollment.max_skeleton_samples"));
  return q;
}

EnrollmentSession::EnrollmentSession(std::string name, const ObservationExtractor& extractor,
                                     EnrollmentQuality quality,
                                     std::optional<std::uint32_t> body_id)
    : extractor_(extractor), quality_(quality), body_id_(body_id) {
  samples_.name = std::move(name);
}

const msg::Skeleton* EnrollmentSession::selectPerson(const msg::Skeletons& skeletons) const {
  const msg::Skeleton* best = nullptr;
  double best_offset = 0.0;
  for (const auto& body : skeletons.bodies) {
    if (body_id_) {
      if (body.body_id == *body_id_) return &body;
      continue;
    }
    if (body.stateOf(Joint::kHipCenter) == msg::JointState::kNotTracked) continue;
    const Eigen::Vector3d& hip = body.at(Joint::kHipCenter);
    if (hip.z() < quality_.min_distance || hip.z() > quality_.max_distance) continue;
    const double offset = std::abs(hip.x() / hip.z());  // tangent of the bearing off-axis
    if (best == nullptr || offset < best_offset) {
      best = &body;
      best_offset = offset;
    }
  }
  return best;
}

bool EnrollmentSession::addFrame(const msg::RawImage& color, const msg::Skeletons& skeletons) {
  ++frames_seen_;
  const msg::Skeleton* person = selectPerson(skeletons);
  auto view = imageView(color);
  if (person == nullptr || !view.isOk() || view.value().channels() != 3) {
    ++frames_rejected_;
    if (person != nullptr) {
      last_rejection_ = "no usable colour image";
    } else if (body_id_) {
      last_rejection_ = "body " + std::to_string(*body_id_) + " is not in view";
    } else {
      last_rejection_ = "nobody in the distance band " + metres(quality_.min_distance) + " - " +
                        metres(quality_.max_distance);
    }
    return false;
  }
  if (lock_person_ && !body_id_) body_id_ = person->body_id;
  const PersonObservation seen = extractor_.observe(view.value(), *person);
  bool used = false;
  const bool in_band =
      seen.hip_depth >= quality_.min_distance && seen.hip_depth <= quality_.max_distance;
  if (seen.face && seen.face_sharpness >= quality_.min_sharpness &&
      static_cast<int>(samples_.faces.size()) < quality_.max_faces) {
    samples_.faces.push_back(seen.prepared_face.clone());
    used = true;
  }
  if (in_band && upperBodyTracked(*person) &&
      static_cast<int>(samples_.skeletons.size()) < quality_.max_skeletons) {
    samples_.skeletons.push_back(*person);
    used = true;
  }
  if (in_band && seen.dress.valid.any()) {
    for (int j = 0; j < msg::kJointCount; ++j) {
      if (!seen.dress.valid[j]) continue;
      ++dress_count_[j];
      for (int k = 0; k < kDressFeaturesPerJoint; ++k) {
        const int i = j * kDressFeaturesPerJoint + k;
        dress_sum_[i] += seen.dress.features[i];
      }
    }
    used = true;
  }
  if (!used) {
    ++frames_rejected_;
    if (!in_band) {
      last_rejection_ = "hip at " + metres(seen.hip_depth) + ", outside the distance band";
    } else if (!upperBodyTracked(*person)) {
      last_rejection_ = "upper body not fully tracked and no sharp face";
    } else {
      last_rejection_ = "sample limits reached";
    }
  }
  return used;
}

EnrollmentSamples EnrollmentSession::finish(std::int64_t created_ns, bool consent) const {
  EnrollmentSamples out = samples_;
  out.created_ns = created_ns;
  out.consent = consent;
  out.dress = DressSignature{};
  for (int j = 0; j < msg::kJointCount; ++j) {
    if (dress_count_[j] == 0) continue;
    out.dress.valid[j] = true;
    for (int k = 0; k < kDressFeaturesPerJoint; ++k) {
      const int i = j * kDressFeaturesPerJoint + k;
      out.dress.features[i] = static_cast<float>(dress_sum_[i] / dress_count_[j]);
    }
  }
  return out;
}

}  // namespace attendant::recognition
