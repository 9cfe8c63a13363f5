// Plain data the 3D scene view draws. Two frames: the fixed world frame
// ("odom": x, y on the floor, z up) and the robot frame (base: x forward,
// y left, z up), which the view places at the robot's latest world pose.
// Metres and radians throughout.
#pragma once

#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>
#include <cstdint>
#include <vector>

namespace attendant::widgets {

struct ScenePose {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad, about z
};

enum class SceneRobotKind { kBase, kHumanoid };

// Coloured points, already thinned for display (robot frame).
struct SceneCloud {
  std::vector<float> xyz;         // m, three per point
  std::vector<std::uint8_t> rgb;  // three per point, same order
  std::size_t size() const { return xyz.size() / 3; }
};

// A person as an upright cylinder standing at (x, y) (world frame), with the
// track's recent positions as a trail. A valid `outline` draws a ring of
// that colour round the cylinder's top and foot and colours the trail, so a
// dark person stays visible against the dark background.
struct ScenePerson {
  std::uint32_t id = 0;
  double x = 0.0;        // m
  double y = 0.0;        // m
  double height = 1.7;   // m
  double radius = 0.22;  // m
  QColor color;
  QColor outline;  // invalid: no rings, the trail a little lighter than `color`
  bool is_user = false;
  QVector<QPointF> trail;  // m, world frame, oldest first
  // The skeleton the camera associates with the track (0: not in the camera
  // view now), so a click on the person can pick them for enrollment.
  std::uint32_t skeleton_body_id = 0;
};

// A sampled estimate (robot frame), e.g. a particle filter: points, or pose
// arrows on the floor plane when every particle has a heading.
struct SceneParticles {
  std::vector<float> xyz;  // m, three per particle
  std::vector<float> yaw;  // rad about z, one per particle; empty: draw points
  QColor color;
};

// An occupancy grid in its own frame (for SLAM, "map"), ROS convention:
// row-major from cell (0, 0), x along a row; -1 unknown, 0 free .. 100
// occupied. Drawn on the floor, placed in the world frame by a separate pose
// so a new map<-odom does not rebuild it.
struct SceneOccupancyGrid {
  std::uint32_t width = 0;   // cells along x
  std::uint32_t height = 0;  // cells along y
  double resolution = 0.05;  // m per cell
  double origin_x = 0.0;     // m, corner of cell (0, 0) in the grid's frame
  double origin_y = 0.0;     // m
  std::vector<std::int8_t> cells;
  bool empty() const {
    return width == 0 || height == 0 || cells.size() != std::size_t{width} * height;
  }
};

// A footprint on the floor (world frame).
struct SceneFootstep {
  ScenePose pose;
  bool left = true;
  bool planned = true;  // false for the feet standing now
};

}  // namespace attendant::widgets
