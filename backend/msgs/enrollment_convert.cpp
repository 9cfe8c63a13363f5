#include "backend/msgs/enrollment_convert.h"

#include <limits>
#include <stdexcept>

namespace attendant::msg {
namespace {

int count(std::uint32_t value, const char* field) {
  if (value > static_cast<std::uint32_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument(std::string("EnrollmentStatus.") + field + " out of range");
  }
  return static_cast<int>(value);
}

void toProto(const ValidationScores& in, ::attendant::ValidationScores* out) {
  out->mutable_genuine()->Add(in.genuine.begin(), in.genuine.end());
  out->mutable_impostor()->Add(in.impostor.begin(), in.impostor.end());
  out->set_threshold(in.threshold);
  out->set_accept_below(in.accept_below);
}

ValidationScores fromProto(const ::attendant::ValidationScores& in) {
  ValidationScores out;
  out.genuine.assign(in.genuine().begin(), in.genuine().end());
  out.impostor.assign(in.impostor().begin(), in.impostor().end());
  out.threshold = in.threshold();
  out.accept_below = in.accept_below();
  return out;
}

}  // namespace

const char* enrollmentStateName(EnrollmentStatus::State state) {
  switch (state) {
    case EnrollmentStatus::State::kIdle:
      return "IDLE";
    case EnrollmentStatus::State::kCapturing:
      return "CAPTURING";
    case EnrollmentStatus::State::kTraining:
      return "TRAINING";
    case EnrollmentStatus::State::kDone:
      return "DONE";
    case EnrollmentStatus::State::kFailed:
      return "FAILED";
  }
  return "IDLE";
}

void toProto(const EnrollmentStatus& in, ::attendant::EnrollmentStatus* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_state(static_cast<::attendant::EnrollmentStatus_State>(in.state));
  out->set_command_id(in.command_id);
  out->set_person(in.person);
  out->set_body_id(in.body_id);
  out->set_frames_seen(static_cast<std::uint32_t>(in.frames_seen));
  out->set_frames_target(static_cast<std::uint32_t>(in.frames_target));
  out->set_frames_rejected(static_cast<std::uint32_t>(in.frames_rejected));
  out->set_last_rejection(in.last_rejection);
  out->set_face_samples(static_cast<std::uint32_t>(in.face_samples));
  out->set_skeleton_samples(static_cast<std::uint32_t>(in.skeleton_samples));
  out->set_face_far(in.face_far);
  out->set_face_frr(in.face_frr);
  out->set_body_far(in.body_far);
  out->set_body_frr(in.body_frr);
  out->set_user_id(in.user_id);
  out->set_detail(in.detail);
  toProto(in.face_scores, out->mutable_face_scores());
  toProto(in.body_scores, out->mutable_body_scores());
}

EnrollmentStatus fromProto(const ::attendant::EnrollmentStatus& in) {
  if (!::attendant::EnrollmentStatus_State_IsValid(in.state())) {
    throw std::invalid_argument("EnrollmentStatus.state out of range");
  }
  EnrollmentStatus out;
  out.header.stamp = fromProto(in.timestamp());
  out.state = static_cast<EnrollmentStatus::State>(in.state());
  out.command_id = in.command_id();
  out.person = in.person();
  out.body_id = in.body_id();
  out.frames_seen = count(in.frames_seen(), "frames_seen");
  out.frames_target = count(in.frames_target(), "frames_target");
  out.frames_rejected = count(in.frames_rejected(), "frames_rejected");
  out.last_rejection = in.last_rejection();
  out.face_samples = count(in.face_samples(), "face_samples");
  out.skeleton_samples = count(in.skeleton_samples(), "skeleton_samples");
  out.face_far = in.face_far();
  out.face_frr = in.face_frr();
  out.body_far = in.body_far();
  out.body_frr = in.body_frr();
  out.user_id = in.user_id();
  out.detail = in.detail();
  out.face_scores = fromProto(in.face_scores());
  out.body_scores = fromProto(in.body_scores());
  return out;
}

}  // namespace attendant::msg
