// The robot's RGB-D camera and the skeleton tracker running on it: renders
// the world from the camera's pose, applies the depth sensor's noise and
// limits, and reports the skeletons a Kinect v1 tracker would.
#pragma once

#include <optional>
#include <vector>

#include "backend/core/rng.h"
#include "backend/msgs/sensor_msgs.h"
#include "backend/sim/body/skeleton_tracker_model.h"
#include "backend/sim/people_bodies.h"
#include "backend/sim/render/depth_sensor_model.h"
#include "backend/sim/render/rgbd_renderer.h"
#include "backend/sim/scenario.h"
#include "backend/sim/scene_builder.h"

namespace attendant::sim {

// Where the camera sits on the robot: in the base frame (x forward, z up),
// pitched down by `pitch` (rad).
struct CameraMount {
  Eigen::Vector3d offset = Eigen::Vector3d(0.1, 0.0, 1.0);
  double pitch = 0.0;
};

// The chest camera of the base; the head camera of the humanoid, which looks
// down over the wheelchair at its user.
CameraMount cameraMountFor(RobotType type);

// A person as the camera rig needs them this frame.
struct VisiblePerson {
  std::uint32_t person_id = 0;  // 1-based, the ground truth's id
  PersonWorldPose pose;
  PersonAppearance appearance;
  const OrlFaceSet* faces = nullptr;
  // Textures parallel to faces->images() (skin-coloured); nullptr: the grey
  // images themselves.
  const std::vector<cv::Mat>* face_textures = nullptr;
};

// Person `person_id` (1-based; object id kFirstPerson + person_id - 1) as
// the rig draws them: the spec's dress, skin and hair colours and the body's
// skin-coloured face textures. `body` must outlive the returned value.
VisiblePerson visiblePerson(std::uint32_t person_id, const PersonSpec& spec, const PersonBody& body,
                            const PersonWorldPose& pose);

struct CameraCapture {
  msg::RawImage color;  // rgb8
  msg::RawImage depth;  // 16UC1, millimetres, 0 = no measurement
  msg::Skeletons skeletons;
};

// Not thread-safe; owned by the simulator.
class CameraRig {
 public:
  CameraRig(const Scenario& scenario, Rng rng);

  // Where the scenario's objects are now (parallel to Scenario::objects;
  // nullopt: not drawn). Until called, where the scenario puts them.
  void setObjectPositions(std::vector<std::optional<Eigen::Vector3d>> positions);

  // The camera's pose in the world for a robot pose.
  Eigen::Isometry3d worldFromOptical(const Pose2D& robot) const;

  CameraCapture capture(Stamp stamp, const Pose2D& robot, const std::optional<Pose2D>& wheelchair,
                        double grip_bar_height, const std::vector<VisiblePerson>& people);

  // The tracker's body id for a person (0: not tracked), for ground truth.
  std::uint32_t bodyIdOf(std::uint32_t person_id) const { return tracker_.bodyIdOf(person_id); }
  // The last rendered frame before sensor effects, for tools that save images.
  const RgbdFrame& lastRender() const { return frame_; }

 private:
  PersonView viewOf(const VisiblePerson& person, const Eigen::Isometry3d& optical_from_world) const;

  CameraMount mount_;
  std::vector<PickableObject> objects_;
  std::vector<std::optional<Eigen::Vector3d>> object_positions_;
  RenderScene static_scene_;
  RenderScene scene_;
  RgbdRenderer renderer_;
  RgbdFrame frame_;
  DepthSensorModel depth_model_;
  SkeletonTrackerModel tracker_;
  cv::Mat depth_mm_;
};

}  // namespace attendant::sim
