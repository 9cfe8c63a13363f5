#include "backend/sim/people_bodies.h"

#include <map>

#include "backend/core/data_paths.h"
#include "backend/sim/body/body_dimensions.h"
#include "backend/sim/face_texture.h"

namespace attendant::sim {

std::vector<PersonBody> loadPeopleBodies(const Scenario& scenario,
                                         std::vector<std::string>* warnings) {
  const std::string data = sharedDataDirectory();
  if (data.empty()) {
    warnings->push_back(
        "shared data folder not found (set ATTENDANT_DATA_DIR): people get typical adult "
        "dimensions and untextured faces");
  }
  // Several people may share a subject; measure each subject once.
  std::map<int, BodyDimensions> measured;
  std::vector<PersonBody> bodies;
  for (const PersonSpec& spec : scenario.people) {
    PersonBody body;
    BodyDimensions dimensions = BodyDimensions::typicalAdult();
    if (!data.empty()) {
      auto it = measured.find(spec.body_subject);
      if (it == measured.end()) {
        auto result = measureUtKinectSubject(data + "/skeletons/utkinect", spec.body_subject);
        if (result.isOk()) {
          it = measured.emplace(spec.body_subject, result.value()).first;
        } else {
          warnings->push_back("person '" + spec.name + "': " + result.status().message());
        }
      }
      if (it != measured.end()) {
        dimensions = it->second;
        body.measured = true;
      }
      auto faces = OrlFaceSet::load(data + "/faces/orl", spec.face_subject);
      if (faces.isOk()) {
        body.faces.emplace(std::move(faces.value()));
        for (const cv::Mat& grey : body.faces->images()) {
          body.face_textures.push_back(colorizeFace(grey, spec.skin_color));
        }
      } else {
        warnings->push_back("person '" + spec.name + "': " + faces.status().message());
      }
    }
    body.kinematics = std::make_unique<HumanKinematics>(dimensions);
    bodies.push_back(std::move(body));
  }
  return bodies;
}

Activity bodyActivity(const PersonActivity& activity) {
  Activity out;
  out.posture = activity.sitting   ? Posture::kSitting
                : activity.walking ? Posture::kWalking
                                   : Posture::kStanding;
  out.gait_phase = activity.gait_phase;
  out.speed = activity.speed;
  if (activity.looking_back) {
    out.gesture = Gesture::kLookBack;
  } else if (activity.raising_hand) {
    out.gesture = Gesture::kRaiseHand;
  } else if (activity.pointing) {
    out.gesture = activity.point_direction == PointDirection::kLeft    ? Gesture::kPointLeft
                  : activity.point_direction == PointDirection::kRight ? Gesture::kPointRight
                                                                       : Gesture::kPointForward;
  }
  return out;
}

PersonWorldPose worldPose(const PersonBody& body, const Pose2D& pose,
                          const PersonActivity& activity) {
  const HumanPose local = body.kinematics->pose(bodyActivity(activity));
  PersonWorldPose out;
  out.joints = transformJoints(pose.toIsometry(), local.joints);
  out.head_yaw = normalizeAngle(pose.yaw + local.head_yaw);
  out.head_pitch = local.head_pitch;
  return out;
}

}  // namespace attendant::sim
