#include "gui/camera_projection.h"

#include "backend/core/geometry.h"

namespace attendant::gui {
namespace {

constexpr double kMinDepth = 0.05;  // m; closer points are not projected

}  // namespace

CameraProjection CameraProjection::kinectFor(int width, int height) {
  const double sx = width / 640.0;
  const double sy = height / 480.0;
  return CameraProjection{525.0 * sx, 525.0 * sy, (319.5 + 0.5) * sx - 0.5,
                          (239.5 + 0.5) * sy - 0.5};
}

std::optional<QPointF> CameraProjection::project(const Eigen::Vector3d& p) const {
  if (!(p.z() > kMinDepth)) return std::nullopt;
  return QPointF(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
}

Eigen::Isometry3d cameraMountFromConfig(const Config& config, const std::string& behavior) {
  Eigen::Vector3d offset;
  double pitch_down = 0.0;
  if (behavior == "escort") {
    offset = {config.getDouble("escort.camera_x"), config.getDouble("escort.camera_y"),
              config.getDouble("escort.camera_z")};
    pitch_down = degToRad(config.getDouble("escort.camera_pitch_deg"));
  } else {
    offset = {config.getDouble("following.camera.x"), config.getDouble("following.camera.y"),
              config.getDouble("following.camera.z")};
    pitch_down = config.getDouble("following.camera.pitch");
  }
  // Camera body (x forward, y left, z up) pitched down about its y axis;
  // the optical frame in it.
  Eigen::Isometry3d body_from_optical = Eigen::Isometry3d::Identity();
  body_from_optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return makeTransform(offset, 0.0, pitch_down, 0.0) * body_from_optical;
}

std::optional<std::pair<QPointF, QPointF>> BaseProjection::projectSegment(
    const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const auto a = project(from);
  const auto b = project(to);
  if (!a || !b) return std::nullopt;
  return std::make_pair(*a, *b);
}

}  // namespace attendant::gui
