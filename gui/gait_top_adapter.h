// GaitState -> the Gait view's top view: the feet, the planned steps and the
// support polygon, all in the gait's walking frame (odom), as the message has them.
#pragma once

#include <QPolygonF>
#include <QVector>

#include "backend/core/config/config.h"
#include "backend/msgs/escort_msgs.h"
#include "widgets/gait_top_view.h"

namespace attendant::gui {

// The sole the gait generator plans with (gait.foot_length, gait.foot_width).
struct SoleSize {
  double length = 0.24;  // m
  double width = 0.14;   // m
};
SoleSize soleSize(const Config& config);

// Counter-clockwise convex hull; fewer than three distinct points come back as they are.
QPolygonF convexHull(QVector<QPointF> points);

// The support polygon is the hull of the soles carrying weight: the stance
// foot in single support, both feet in double support.
widgets::GaitTopState gaitTopState(const msg::GaitState& gait, const SoleSize& sole);

}  // namespace attendant::gui
