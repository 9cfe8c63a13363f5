#include "backend/sim/camera_rig.h"

#include <cmath>
#include <cstring>

namespace attendant::sim {
namespace {

// Optical frame (x right, y down, z forward) in the camera body frame
// (x forward, y left, z up).
Eigen::Isometry3d bodyFromOptical() {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() << 0, 0, 1,  //
      -1, 0, 0,                   //
      0, -1, 0;
  return transform;
}

DepthSensorOptions depthOptions(const Scenario& scenario) {
  DepthSensorOptions options;
  options.noise_k_per_m = scenario.camera.depth_noise_k;
  return options;
}

SkeletonTrackerOptions trackerOptions(const Scenario& scenario) {
  SkeletonTrackerOptions options;
  options.joint_noise = scenario.camera.skeleton_noise;
  // NITE-style tracking of every person in view, not the Kinect SDK's two:
  // recognition needs a skeleton per person in a crowd.
  options.max_bodies = 6;
  return options;
}

msg::RawImage toRawImage(const cv::Mat& image, Stamp stamp, const char* encoding,
                         int bytes_per_pixel) {
  msg::RawImage out;
  out.header = {stamp, frames::kCamera};
  out.width = static_cast<std::uint32_t>(image.cols);
  out.height = static_cast<std::uint32_t>(image.rows);
  out.encoding = encoding;
  out.step = out.width * static_cast<std::uint32_t>(bytes_per_pixel);
  out.data.resize(static_cast<std::size_t>(out.step) * out.height);
  for (int row = 0; row < image.rows; ++row) {
    std::memcpy(out.data.data() + static_cast<std::size_t>(row) * out.step, image.ptr(row),
                out.step);
  }
  return out;
}

}  // namespace

CameraMount cameraMountFor(RobotType type) {
  CameraMount mount;
  if (type == RobotType::kHumanoidWheelchair) {
    // The humanoid's head, behind the chair, looking down at the user and
    // the floor ahead of the chair.
    mount.offset = {0.05, 0.0, 1.45};
    mount.pitch = degToRad(28.0);
  } else {
    // Upper-chest height, level: a face 1 m away is still inside the 43 deg
    // vertical field of view, and at 1.8 m a person is seen from the knees up.
    mount.offset = {0.1, 0.0, 1.35};
    mount.pitch = 0.0;
  }
  return mount;
}

VisiblePerson visiblePerson(std::uint32_t person_id, const PersonSpec& spec, const PersonBody& body,
                            const PersonWorldPose& pose) {
  VisiblePerson person;
  person.person_id = person_id;
  person.pose = pose;
  person.appearance.upper = spec.upper_color;
  person.appearance.lower = spec.lower_color;
  person.appearance.skin = spec.skin_color;
  person.appearance.hair = spec.hair_color;
  person.appearance.object_id = object_ids::kFirstPerson + static_cast<int>(person_id) - 1;
  if (body.faces) {
    person.faces = &*body.faces;
    if (!body.face_textures.empty()) person.face_textures = &body.face_textures;
  }
  return person;
}

CameraRig::CameraRig(const Scenario& scenario, Rng rng)
    : mount_(cameraMountFor(scenario.robot.type)),
      depth_model_(depthOptions(scenario), rng.fork("depth")),
      tracker_(trackerOptions(scenario), rng.fork("skeletons")) {
  addStaticWorld(scenario, &static_scene_);
  objects_ = scenario.objects;
  for (const PickableObject& object : objects_) object_positions_.push_back(object.position);
}

void CameraRig::setObjectPositions(std::vector<std::optional<Eigen::Vector3d>> positions) {
  positions.resize(objects_.size());
  object_positions_ = std::move(positions);
}

Eigen::Isometry3d CameraRig::worldFromOptical(const Pose2D& robot) const {
  return robot.toIsometry() * makeTransform(mount_.offset, 0.0, mount_.pitch, 0.0) *
         bodyFromOptical();
}

PersonView CameraRig::viewOf(const VisiblePerson& person,
                             const Eigen::Isometry3d& optical_from_world) const {
  PersonView view;
  view.person_id = person.person_id;
  view.joints = transformJoints(optical_from_world, person.pose.joints);
  // A joint is visible when the pixel it projects to shows this person (or
  // nothing nearer than the joint): occluders are whatever else is there.
  const CameraIntrinsics& intrinsics = renderer_.options().intrinsics;
  std::array<bool, msg::kJointCount> visible{};
  int in_image = 0;
  int seen = 0;
  for (int j = 0; j < msg::kJointCount; ++j) {
    const Eigen::Vector3d& p = view.joints[j];
    if (p.z() <= 0.1) continue;
    const Eigen::Vector2d pixel = intrinsics.project(p);
    if (!intrinsics.contains(pixel)) continue;
    ++in_image;
    const int u = static_cast<int>(std::lround(pixel.x()));
    const int v = static_cast<int>(std::lround(pixel.y()));
    const int id = frame_.object_id.at<int>(v, u);
    const float depth = frame_.depth_m.at<float>(v, u);
    visible[j] = id == person.appearance.object_id || depth == 0.0f || depth > p.z() - 0.15;
    seen += visible[j] ? 1 : 0;
  }
  view.visible_fraction = in_image > 0 ? static_cast<double>(seen) / in_image : 0.0;
  view.joint_visible = visible;
  return view;
}

CameraCapture CameraRig::capture(Stamp stamp, const Pose2D& robot,
                                 const std::optional<Pose2D>& wheelchair, double grip_bar_height,
                                 const std::vector<VisiblePerson>& people) {
  scene_.clear();
  scene_.boxes = static_scene_.boxes;
  scene_.cylinders = static_scene_.cylinders;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (object_positions_[i]) addObject(objects_[i], *object_positions_[i], &scene_);
  }
  if (wheelchair) addWheelchair(*wheelchair, grip_bar_height, &scene_);
  const Eigen::Isometry3d world_from_optical = worldFromOptical(robot);
  const Eigen::Vector3d camera_position = world_from_optical.translation();
  for (const VisiblePerson& person : people) {
    PersonAppearance look = person.appearance;
    look.face = nullptr;
    if (person.faces != nullptr) {
      // The face image matching the head's yaw relative to the camera.
      const Eigen::Vector3d head = person.pose.joints[static_cast<int>(msg::Joint::kHead)];
      const double bearing_to_camera =
          std::atan2(camera_position.y() - head.y(), camera_position.x() - head.x());
      const double relative = normalizeAngle(person.pose.head_yaw - bearing_to_camera);
      if (std::abs(relative) < OrlFaceSet::kMaxFaceYaw) {
        const std::size_t view = person.faces->viewIndexFor(relative);
        const bool coloured =
            person.face_textures != nullptr && view < person.face_textures->size();
        look.face = coloured ? &(*person.face_textures)[view] : &person.faces->images()[view];
      }
    }
    addPerson(person.pose.joints, person.pose.head_yaw, person.pose.head_pitch, look, &scene_);
  }
  renderer_.render(scene_, world_from_optical, frame_);

  CameraCapture out;
  depth_model_.apply(frame_.depth_m, depth_mm_);
  out.color = toRawImage(frame_.color, stamp, "rgb8", 3);
  out.depth = toRawImage(depth_mm_, stamp, "16UC1", 2);

  const Eigen::Isometry3d optical_from_world = world_from_optical.inverse();
  std::vector<PersonView> views;
  views.reserve(people.size());
  for (const VisiblePerson& person : people) views.push_back(viewOf(person, optical_from_world));
  out.skeletons.header = {stamp, frames::kCamera};
  out.skeletons.bodies = tracker_.update(stamp, views);
  return out;
}

}  // namespace attendant::sim
