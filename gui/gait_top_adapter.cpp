#include "gui/gait_top_adapter.h"

#include <algorithm>

namespace attendant::gui {
namespace {

widgets::GaitFootPose footPose(const msg::GaitFootstep& step) {
  return {step.pose.x, step.pose.y, step.pose.yaw, step.left};
}

QPointF point(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

// > 0 when o -> a -> b turns counter-clockwise.
double cross(const QPointF& o, const QPointF& a, const QPointF& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

SoleSize soleSize(const Config& config) {
  return {config.getDouble("gait.foot_length"), config.getDouble("gait.foot_width")};
}

QPolygonF convexHull(QVector<QPointF> points) {
  std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return QPolygonF(points);
  // Monotone chain: the lower hull left to right, then the upper one back.
  QVector<QPointF> hull(2 * points.size());
  int k = 0;
  for (const QPointF& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (int i = points.size() - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first again
  return QPolygonF(hull);
}

widgets::GaitTopState gaitTopState(const msg::GaitState& g, const SoleSize& sole) {
  widgets::GaitTopState s;
  s.time_s = g.header.stamp.toSeconds();
  s.heading = g.heading;
  s.left_foot = footPose(g.left_foot);
  s.right_foot = footPose(g.right_foot);
  s.left_on_ground = g.support != msg::GaitState::Support::kRight;
  s.right_on_ground = g.support != msg::GaitState::Support::kLeft;
  s.planned.reserve(g.footsteps.size());
  for (const msg::GaitFootstep& step : g.footsteps) s.planned.push_back(footPose(step));
  s.foot_length = sole.length;
  s.foot_width = sole.width;
  QVector<QPointF> corners;
  if (s.left_on_ground) corners << soleOutline(s.left_foot, sole.length, sole.width);
  if (s.right_on_ground) corners << soleOutline(s.right_foot, sole.length, sole.width);
  s.support_polygon = convexHull(corners);
  s.zmp_reference = point(g.zmp_reference);
  s.zmp_actual = point(g.zmp_actual);
  s.cog = point(g.cog_position);
  return s;
}

}  // namespace attendant::gui
