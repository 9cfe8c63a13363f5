#include "backend/msgs/manipulation_convert.h"

namespace attendant::msg {

const char* armActionName(ArmAction action) {
  switch (action) {
    case ArmAction::kNone:
      return "none";
    case ArmAction::kReleaseBar:
      return "release_bar";
    case ArmAction::kGraspBar:
      return "grasp_bar";
    case ArmAction::kPick:
      return "pick";
    case ArmAction::kHandOver:
      return "hand_over";
  }
  return "unknown";
}

void toProto(const DetectedObjects& in, ::attendant::DetectedObjects* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_frame_id(in.header.frame_id);
  for (const DetectedObject& object : in.objects) {
    auto* o = out->add_objects();
    toProto(object.centroid, o->mutable_centroid());
    toProto(object.size, o->mutable_size());
    o->set_points(object.points);
  }
  out->set_candidate_points(in.candidate_points);
}

DetectedObjects fromProto(const ::attendant::DetectedObjects& in) {
  DetectedObjects out;
  out.header = {fromProto(in.timestamp()), in.frame_id()};
  for (const auto& o : in.objects()) {
    out.objects.push_back({fromProto(o.centroid()), fromProto(o.size()), o.points()});
  }
  out.candidate_points = in.candidate_points();
  return out;
}

void toProto(const ArmCommand& in, ::attendant::ArmCommand* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_id(in.id);
  out->set_action(static_cast<::attendant::ArmCommand_Action>(in.action));
  toProto(in.target, out->mutable_target());
  out->set_bar_x(in.bar.x);
  out->set_bar_y(in.bar.y);
  out->set_bar_yaw(in.bar.yaw);
}

ArmCommand fromProto(const ::attendant::ArmCommand& in) {
  ArmCommand out;
  out.header.stamp = fromProto(in.timestamp());
  out.id = in.id();
  // Unknown actions from a newer peer do nothing rather than something else.
  const auto action = in.action();
  out.action = action >= ::attendant::ArmCommand_Action_NONE &&
                       action <= ::attendant::ArmCommand_Action_HAND_OVER
                   ? static_cast<ArmAction>(action)
                   : ArmAction::kNone;
  out.target = fromProto(in.target());
  out.bar = {in.bar_x(), in.bar_y(), in.bar_yaw()};
  return out;
}

void toProto(const ArmState& in, ::attendant::ArmState* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_holding_bar(in.holding_bar);
  out->set_holding_object(in.holding_object);
  out->set_busy(in.busy);
  out->set_last_command_id(in.last_command_id);
  out->set_last_succeeded(in.last_succeeded);
  out->set_last_result(in.last_result);
}

ArmState fromProto(const ::attendant::ArmState& in) {
  ArmState out;
  out.header.stamp = fromProto(in.timestamp());
  out.holding_bar = in.holding_bar();
  out.holding_object = in.holding_object();
  out.busy = in.busy();
  out.last_command_id = in.last_command_id();
  out.last_succeeded = in.last_succeeded();
  out.last_result = in.last_result();
  return out;
}

}  // namespace attendant::msg
