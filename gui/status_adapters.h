// Operation messages -> plain widget data: event rows, attitude samples and
// the diagnostics summary.
#pragma once

#include <QString>

#include "backend/msgs/escort_msgs.h"
#include "backend/msgs/operation_msgs.h"
#include "backend/runtime/latency_stats.h"
#include "widgets/attitude_monitor_view.h"
#include "widgets/diagnostics_bar.h"
#include "widgets/event_entry.h"
#include "widgets/gait_view.h"

namespace attendant::gui {

widgets::EventEntry eventEntry(const msg::Event& event);
widgets::EventEntry speechEntry(const msg::Speech& speech);
// Pitch and its statistics in degrees, for reading at a glance.
widgets::AttitudeSample attitudeSample(const msg::AttitudeMonitor& monitor);
widgets::GaitSample gaitSample(const msg::GaitState& gait);
// `diagnostics` may be null before the first /diagnostics message.
widgets::DiagnosticsSummary diagnosticsSummary(const msg::Diagnostics* diagnostics,
                                               const QString& source, double sim_time_s,
                                               const LatencyStats::Summary& gui_frames);

}  // namespace attendant::gui
