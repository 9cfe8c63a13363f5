// Tracked skeletons -> the squares the dress-colour modality samples
// ("dress" layer): the recognition takes an n x n pixel patch (n = 5
// by default, recognition.dress.patch_size) around each of the 20 joints
// projected into the colour image and compares their hue and saturation
// histograms with the enrollment's.
#pragma once

#include <QSize>

#include "backend/msgs/sensor_msgs.h"
#include "gui/camera_projection.h"
#include "widgets/overlay_types.h"

namespace attendant::gui {

inline const QString kDressPatchLayer = QStringLiteral("dress");

// One white square outline per sampled patch: only tracked joints (not
// inferred ones), centred on the joint's pixel rounded to the nearest
// integer, and only where the whole patch lies inside an image of
// `image_size`, as recognition::DressColourFeatures does. An even
// `patch_size` grows by one, as there.
widgets::OverlayLayer dressPatchLayer(const msg::Skeletons& skeletons,
                                      const CameraProjection& camera, const QSize& image_size,
                                      int patch_size = 5);

}  // namespace attendant::gui
