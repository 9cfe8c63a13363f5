#include "gui/scene_adapter.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "backend/core/geometry.h"
#include "gui/camera_projection.h"

namespace attendant::gui {
namespace {

bool consistent(const msg::RawImage& image, std::uint32_t bytes_per_pixel) {
  return image.width > 0 && image.height > 0 && image.step >= image.width * bytes_per_pixel &&
         image.data.size() >= static_cast<std::size_t>(image.step) * image.height;
}

// Height above the floor (m) -> blue (floor) .. green .. yellow (2 m and up).
void heightColor(float z, std::uint8_t* rgb) {
  const float t = std::clamp(z / 2.0f, 0.0f, 1.0f);
  const float r = t < 0.5f ? 0.0f : (t - 0.5f) * 2.0f;
  const float g = t < 0.5f ? t * 2.0f : 1.0f;
  const float b = t < 0.5f ? 1.0f - t * 2.0f : 0.0f;
  rgb[0] = static_cast<std::uint8_t>(60.0f + 195.0f * r);
  rgb[1] = static_cast<std::uint8_t>(60.0f + 195.0f * g);
  rgb[2] = static_cast<std::uint8_t>(60.0f + 195.0f * b);
}

}  // namespace

int depthStride(int width, int height, std::size_t max_points) {
  if (width <= 0 || height <= 0 || max_points == 0) return 1;
  int stride = std::max(
      1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(width) * height / max_points))));
  // The ceiling of a square root can still leave a few too many samples.
  auto samples = [&](int s) {
    return static_cast<std::size_t>((width + s - 1) / s) * ((height + s - 1) / s);
  };
  while (samples(stride) > max_points) ++stride;
  return stride;
}

widgets::SceneCloud depthCloud(const msg::RawImage& depth, const msg::RawImage* color,
                               const DepthCloudOptions& options) {
  widgets::SceneCloud cloud;
  if (depth.encoding != "16UC1" || !consistent(depth, 2)) return cloud;
  const int width = static_cast<int>(depth.width);
  const int height = static_cast<int>(depth.height);
  const bool use_color = color != nullptr && color->encoding == "rgb8" && consistent(*color, 3) &&
                         color->width == depth.width && color->height == depth.height;
  const CameraProjection camera = CameraProjection::kinectFor(width, height);
  const Eigen::Matrix3f rotation = options.base_from_optical.linear().cast<float>();
  const Eigen::Vector3f translation = options.base_from_optical.translation().cast<float>();
  const int stride = depthStride(width, height, options.max_points);
  const std::uint16_t min_mm = static_cast<std::uint16_t>(options.min_depth * 1000.0);
  const std::uint16_t max_mm =
      static_cast<std::uint16_t>(std::min(options.max_depth * 1000.0, 65535.0));
  const std::size_t capacity =
      static_cast<std::size_t>((width + stride - 1) / stride) * ((height + stride - 1) / stride);
  cloud.xyz.reserve(3 * capacity);
  cloud.rgb.reserve(3 * capacity);
  for (int v = 0; v < height; v += stride) {
    const std::uint8_t* row = depth.data.data() + static_cast<std::size_t>(v) * depth.step;
    for (int u = 0; u < width; u += stride) {
      std::uint16_t mm;
      std::memcpy(&mm, row + 2 * u, sizeof(mm));  // rows need not be 2-byte aligned
      if (mm == 0 || mm < min_mm || mm > max_mm) continue;
      const float z = static_cast<float>(mm) * 1e-3f;
      const Eigen::Vector3f optical(static_cast<float>((u - camera.cx) / camera.fx) * z,
                                    static_cast<float>((v - camera.cy) / camera.fy) * z, z);
      const Eigen::Vector3f base = rotation * optical + translation;
      cloud.xyz.insert(cloud.xyz.end(), {base.x(), base.y(), base.z()});
      std::uint8_t rgb[3];
      if (use_color) {
        std::memcpy(rgb, color->data.data() + static_cast<std::size_t>(v) * color->step + 3 * u, 3);
      } else {
        heightColor(base.z(), rgb);
      }
      cloud.rgb.insert(cloud.rgb.end(), {rgb[0], rgb[1], rgb[2]});
    }
  }
  return cloud;
}

std::vector<float> laserPoints(const msg::LaserScan& scan, double max_range) {
  std::vector<float> xyz;
  const std::size_t n = scan.ranges.size();
  if (n == 0) return xyz;
  xyz.reserve(3 * n);
  const double increment = n > 1 ? (scan.end_angle - scan.start_angle) / (n - 1) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r <= 0.0 || r > max_range) continue;
    const double angle = scan.start_angle + increment * static_cast<double>(i);
    const Eigen::Vector3d p =
        scan.sensor_pose * Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.0);
    xyz.insert(xyz.end(),
               {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  return xyz;
}

widgets::ScenePose scenePose(const Pose2D& pose) { return {pose.x, pose.y, pose.yaw}; }

std::vector<widgets::ScenePerson> PeopleTrails::update(const msg::PeopleTracks& tracks) {
  const double now = tracks.header.stamp.toSeconds();
  std::vector<widgets::ScenePerson> people;
  people.reserve(tracks.people.size());
  for (const msg::TrackedPerson& track : tracks.people) {
    const bool user =
        track.is_user || (tracks.user_track_id != 0 && track.id == tracks.user_track_id);
    widgets::ScenePerson person;
    person.id = track.id;
    person.skeleton_body_id = track.skeleton_body_id;
    person.x = track.x;
    person.y = track.y;
    person.is_user = user;
    person.color = user ? kUserColor : kOtherPersonColor;
    if (!user) person.outline = kOtherPersonOutline;
    // Camera-only people (id 0) have no identity across frames: no trail.
    if (track.id != 0) {
      Trail& trail = trails_[track.id];
      trail.last_seen = now;
      trail.points.emplace_back(now, QPointF(track.x, track.y));
      while (!trail.points.empty() && trail.points.front().first < now - trail_seconds_) {
        trail.points.pop_front();
      }
      for (const auto& [stamp, point] : trail.points) person.trail.append(point);
    }
    people.push_back(std::move(person));
  }
  for (auto it = trails_.begin(); it != trails_.end();) {
    it = it->second.last_seen < now - forget_seconds_ ? trails_.erase(it) : std::next(it);
  }
  return people;
}

std::optional<widgets::ScenePose> wheelchairPose(const msg::WheelchairEstimate& estimate) {
  if (!estimate.converged) return std::nullopt;
  return scenePose(estimate.pose);
}

widgets::SceneParticles particlePoints(const msg::ParticleSet& set) {
  widgets::SceneParticles out;
  out.color = set.filter == "face" ? QColor(230, 80, 230) : QColor(60, 220, 230);
  out.xyz.reserve(3 * set.particles.size());
  if (set.has_yaw) out.yaw.reserve(set.particles.size());
  for (const msg::Particle& p : set.particles) {
    out.xyz.insert(out.xyz.end(),
                   {static_cast<float>(p.position.x()), static_cast<float>(p.position.y()),
                    static_cast<float>(p.position.z())});
    if (set.has_yaw) out.yaw.push_back(static_cast<float>(p.yaw));
  }
  return out;
}

std::vector<widgets::SceneFootstep> footsteps(const msg::GaitState& gait) {
  std::vector<widgets::SceneFootstep> out;
  out.reserve(gait.footsteps.size() + 2);
  for (const msg::GaitFootstep* foot : {&gait.left_foot, &gait.right_foot}) {
    out.push_back({scenePose(foot->pose), foot->left, false});
  }
  for (const msg::GaitFootstep& step : gait.footsteps) {
    out.push_back({scenePose(step.pose), step.left, true});
  }
  return out;
}

Pose2D mapFromOdom(const msg::MapPose& pose) { return pose.pose.compose(pose.odometry.inverse()); }

widgets::ScenePose sceneFromMap(const msg::MapPose& pose) {
  return scenePose(mapFromOdom(pose).inverse());
}

widgets::SceneOccupancyGrid occupancyGrid(const msg::OccupancyMap& map) {
  widgets::SceneOccupancyGrid grid;
  if (map.cells.size() != static_cast<std::size_t>(map.width) * map.height ||
      !(map.resolution > 0.0)) {
    return grid;
  }
  grid.width = map.width;
  grid.height = map.height;
  grid.resolution = map.resolution;
  grid.origin_x = map.origin_x;
  grid.origin_y = map.origin_y;
  grid.cells = map.cells;
  return grid;
}

}  // namespace attendant::gui
