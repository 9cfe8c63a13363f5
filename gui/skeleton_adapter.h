// Tracked skeletons -> camera overlay layers ("skeletons": bones and joints,
// "ids": body ids at the head).
#pragma once

#include <QVector>
#include <map>
#include <optional>

#include "backend/msgs/sensor_msgs.h"
#include "gui/camera_projection.h"
#include "widgets/overlay_types.h"

namespace attendant::gui {

inline const QString kSkeletonLayer = QStringLiteral("skeletons");
inline const QString kIdLayer = QStringLiteral("ids");

// The colour of a body id, stable across frames.
QColor bodyColor(std::uint32_t body_id);
// Both layers; untracked joints and bones touching them are left out,
// inferred joints are drawn thinner. With recognition decisions (body id ->
// accepted as the user) the user is drawn orange-red and others dark grey, as
// in the thesis; bodies without a decision keep their id colour.
// The body whose tracked joint is nearest `pixel` (the operator's click),
// if one is within `max_distance_px`.
std::optional<std::uint32_t> bodyAt(const msg::Skeletons& skeletons, const CameraProjection& camera,
                                    const QPointF& pixel, double max_distance_px = 40.0);

QVector<widgets::OverlayLayer> skeletonLayers(const msg::Skeletons& skeletons,
                                              const CameraProjection& camera,
                                              const std::map<std::uint32_t, bool>& decisions = {});

}  // namespace attendant::gui
