#include "backend/msgs/escort_convert.h"

#include <stdexcept>

namespace attendant::msg {
namespace {

void toProto(const Eigen::Vector2d& in, ::foxglove::Vector2* out) {
  out->set_x(in.x());
  out->set_y(in.y());
}

Eigen::Vector2d fromProto(const ::foxglove::Vector2& in) { return {in.x(), in.y()}; }

void toProto(const GaitFootstep& in, ::attendant::Footstep* out) {
  out->set_foot(in.left ? ::attendant::Footstep_Foot_LEFT : ::attendant::Footstep_Foot_RIGHT);
  out->set_x(in.pose.x);
  out->set_y(in.pose.y);
  out->set_yaw(in.pose.yaw);
  out->set_index(in.index);
}

GaitFootstep fromProto(const ::attendant::Footstep& in) {
  return {in.foot() == ::attendant::Footstep_Foot_LEFT, {in.x(), in.y(), in.yaw()}, in.index()};
}

}  // namespace

const char* gestureKindName(GestureKind kind) {
  switch (kind) {
    case GestureKind::kNone:
      return "none";
    case GestureKind::kGoForward:
      return "go_forward";
    case GestureKind::kTurnLeft:
      return "turn_left";
    case GestureKind::kTurnRight:
      return "turn_right";
    case GestureKind::kRaiseHand:
      return "raise_hand";
  }
  return "unknown";
}

void toProto(const ObstacleEstimate& in, ::attendant::ObstacleEstimate* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  out->set_found(in.found);
  toProto(in.nearest, out->mutable_nearest());
  out->set_distance(in.distance);
  out->set_stop(in.stop);
  out->set_points(in.points);
  out->set_stop_distance(in.stop_distance);
}

ObstacleEstimate fromProto(const ::attendant::ObstacleEstimate& in) {
  ObstacleEstimate out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.found = in.found();
  out.nearest = fromProto(in.nearest());
  out.distance = in.distance();
  out.stop = in.stop();
  out.points = in.points();
  out.stop_distance = in.stop_distance();
  return out;
}

void toProto(const ParticleSet& in, ::attendant::ParticleSet* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  out->set_filter(in.filter);
  const int n = static_cast<int>(in.particles.size());
  out->mutable_x()->Reserve(n);
  out->mutable_y()->Reserve(n);
  out->mutable_z()->Reserve(n);
  out->mutable_weight()->Reserve(n);
  if (in.has_yaw) out->mutable_yaw()->Reserve(n);
  for (const Particle& p : in.particles) {
    out->add_x(static_cast<float>(p.position.x()));
    out->add_y(static_cast<float>(p.position.y()));
    out->add_z(static_cast<float>(p.position.z()));
    if (in.has_yaw) out->add_yaw(static_cast<float>(p.yaw));
    out->add_weight(static_cast<float>(p.weight));
  }
  toProto(in.estimate, out->mutable_estimate());
}

ParticleSet fromProto(const ::attendant::ParticleSet& in) {
  const int n = in.x_size();
  if (in.y_size() != n || in.z_size() != n || in.weight_size() != n ||
      (in.yaw_size() != 0 && in.yaw_size() != n)) {
    throw std::invalid_argument("ParticleSet: x, y, z, weight (and yaw if given) differ in length");
  }
  ParticleSet out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.filter = in.filter();
  out.has_yaw = in.yaw_size() == n && n > 0;
  out.particles.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Particle& p = out.particles[static_cast<std::size_t>(i)];
    p.position = {in.x(i), in.y(i), in.z(i)};
    p.yaw = out.has_yaw ? in.yaw(i) : 0.0;
    p.weight = in.weight(i);
  }
  out.estimate = fromProto(in.estimate());
  return out;
}

void toProto(const WheelchairEstimate& in, ::attendant::WheelchairEstimate* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  out->set_x(in.pose.x);
  out->set_y(in.pose.y);
  out->set_yaw(in.pose.yaw);
  toProto(in.grip_bar, out->mutable_grip_bar());
  out->set_confidence(in.confidence);
  out->set_converged(in.converged);
  out->set_spread_xy(in.spread_xy);
  out->set_spread_yaw(in.spread_yaw);
  out->set_points(in.points);
  out->set_lines(in.lines);
  const int n = static_cast<int>(in.edges.size());
  out->mutable_edge_u0()->Reserve(n);
  out->mutable_edge_v0()->Reserve(n);
  out->mutable_edge_u1()->Reserve(n);
  out->mutable_edge_v1()->Reserve(n);
  for (const ImageSegment& edge : in.edges) {
    out->add_edge_u0(edge.from.x());
    out->add_edge_v0(edge.from.y());
    out->add_edge_u1(edge.to.x());
    out->add_edge_v1(edge.to.y());
  }
}

WheelchairEstimate fromProto(const ::attendant::WheelchairEstimate& in) {
  const int n = in.edge_u0_size();
  if (in.edge_v0_size() != n || in.edge_u1_size() != n || in.edge_v1_size() != n) {
    throw std::invalid_argument(
        "WheelchairEstimate: edge_u0, edge_v0, edge_u1, edge_v1 differ in length");
  }
  WheelchairEstimate out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.pose = {in.x(), in.y(), in.yaw()};
  out.grip_bar = fromProto(in.grip_bar());
  out.confidence = in.confidence();
  out.converged = in.converged();
  out.spread_xy = in.spread_xy();
  out.spread_yaw = in.spread_yaw();
  out.points = in.points();
  out.lines = in.lines();
  out.edges.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    ImageSegment& edge = out.edges[static_cast<std::size_t>(i)];
    edge.from = {in.edge_u0(i), in.edge_v0(i)};
    edge.to = {in.edge_u1(i), in.edge_v1(i)};
  }
  return out;
}

void toProto(const FaceEstimate& in, ::attendant::FaceEstimate* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  toProto(in.position, out->mutable_position());
  out->set_found(in.found);
  out->set_looking_back(in.looking_back);
  out->set_weight_sum(in.weight_sum);
  out->set_threshold(in.threshold);
}

FaceEstimate fromProto(const ::attendant::FaceEstimate& in) {
  FaceEstimate out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.position = fromProto(in.position());
  out.found = in.found();
  out.looking_back = in.looking_back();
  out.weight_sum = in.weight_sum();
  out.threshold = in.threshold();
  return out;
}

void toProto(const Gesture& in, ::attendant::Gesture* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  out->set_kind(static_cast<::attendant::Gesture_Kind>(in.kind));
  out->set_raw(static_cast<::attendant::Gesture_Kind>(in.raw));
  out->set_phi(in.phi_deg);
  toProto(in.hand, out->mutable_hand());
  toProto(in.shoulder, out->mutable_shoulder());
  toProto(in.head, out->mutable_head());
  out->set_user_points(in.user_points);
  out->set_robot_points(in.robot_points);
  const int n = static_cast<int>(in.points.size());
  out->mutable_point_x()->Reserve(n);
  out->mutable_point_y()->Reserve(n);
  out->mutable_point_z()->Reserve(n);
  for (const Eigen::Vector3f& p : in.points) {
    out->add_point_x(p.x());
    out->add_point_y(p.y());
    out->add_point_z(p.z());
  }
}

Gesture fromProto(const ::attendant::Gesture& in) {
  const int n = in.point_x_size();
  if (in.point_y_size() != n || in.point_z_size() != n) {
    throw std::invalid_argument("Gesture: point_x, point_y and point_z differ in length");
  }
  const auto kind = [](::attendant::Gesture_Kind k) {
    return k >= ::attendant::Gesture_Kind_NONE && k <= ::attendant::Gesture_Kind_RAISE_HAND
               ? static_cast<GestureKind>(k)
               : GestureKind::kNone;
  };
  Gesture out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.kind = kind(in.kind());
  out.raw = kind(in.raw());
  out.phi_deg = in.phi();
  out.hand = fromProto(in.hand());
  out.shoulder = fromProto(in.shoulder());
  out.head = fromProto(in.head());
  out.user_points = in.user_points();
  out.robot_points = in.robot_points();
  out.points.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out.points.emplace_back(in.point_x(i), in.point_y(i), in.point_z(i));
  return out;
}

void toProto(const GaitState& in, ::attendant::GaitState* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  out->set_walking(in.walking);
  out->set_phase(in.single_support ? ::attendant::GaitState_Phase_SINGLE_SUPPORT
                                   : ::attendant::GaitState_Phase_DOUBLE_SUPPORT);
  out->set_support(static_cast<::attendant::GaitState_Support>(in.support));
  out->set_step_index(in.step_index);
  out->set_swing_progress(in.swing_progress);
  toProto(in.left_foot, out->mutable_left_foot());
  toProto(in.right_foot, out->mutable_right_foot());
  for (const GaitFootstep& f : in.footsteps) toProto(f, out->add_footsteps());
  toProto(in.zmp_planned, out->mutable_zmp_planned());
  toProto(in.zmp_reference, out->mutable_zmp_reference());
  toProto(in.zmp_actual, out->mutable_zmp_actual());
  toProto(in.zmp_with_hand_force, out->mutable_zmp_with_hand_force());
  toProto(in.cog_position, out->mutable_cog_position());
  toProto(in.cog_velocity, out->mutable_cog_velocity());
  toProto(in.cog_acceleration, out->mutable_cog_acceleration());
  out->set_com_height(in.com_height);
  toProto(in.push_offset, out->mutable_push_offset());
  out->set_hand_force(in.hand_force);
  out->set_hand_force_raw(in.hand_force_raw);
  out->set_push_offset_limited(in.push_offset_limited);
  out->set_motion(in.motion);
  out->set_commanded_linear(in.commanded_linear);
  out->set_commanded_angular(in.commanded_angular);
  out->set_heading(in.heading);
}

GaitState fromProto(const ::attendant::GaitState& in) {
  GaitState out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  out.walking = in.walking();
  out.single_support = in.phase() == ::attendant::GaitState_Phase_SINGLE_SUPPORT;
  out.support = in.support() == ::attendant::GaitState_Support_LEFT    ? GaitState::Support::kLeft
                : in.support() == ::attendant::GaitState_Support_RIGHT ? GaitState::Support::kRight
                                                                       : GaitState::Support::kBoth;
  out.step_index = in.step_index();
  out.swing_progress = in.swing_progress();
  out.left_foot = fromProto(in.left_foot());
  out.right_foot = fromProto(in.right_foot());
  out.footsteps.reserve(static_cast<std::size_t>(in.footsteps_size()));
  for (const auto& f : in.footsteps()) out.footsteps.push_back(fromProto(f));
  out.zmp_planned = fromProto(in.zmp_planned());
  out.zmp_reference = fromProto(in.zmp_reference());
  out.zmp_actual = fromProto(in.zmp_actual());
  out.zmp_with_hand_force = fromProto(in.zmp_with_hand_force());
  out.cog_position = fromProto(in.cog_position());
  out.cog_velocity = fromProto(in.cog_velocity());
  out.cog_acceleration = fromProto(in.cog_acceleration());
  out.com_height = in.com_height();
  out.push_offset = fromProto(in.push_offset());
  out.hand_force = in.hand_force();
  out.hand_force_raw = in.hand_force_raw();
  out.push_offset_limited = in.push_offset_limited();
  out.motion = in.motion();
  out.commanded_linear = in.commanded_linear();
  out.commanded_angular = in.commanded_angular();
  out.heading = in.heading();
  return out;
}

}  // namespace attendant::msg
