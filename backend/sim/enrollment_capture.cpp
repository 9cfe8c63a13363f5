#include "backend/sim/enrollment_capture.h"

#include <algorithm>
#include <cmath>

#include "backend/sim/camera_rig.h"
#include "backend/sim/people_bodies.h"
#include "backend/sim/scene_builder.h"

namespace attendant::sim {
namespace {

constexpr double kRate = 30.0;           // Hz, camera frames
constexpr double kNearDistance = 1.2;    // m, camera to person at the start
constexpr double kFarDistance = 3.4;     // m, at the end of stepping back
constexpr double kTurnedFraction = 0.2;  // share of frames with the back to the camera

}  // namespace

std::optional<std::size_t> enrolledPersonIndex(const Scenario& scenario) {
  for (std::size_t i = 0; i < scenario.people.size(); ++i) {
    if (scenario.people[i].enroll) return i;
  }
  return std::nullopt;
}

Result<EnrollmentCapture> captureEnrollment(const Scenario& scenario, int frames,
                                            std::uint64_t seed) {
  const auto index = enrolledPersonIndex(scenario);
  if (!index) return notFound("scenario '" + scenario.name + "' enrolls nobody (enroll: true)");
  frames = std::max(frames, 30);
  // An empty room with the robot at the origin and only the person: the
  // capture must not depend on where the scenario starts.
  Scenario room = scenario;
  room.walls.clear();
  room.boxes.clear();
  room.objects.clear();
  room.floor.clear();
  room.people = {scenario.people[*index]};
  room.people.front().script.clear();
  room.robot.pose = {};
  std::vector<std::string> warnings;
  std::vector<PersonBody> bodies = loadPeopleBodies(room, &warnings);
  CameraRig rig(room, Rng(seed).fork("sim/enrollment"));
  const CameraMount mount = cameraMountFor(room.robot.type);

  EnrollmentCapture out;
  out.person_name = room.people.front().name;
  const int turned_from = static_cast<int>(std::lround(frames * (1.0 - kTurnedFraction)));
  for (int k = 0; k < frames; ++k) {
    const double t = k / kRate;
    const double s = std::min(1.0, static_cast<double>(k) / std::max(1, turned_from - 1));
    const double distance = kNearDistance + (kFarDistance - kNearDistance) * s;
    Pose2D pose;
    pose.x = mount.offset.x() + (k < turned_from ? distance : 2.2);
    // A slight sway, and the head turning a little, as a person does when
    // asked to stand still.
    pose.y = 0.05 * std::sin(2.0 * kPi * 0.3 * t);
    pose.yaw = k < turned_from ? kPi + 0.25 * std::sin(2.0 * kPi * 0.25 * t) : 0.0;
    PersonActivity activity;
    // Walking in place gives the arm and leg poses of walking, which is how
    // the person will be seen while followed.
    activity.walking = true;
    activity.speed = 0.8;
    activity.gait_phase = std::fmod(t * 0.6, 1.0);
    const VisiblePerson person = visiblePerson(1, room.people.front(), bodies.front(),
                                               worldPose(bodies.front(), pose, activity));
    CameraCapture capture =
        rig.capture(Stamp::fromSeconds(t), room.robot.pose, std::nullopt, 0.0, {person});
    out.frames.push_back({std::move(capture.color), std::move(capture.skeletons)});
  }
  return out;
}

}  // namespace attendant::sim
