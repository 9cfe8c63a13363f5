#include "gui/skeleton_adapter.h"

#include <QColor>
#include <array>
#include <cmath>
#include <utility>

namespace attendant::gui {
namespace {

using msg::Joint;

// Bones of the Kinect v1 skeleton as joint pairs.
constexpr std::array<std::pair<Joint, Joint>, 19> kBones{{
    {Joint::kHipCenter, Joint::kSpine},          {Joint::kSpine, Joint::kShoulderCenter},
    {Joint::kShoulderCenter, Joint::kHead},      {Joint::kShoulderCenter, Joint::kShoulderLeft},
    {Joint::kShoulderLeft, Joint::kElbowLeft},   {Joint::kElbowLeft, Joint::kWristLeft},
    {Joint::kWristLeft, Joint::kHandLeft},       {Joint::kShoulderCenter, Joint::kShoulderRight},
    {Joint::kShoulderRight, Joint::kElbowRight}, {Joint::kElbowRight, Joint::kWristRight},
    {Joint::kWristRight, Joint::kHandRight},     {Joint::kHipCenter, Joint::kHipLeft},
    {Joint::kHipLeft, Joint::kKneeLeft},         {Joint::kKneeLeft, Joint::kAnkleLeft},
    {Joint::kAnkleLeft, Joint::kFootLeft},       {Joint::kHipCenter, Joint::kHipRight},
    {Joint::kHipRight, Joint::kKneeRight},       {Joint::kKneeRight, Joint::kAnkleRight},
    {Joint::kAnkleRight, Joint::kFootRight},
}};

}  // namespace

QColor bodyColor(std::uint32_t body_id) {
  // Golden-angle hues keep neighbouring ids apart.
  const int hue = static_cast<int>((body_id * 137u) % 360u);
  return QColor::fromHsv(hue, 200, 255);
}

QVector<widgets::OverlayLayer> skeletonLayers(const msg::Skeletons& skeletons,
                                              const CameraProjection& camera,
                                              const std::map<std::uint32_t, bool>& decisions) {
  widgets::OverlayLayer bones{kSkeletonLayer, {}};
  widgets::OverlayLayer ids{kIdLayer, {}};
  for (const msg::Skeleton& body : skeletons.bodies) {
    const auto decision = decisions.find(body.body_id);
    const QColor color = decision == decisions.end() ? bodyColor(body.body_id)
                         : decision->second          ? QColor(255, 90, 40)
                                                     : QColor(120, 124, 132);
    std::array<std::optional<QPointF>, msg::kJointCount> pixels;
    for (int j = 0; j < msg::kJointCount; ++j) {
      if (body.states[j] != msg::JointState::kNotTracked)
        pixels[j] = camera.project(body.joints[j]);
    }
    widgets::OverlayItem tracked{widgets::OverlayItem::Kind::kLines, {}, color, 3.0, {}};
    widgets::OverlayItem inferred{
        widgets::OverlayItem::Kind::kLines, {}, color.darker(150), 1.5, {}};
    for (const auto& [a, b] : kBones) {
      const int ia = static_cast<int>(a);
      const int ib = static_cast<int>(b);
      if (!pixels[ia] || !pixels[ib]) continue;
      const bool both_tracked = body.states[ia] == msg::JointState::kTracked &&
                                body.states[ib] == msg::JointState::kTracked;
      auto& item = both_tracked ? tracked : inferred;
      item.points << *pixels[ia] << *pixels[ib];
    }
    widgets::OverlayItem joints{
        widgets::OverlayItem::Kind::kPoints, {}, color.lighter(130), 6.0, {}};
    for (const auto& pixel : pixels) {
      if (pixel) joints.points << *pixel;
    }
    for (auto* item : {&tracked, &inferred, &joints}) {
      if (!item->points.isEmpty()) bones.items.append(*item);
    }
    const auto& head = pixels[static_cast<int>(Joint::kHead)];
    if (head) {
      ids.items.append(widgets::OverlayItem{
          widgets::OverlayItem::Kind::kText,
          {*head + QPointF(-10, -34)},
          color,
          1.0,
          QString("id %1%2")
              .arg(body.body_id)
              .arg(decision != decisions.end() && decision->second ? " USER" : "")});
    }
  }
  return {bones, ids};
}

std::optional<std::uint32_t> bodyAt(const msg::Skeletons& skeletons, const CameraProjection& camera,
                                    const QPointF& pixel, double max_distance_px) {
  std::optional<std::uint32_t> best;
  double best_distance = max_distance_px;
  for (const auto& body : skeletons.bodies) {
    for (int j = 0; j < msg::kJointCount; ++j) {
      if (body.states[j] == msg::JointState::kNotTracked) continue;
      const auto at = camera.project(body.joints[j]);
      if (!at) continue;
      const double distance = std::hypot(at->x() - pixel.x(), at->y() - pixel.y());
      if (distance <= best_distance) {
        best = body.body_id;
        best_distance = distance;
      }
    }
  }
  return best;
}

}  // namespace attendant::gui
