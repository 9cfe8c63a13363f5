// Projection into the colour image for every camera overlay: the pinhole
// model of the optical frame, the camera's mount on the robot and both
// together for the base-frame estimates of the escort perception.
#pragma once

#include <Eigen/Geometry>
#include <QPointF>
#include <optional>
#include <string>
#include <utility>

#include "backend/core/config/config.h"

namespace attendant::gui {

// Pinhole projection of the camera optical frame (x right, y down, z
// forward, m) into image pixels.
struct CameraProjection {
  double fx = 525.0;  // pixels
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;

  // The simulator's Kinect v1 intrinsics, scaled to the image size the
  // console receives (the messages carry no calibration yet).
  static CameraProjection kinectFor(int width, int height);
  // Nothing for points at or behind the image plane.
  std::optional<QPointF> project(const Eigen::Vector3d& optical) const;
};

// The RGB-D camera's optical frame (x right, y down, z forward) in the base
// frame, from the calibration in the config: the humanoid's head camera
// (escort.camera_*) for the escort behaviour, else the base's chest camera
// (following.camera.*). The image messages carry no mount. The same mount
// as the escort perception's (perception::baseFromOpticalMount).
Eigen::Isometry3d cameraMountFromConfig(const Config& config, const std::string& behavior);

// Base-frame points (x forward, y left, z up, m) into image pixels: the
// escort perception publishes its estimates in the base frame.
class BaseProjection {
 public:
  BaseProjection(const CameraProjection& camera, const Eigen::Isometry3d& base_from_optical)
      : camera_(camera), optical_from_base_(base_from_optical.inverse()) {}

  std::optional<QPointF> project(const Eigen::Vector3d& base_point) const {
    return camera_.project(optical_from_base_ * base_point);
  }
  // Both ends, or nothing when either is behind the camera (the overlays'
  // segments are short and in front, so no clipping is needed).
  std::optional<std::pair<QPointF, QPointF>> projectSegment(const Eigen::Vector3d& from,
                                                            const Eigen::Vector3d& to) const;
  // Distance from the camera along its optical axis, m.
  double depthOf(const Eigen::Vector3d& base_point) const {
    return (optical_from_base_ * base_point).z();
  }
  const CameraProjection& camera() const { return camera_; }

 private:
  CameraProjection camera_;
  Eigen::Isometry3d optical_from_base_;
};

}  // namespace attendant::gui
