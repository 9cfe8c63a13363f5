#include "gui/escort_overlay_adapter.h"

#include <QColor>
#include <QLineF>
#include <cmath>

#include "backend/core/geometry.h"

namespace attendant::gui {
namespace {

using widgets::OverlayItem;

const QColor kBarColor(255, 40, 40);
const QColor kBarParticleColor(0, 220, 255, 170);
// White: every hue is taken, the skeletons' by body id among them.
const QColor kStraightEdgeColor(255, 255, 255, 230);
constexpr double kStraightEdgeWidth = 1.5;  // pixels: thinner than the model's lines
const QColor kFaceParticleColor(255, 70, 255, 150);
const QColor kFaceEstimateColor(255, 140, 255);
const QColor kFaceFoundColor(60, 255, 90);
const QColor kGestureColor(255, 210, 0);
const QColor kGestureIdleColor(200, 200, 200);
const QColor kFeatureColor(190, 255, 120, 170);
const QColor kObstacleStopColor(255, 30, 30);
const QColor kObstacleColor(255, 150, 0);

// A face's extent around the estimated position (m): its box in the image.
constexpr double kFaceHalfWidth = 0.08;
constexpr double kFaceHalfHeight = 0.11;
constexpr double kArrowHead = 12.0;                 // pixels
constexpr double kArrowHeadAngle = degToRad(25.0);  // rad, either side of the shaft
constexpr double kCrossHalf = 6.0;                  // pixels

OverlayItem text(const QPointF& at, const QColor& color, const QString& label) {
  return {OverlayItem::Kind::kText, {at}, color, 1.0, label};
}

OverlayItem dots(const QColor& color, double diameter) {
  return {OverlayItem::Kind::kPoints, {}, color, diameter, {}};
}

// Shaft and two head strokes at `to`.
OverlayItem arrow(const QPointF& from, const QPointF& to, const QColor& color, double width) {
  OverlayItem item{OverlayItem::Kind::kLines, {from, to}, color, width, {}};
  const QPointF along = to - from;
  const double length = std::hypot(along.x(), along.y());
  if (length < 1e-6) return item;
  const double angle = std::atan2(along.y(), along.x()) + kPi;  // pointing back along the shaft
  for (double side : {-kArrowHeadAngle, kArrowHeadAngle}) {
    const double a = angle + side;
    item.points << to << to + QPointF(std::cos(a), std::sin(a)) * kArrowHead;
  }
  return item;
}

QString gestureName(msg::GestureKind kind) {
  return QString::fromLatin1(msg::gestureKindName(kind)).replace('_', ' ');
}

}  // namespace

widgets::OverlayLayer barModelLayer(const msg::WheelchairEstimate& estimate,
                                    const std::vector<ModelSegment>& edges,
                                    const BaseProjection& camera) {
  widgets::OverlayLayer layer{kBarModelLayer, {}};
  const Eigen::Isometry3d base_from_model = estimate.pose.toIsometry();
  QColor color = kBarColor;
  if (!estimate.converged) color.setAlpha(130);
  OverlayItem lines{OverlayItem::Kind::kLines, {}, color, estimate.converged ? 2.5 : 1.2, {}};
  for (const ModelSegment& edge : edges) {
    const auto segment =
        camera.projectSegment(base_from_model * edge.from, base_from_model * edge.to);
    if (segment) lines.points << segment->first << segment->second;
  }
  if (!lines.points.isEmpty()) layer.items.append(lines);
  if (const auto centre = camera.project(estimate.grip_bar.translation())) {
    const QString label =
        estimate.converged
            ? QString("bar p %1, %2 lines").arg(estimate.confidence, 0, 'f', 2).arg(estimate.lines)
            : QString("bar searching (%1 cm)").arg(estimate.spread_xy * 100.0, 0, 'f', 0);
    layer.items.append(text(*centre + QPointF(-40, -22), kBarColor, label));
  }
  return layer;
}

widgets::OverlayLayer barParticleLayer(const msg::ParticleSet& particles,
                                       const Eigen::Vector3d& bar_centre,
                                       const BaseProjection& camera) {
  widgets::OverlayLayer layer{kBarParticleLayer, {}};
  OverlayItem cloud = dots(kBarParticleColor, 3.0);
  for (const msg::Particle& p : particles.particles) {
    const Pose2D pose{p.position.x(), p.position.y(), p.yaw};
    if (const auto pixel = camera.project(pose.toIsometry() * bar_centre)) cloud.points << *pixel;
  }
  if (!cloud.points.isEmpty()) layer.items.append(cloud);
  return layer;
}

widgets::OverlayLayer straightEdgeLayer(const msg::WheelchairEstimate& estimate) {
  widgets::OverlayLayer layer{kStraightEdgeLayer, {}};
  OverlayItem lines{OverlayItem::Kind::kLines, {}, kStraightEdgeColor, kStraightEdgeWidth, {}};
  lines.points.reserve(2 * static_cast<int>(estimate.edges.size()));
  for (const msg::ImageSegment& edge : estimate.edges) {
    lines.points << QPointF(edge.from.x(), edge.from.y()) << QPointF(edge.to.x(), edge.to.y());
  }
  if (!lines.points.isEmpty()) layer.items.append(lines);
  return layer;
}

widgets::OverlayLayer faceFilterLayer(const msg::FaceEstimate* estimate,
                                      const msg::ParticleSet* particles,
                                      const BaseProjection& camera) {
  widgets::OverlayLayer layer{kFaceFilterLayer, {}};
  if (particles != nullptr) {
    OverlayItem cloud = dots(kFaceParticleColor, 3.0);
    for (const msg::Particle& p : particles->particles) {
      if (const auto pixel = camera.project(p.position)) cloud.points << *pixel;
    }
    if (!cloud.points.isEmpty()) layer.items.append(cloud);
  }
  if (estimate == nullptr) return layer;
  const auto centre = camera.project(estimate->position);
  if (!centre) return layer;
  const QColor color = estimate->found ? kFaceFoundColor : kFaceEstimateColor;
  layer.items.append({OverlayItem::Kind::kLines,
                      {*centre - QPointF(kCrossHalf, 0), *centre + QPointF(kCrossHalf, 0),
                       *centre - QPointF(0, kCrossHalf), *centre + QPointF(0, kCrossHalf)},
                      color,
                      2.0,
                      {}});
  const QString weights =
      QString("w %1/%2").arg(estimate->weight_sum, 0, 'f', 2).arg(estimate->threshold, 0, 'f', 2);
  if (!estimate->found) {
    layer.items.append(text(*centre + QPointF(10, -8), color, "face " + weights));
    return layer;
  }
  const double depth = camera.depthOf(estimate->position);
  const QPointF half(camera.camera().fx * kFaceHalfWidth / depth,
                     camera.camera().fy * kFaceHalfHeight / depth);
  layer.items.append({OverlayItem::Kind::kRect, {*centre - half, *centre + half}, color, 2.5, {}});
  const QString label = estimate->looking_back ? "FACE FOUND, looking back" : "FACE FOUND";
  layer.items.append(text(*centre + QPointF(-half.x(), -half.y() - 6), color, label));
  layer.items.append(text(*centre + QPointF(-half.x(), half.y() + 16), color, weights));
  return layer;
}

widgets::OverlayLayer gestureLayer(const msg::Gesture& gesture, const BaseProjection& camera) {
  widgets::OverlayLayer layer{kGestureLayer, {}};
  OverlayItem features = dots(kFeatureColor, 3.0);
  for (const Eigen::Vector3f& p : gesture.points) {
    if (const auto pixel = camera.project(p.cast<double>())) features.points << *pixel;
  }
  if (!features.points.isEmpty()) layer.items.append(features);
  if (gesture.kind == msg::GestureKind::kRaiseHand || gesture.raw == msg::GestureKind::kRaiseHand) {
    // The emergency stop skips the arm analysis: there is no hand to draw.
    const bool confirmed = gesture.kind == msg::GestureKind::kRaiseHand;
    layer.items.append(text(QPointF(12, 24), confirmed ? kObstacleStopColor : kGestureColor,
                            QString("%1 (%2 points in the robot's space)")
                                .arg(confirmed ? "RAISED HAND: STOP" : "raised hand?")
                                .arg(gesture.robot_points)));
    return layer;
  }
  // Hand and shoulder stay zero when the recogniser did not get that far.
  const bool found = !gesture.hand.isZero() && !gesture.shoulder.isZero() &&
                     (gesture.shoulder - gesture.hand).norm() > 1e-6;
  if (!found) return layer;
  const auto hand = camera.project(gesture.hand);
  const auto shoulder = camera.project(gesture.shoulder);
  if (!hand || !shoulder) return layer;
  const bool confirmed = gesture.kind != msg::GestureKind::kNone;
  const QColor color = confirmed ? kGestureColor : kGestureIdleColor;
  layer.items.append(arrow(*hand, *shoulder, color, confirmed ? 3.0 : 2.0));
  QString label = QString("phi %1\u00b0").arg(gesture.phi_deg, 0, 'f', 0);
  if (confirmed) {
    label += "  " + gestureName(gesture.kind).toUpper();
  } else if (gesture.raw != msg::GestureKind::kNone) {
    label += "  (" + gestureName(gesture.raw) + "?)";
  }
  layer.items.append(text(*hand + QPointF(8, 18), color, label));
  return layer;
}

widgets::OverlayLayer obstacleLayer(const msg::ObstacleEstimate& obstacle,
                                    const BaseProjection& camera) {
  widgets::OverlayLayer layer{kObstacleLayer, {}};
  if (!obstacle.found) return layer;
  const auto pixel = camera.project(obstacle.nearest);
  if (!pixel) return layer;
  const QColor color = obstacle.stop ? kObstacleStopColor : kObstacleColor;
  OverlayItem point = dots(color, 10.0);
  point.points << *pixel;
  layer.items.append(point);
  layer.items.append(text(*pixel + QPointF(10, -8), color,
                          QString("obstacle %1 m%2")
                              .arg(obstacle.distance, 0, 'f', 2)
                              .arg(obstacle.stop ? "  STOP" : "")));
  return layer;
}

}  // namespace attendant::gui
