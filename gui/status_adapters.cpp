#include "gui/status_adapters.h"

#include <cmath>

#include "gui/qt_text.h"

namespace attendant::gui {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

}  // namespace

widgets::EventEntry eventEntry(const msg::Event& event) {
  return {event.header.stamp.toSeconds(), qs(event.kind), qs(event.source), qs(event.detail)};
}

widgets::EventEntry speechEntry(const msg::Speech& speech) {
  return {speech.header.stamp.toSeconds(), "speech", "robot", qs(speech.text)};
}

widgets::AttitudeSample attitudeSample(const msg::AttitudeMonitor& m) {
  widgets::AttitudeSample sample;
  sample.time_s = m.header.stamp.toSeconds();
  sample.pitch_deg = m.theta * kDegPerRad;
  sample.mu_deg = m.mu * kDegPerRad;
  sample.sigma_deg = m.sigma * kDegPerRad;
  sample.distance = m.d;
  sample.threshold = m.threshold;
  using S = widgets::AttitudeSample::State;
  switch (m.state) {
    case msg::AttitudeMonitor::State::kIdle:
      sample.state = S::kIdle;
      break;
    case msg::AttitudeMonitor::State::kLearning:
      sample.state = S::kLearning;
      break;
    case msg::AttitudeMonitor::State::kMonitoring:
      sample.state = S::kMonitoring;
      break;
    case msg::AttitudeMonitor::State::kOutlier:
      sample.state = S::kOutlier;
      break;
  }
  if (m.outlier) sample.state = S::kOutlier;
  return sample;
}

widgets::GaitSample gaitSample(const msg::GaitState& g) {
  widgets::GaitSample sample;
  sample.time_s = g.header.stamp.toSeconds();
  sample.zmp_reference_y = g.zmp_reference.y();
  sample.zmp_actual_y = g.zmp_actual.y();
  sample.cog_y = g.cog_position.y();
  sample.push_offset_x = g.push_offset.x();
  sample.hand_force = g.hand_force;
  using S = widgets::GaitSample::Support;
  sample.support = g.support == msg::GaitState::Support::kLeft    ? S::kLeft
                   : g.support == msg::GaitState::Support::kRight ? S::kRight
                                                                  : S::kDouble;
  sample.walking = g.walking;
  sample.motion = qs(g.motion);
  return sample;
}

widgets::DiagnosticsSummary diagnosticsSummary(const msg::Diagnostics* d, const QString& source,
                                               double sim_time_s,
                                               const LatencyStats::Summary& gui_frames) {
  widgets::DiagnosticsSummary summary;
  summary.source = source;
  summary.sim_time_s = sim_time_s;
  summary.gui_frame_p50_ms = gui_frames.p50_ms;
  summary.gui_frame_p99_ms = gui_frames.p99_ms;
  summary.gui_frames = gui_frames.count;
  if (d == nullptr) return summary;
  summary.step_rate_hz = d->step_rate_hz;
  summary.real_time_factor = d->real_time_factor;
  summary.end_to_end_p50_ms = d->end_to_end_p50_ms;
  summary.end_to_end_p99_ms = d->end_to_end_p99_ms;
  for (const auto& stage : d->stages) {
    summary.stages.append({qs(stage.stage), stage.p50_ms, stage.p99_ms, stage.count});
  }
  for (const auto& drop : d->drops) summary.drops.append({qs(drop.topic), drop.dropped});
  return summary;
}

}  // namespace attendant::gui
