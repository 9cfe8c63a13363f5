#include "gui/dress_patch_adapter.h"

#include <cmath>

#include <QColor>

namespace attendant::gui {

widgets::OverlayLayer dressPatchLayer(const msg::Skeletons& skeletons,
                                      const CameraProjection& camera, const QSize& image_size,
                                      int patch_size) {
  widgets::OverlayLayer layer{kDressPatchLayer, {}};
  const int n = patch_size < 1 ? 1 : patch_size | 1;
  const int half = n / 2;
  // White shows on any dress colour; the skeleton layer tells the bodies apart.
  const QColor color(255, 255, 255, 230);
  for (const msg::Skeleton& body : skeletons.bodies) {
    for (int j = 0; j < msg::kJointCount; ++j) {
      if (body.states[j] != msg::JointState::kTracked) continue;
      const auto pixel = camera.project(body.joints[j]);
      if (!pixel) continue;
      const long left = std::lround(pixel->x()) - half;
      const long top = std::lround(pixel->y()) - half;
      if (left < 0 || top < 0 || left + n > image_size.width() || top + n > image_size.height()) {
        continue;
      }
      // Pixel centres are at integers: the patch's outer edges lie half a
      // pixel beyond its first and last pixel.
      const QPointF top_left(left - 0.5, top - 0.5);
      layer.items.append({widgets::OverlayItem::Kind::kRect,
                          {top_left, top_left + QPointF(n, n)},
                          color,
                          1.0,
                          {}});
    }
  }
  return layer;
}

}  // namespace attendant::gui
