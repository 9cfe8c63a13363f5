#include "backend/msgs/convert.h"

namespace attendant::msg {

std::string commandKindName(CommandKind kind) { return ::attendant::Command_Kind_Name(kind); }

bool parseCommandKind(const std::string& name, CommandKind* kind) {
  return ::attendant::Command_Kind_Parse(name, kind) &&
         *kind != ::attendant::Command_Kind_KIND_UNSPECIFIED;
}

bool isEnrollmentCommand(CommandKind kind) {
  return kind == ::attendant::Command_Kind_ENROLL_START ||
         kind == ::attendant::Command_Kind_ENROLL_CANCEL ||
         kind == ::attendant::Command_Kind_ENROLL_DELETE;
}

std::string commandSourceName(CommandSource source) {
  return ::attendant::Command_Source_Name(source);
}

void toProto(const Command& in, ::attendant::Command* out) {
  out->set_id(in.id);
  toProto(in.stamp, out->mutable_timestamp());
  out->set_kind(in.kind);
  out->set_source(in.source);
  out->set_issuer(in.issuer);
  out->set_argument(in.argument);
}

Command fromProto(const ::attendant::Command& in) {
  return {in.id(), fromProto(in.timestamp()), in.kind(), in.source(), in.issuer(), in.argument()};
}

void toProto(const CommandReply& in, ::attendant::CommandReply* out) {
  out->set_command_id(in.command_id);
  out->set_accepted(in.accepted);
  out->set_reason(in.reason);
  out->set_state_after(in.state_after);
}

CommandReply fromProto(const ::attendant::CommandReply& in) {
  return {in.command_id(), in.accepted(), in.reason(), in.state_after()};
}

void toProto(const BehaviorState& in, ::attendant::BehaviorState* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_behavior(in.behavior);
  out->set_state(in.state);
  out->set_reason(in.reason);
  toProto(in.since, out->mutable_since());
  for (const auto& command : in.allowed_commands) out->add_allowed_commands(command);
}

BehaviorState fromProto(const ::attendant::BehaviorState& in) {
  BehaviorState out;
  out.header.stamp = fromProto(in.timestamp());
  out.behavior = in.behavior();
  out.state = in.state();
  out.reason = in.reason();
  out.since = fromProto(in.since());
  out.allowed_commands.assign(in.allowed_commands().begin(), in.allowed_commands().end());
  return out;
}

void toProto(const Speech& in, ::attendant::Speech* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_text(in.text);
}

Speech fromProto(const ::attendant::Speech& in) {
  Speech out;
  out.header.stamp = fromProto(in.timestamp());
  out.text = in.text();
  return out;
}

void toProto(const Event& in, ::attendant::Event* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_kind(in.kind);
  out->set_detail(in.detail);
  out->set_source(in.source);
}

Event fromProto(const ::attendant::Event& in) {
  Event out;
  out.header.stamp = fromProto(in.timestamp());
  out.kind = in.kind();
  out.detail = in.detail();
  out.source = in.source();
  return out;
}

void toProto(const Diagnostics& in, ::attendant::Diagnostics* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  for (const StageLatency& stage : in.stages) {
    auto* s = out->add_stages();
    s->set_stage(stage.stage);
    s->set_p50_ms(stage.p50_ms);
    s->set_p99_ms(stage.p99_ms);
    s->set_count(stage.count);
  }
  out->set_end_to_end_p50_ms(in.end_to_end_p50_ms);
  out->set_end_to_end_p99_ms(in.end_to_end_p99_ms);
  for (const TopicDrops& drops : in.drops) {
    auto* d = out->add_drops();
    d->set_topic(drops.topic);
    d->set_dropped(drops.dropped);
  }
  out->set_step_rate_hz(in.step_rate_hz);
  out->set_real_time_factor(in.real_time_factor);
}

Diagnostics fromProto(const ::attendant::Diagnostics& in) {
  Diagnostics out;
  out.header.stamp = fromProto(in.timestamp());
  for (const auto& s : in.stages())
    out.stages.push_back({s.stage(), s.p50_ms(), s.p99_ms(), s.count()});
  out.end_to_end_p50_ms = in.end_to_end_p50_ms();
  out.end_to_end_p99_ms = in.end_to_end_p99_ms();
  for (const auto& d : in.drops()) out.drops.push_back({d.topic(), d.dropped()});
  out.step_rate_hz = in.step_rate_hz();
  out.real_time_factor = in.real_time_factor();
  return out;
}

void toProto(const AttitudeMonitor& in, ::attendant::AttitudeMonitor* out) {
  toProto(in.header.stamp, out->mutable_timestamp());
  out->set_theta(in.theta);
  out->set_mu(in.mu);
  out->set_sigma(in.sigma);
  out->set_d(in.d);
  out->set_threshold(in.threshold);
  out->set_state(static_cast<::attendant::AttitudeMonitor_State>(in.state));
  out->set_outlier(in.outlier);
}

AttitudeMonitor fromProto(const ::attendant::AttitudeMonitor& in) {
  AttitudeMonitor out;
  out.header.stamp = fromProto(in.timestamp());
  out.theta = in.theta();
  out.mu = in.mu();
  out.sigma = in.sigma();
  out.d = in.d();
  out.threshold = in.threshold();
  out.state = static_cast<AttitudeMonitor::State>(in.state());
  out.outlier = in.outlier();
  return out;
}

}  // namespace attendant::msg
