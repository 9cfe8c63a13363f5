#include "backend/msgs/following_convert.h"

#include <stdexcept>

namespace attendant::msg {

const char* followStateName(FollowState::State state) {
  switch (state) {
    case FollowState::State::kIdle:
      return "IDLE";
    case FollowState::State::kTracking:
      return "TRACKING";
    case FollowState::State::kFollowing:
      return "FOLLOWING";
    case FollowState::State::kLost:
      return "LOST";
    case FollowState::State::kSearching:
      return "SEARCHING";
  }
  return "IDLE";
}

void toProto(const PeopleTracks& in, ::attendant::PeopleTracks* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  out->set_user_track_id(in.user_track_id);
  for (const auto& person : in.people) {
    auto* p = out->add_people();
    p->set_id(person.id);
    p->set_x(person.x);
    p->set_y(person.y);
    p->set_vx(person.vx);
    p->set_vy(person.vy);
    p->set_cov_xx(person.cov_xx);
    p->set_cov_xy(person.cov_xy);
    p->set_cov_yy(person.cov_yy);
    p->set_confidence(person.confidence);
    p->set_source(static_cast<::attendant::TrackedPerson_Source>(person.source));
    p->set_confirmed(person.confirmed);
    p->set_coasting(person.coasting);
    p->set_skeleton_body_id(person.skeleton_body_id);
    p->set_is_user(person.is_user);
  }
}

PeopleTracks fromProto(const ::attendant::PeopleTracks& in) {
  PeopleTracks out;
  out.header.stamp = fromProto(in.timestamp());
  out.header.frame_id = in.frame_id();
  out.user_track_id = in.user_track_id();
  for (const auto& p : in.people()) {
    TrackedPerson person;
    person.id = p.id();
    person.x = p.x();
    person.y = p.y();
    person.vx = p.vx();
    person.vy = p.vy();
    person.cov_xx = p.cov_xx();
    person.cov_xy = p.cov_xy();
    person.cov_yy = p.cov_yy();
    person.confidence = p.confidence();
    if (p.source() < 0 || p.source() > 3) {
      throw std::invalid_argument("TrackedPerson.source out of range");
    }
    person.source = static_cast<TrackedPerson::Source>(p.source());
    person.confirmed = p.confirmed();
    person.coasting = p.coasting();
    person.skeleton_body_id = p.skeleton_body_id();
    person.is_user = p.is_user();
    out.people.push_back(person);
  }
  return out;
}

void toProto(const ModalityScores& in, ::attendant::ModalityScores* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  for (const auto& person : in.people) {
    auto* p = out->add_people();
    p->set_body_id(person.body_id);
    p->set_track_id(person.track_id);
    p->set_has_face(person.has_face);
    p->set_face_distance(person.face_distance);
    p->set_face_raw_distance(person.face_raw_distance);
    p->set_has_body(person.has_body);
    p->set_body_similarity(person.body_similarity);
    p->set_has_dress(person.has_dress);
    p->set_dress_similarity(person.dress_similarity);
    p->set_face_x(person.face_x);
    p->set_face_y(person.face_y);
    p->set_face_width(person.face_width);
    p->set_face_height(person.face_height);
  }
}

ModalityScores fromProto(const ::attendant::ModalityScores& in) {
  ModalityScores out;
  out.header.stamp = fromProto(in.timestamp());
  for (const auto& p : in.people()) {
    PersonModalityScores person;
    person.body_id = p.body_id();
    person.track_id = p.track_id();
    person.has_face = p.has_face();
    person.face_distance = p.face_distance();
    person.face_raw_distance = p.face_raw_distance();
    person.has_body = p.has_body();
    person.body_similarity = p.body_similarity();
    person.has_dress = p.has_dress();
    person.dress_similarity = p.dress_similarity();
    person.face_x = p.face_x();
    person.face_y = p.face_y();
    person.face_width = p.face_width();
    person.face_height = p.face_height();
    out.people.push_back(person);
  }
  return out;
}

void toProto(const FusionResult& in, ::attendant::FusionResult* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_accept_threshold(in.accept_threshold);
  for (const auto& person : in.people) {
    auto* p = out->add_people();
    p->set_body_id(person.body_id);
    p->set_track_id(person.track_id);
    p->set_score(person.score);
    p->set_accepted(person.accepted);
    p->set_rule_block(person.rule_block);
    for (const auto& rule : person.fired) {
      auto* r = p->add_fired();
      r->set_rule(rule.rule);
      r->set_activation(rule.activation);
    }
  }
}

FusionResult fromProto(const ::attendant::FusionResult& in) {
  FusionResult out;
  out.header.stamp = fromProto(in.timestamp());
  out.accept_threshold = in.accept_threshold();
  for (const auto& p : in.people()) {
    PersonFusion person;
    person.body_id = p.body_id();
    person.track_id = p.track_id();
    person.score = p.score();
    person.accepted = p.accepted();
    person.rule_block = p.rule_block();
    for (const auto& r : p.fired()) person.fired.push_back({r.rule(), r.activation()});
    out.people.push_back(std::move(person));
  }
  return out;
}

void toProto(const FollowState& in, ::attendant::FollowState* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_state(static_cast<::attendant::FollowState_State>(in.state));
  out->set_target_track_id(in.target_track_id);
  out->set_distance(in.distance);
  out->set_heading_error(in.heading_error);
  out->set_linear(in.linear);
  out->set_angular(in.angular);
  out->set_user_speed(in.user_speed);
  out->set_goal_x(in.goal_x);
  out->set_goal_y(in.goal_y);
  out->set_user_in_camera(in.user_in_camera);
  out->set_user_in_laser(in.user_in_laser);
  out->set_safety_scale(in.safety_scale);
  out->set_search_phase(in.search_phase);
  out->set_target_x(in.target_x);
  out->set_target_y(in.target_y);
  out->set_steer_x(in.steer_x);
  out->set_steer_y(in.steer_y);
}

FollowState fromProto(const ::attendant::FollowState& in) {
  FollowState out;
  out.header.stamp = fromProto(in.timestamp());
  if (in.state() < 0 || in.state() > 4) {
    throw std::invalid_argument("FollowState.state out of range");
  }
  out.state = static_cast<FollowState::State>(in.state());
  out.target_track_id = in.target_track_id();
  out.distance = in.distance();
  out.heading_error = in.heading_error();
  out.linear = in.linear();
  out.angular = in.angular();
  out.user_speed = in.user_speed();
  out.goal_x = in.goal_x();
  out.goal_y = in.goal_y();
  out.user_in_camera = in.user_in_camera();
  out.user_in_laser = in.user_in_laser();
  out.safety_scale = in.safety_scale();
  out.search_phase = in.search_phase();
  out.target_x = in.target_x();
  out.target_y = in.target_y();
  out.steer_x = in.steer_x();
  out.steer_y = in.steer_y();
  return out;
}

}  // namespace attendant::msg
