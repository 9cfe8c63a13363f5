#include "backend/sim/camera_rig.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "backend/sim/body/body_dimensions.h"
#include "tests/support/test_paths.h"

namespace attendant::sim {
namespace {

constexpr const char* kFrontalCascade =
    "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

// One person standing `distance` in front of a base robot, facing it.
Scenario facingScenario(double distance, int face_subject, int body_subject) {
  Scenario scenario;
  scenario.robot.type = RobotType::kDiffDrive;
  scenario.walls.push_back({{distance + 3.0, -4}, {distance + 3.0, 4}, 0.2, 2.5});
  PersonSpec person;
  person.name = "p";
  person.face_subject = face_subject;
  person.body_subject = body_subject;
  person.pose = {distance, 0.0, kPi};
  scenario.people.push_back(person);
  return scenario;
}

VisiblePerson visible(const Scenario& scenario, const std::vector<PersonBody>& bodies) {
  return visiblePerson(1, scenario.people[0], bodies[0],
                       worldPose(bodies[0], scenario.people[0].pose, PersonActivity{}));
}

cv::Mat colorMat(const msg::RawImage& image) {
  return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3,
                 const_cast<std::uint8_t*>(image.data.data()), image.step);
}

TEST(CameraRigTest, HaarCascadeFindsTheFacesOfPeopleFacingTheCamera) {
  ATTENDANT_REQUIRE_DATA(faces, "faces/orl/s1/1.pgm");
  cv::CascadeClassifier cascade;
  if (!cascade.load(kFrontalCascade)) GTEST_SKIP() << "opencv-data cascade not installed";
  int frames = 0;
  int found = 0;
  for (double distance = 1.0; distance <= 2.51; distance += 0.25) {
    for (int subject : {1, 4, 9, 15, 22, 27}) {
      const Scenario scenario = facingScenario(distance, subject, 1 + subject % 10);
      std::vector<std::string> warnings;
      const auto bodies = loadPeopleBodies(scenario, &warnings);
      ASSERT_TRUE(warnings.empty()) << warnings.front();
      CameraRig rig(scenario, Rng(static_cast<std::uint64_t>(subject)));
      const VisiblePerson person = visible(scenario, bodies);
      const CameraCapture capture =
          rig.capture(Stamp(), scenario.robot.pose, std::nullopt, 0.9, {person});
      cv::Mat grey;
      cv::cvtColor(colorMat(capture.color), grey, cv::COLOR_RGB2GRAY);
      std::vector<cv::Rect> detections;
      cascade.detectMultiScale(grey, detections, 1.1, 3, 0, cv::Size(20, 20));
      // A detection counts when it contains the projected head joint.
      const Eigen::Vector3d head = rig.worldFromOptical(scenario.robot.pose).inverse() *
                                   person.pose.joints[static_cast<int>(msg::Joint::kHead)];
      const cv::Point2d pixel(525.0 * head.x() / head.z() + 319.5,
                              525.0 * head.y() / head.z() + 239.5);
      const bool hit = std::any_of(detections.begin(), detections.end(), [&](const cv::Rect& r) {
        return r.contains(cv::Point(static_cast<int>(pixel.x), static_cast<int>(pixel.y)));
      });
      ++frames;
      found += hit ? 1 : 0;
      if (!hit) {
        std::cout << "no face found: subject " << subject << " at " << distance << " m ("
                  << detections.size() << " detections elsewhere)\n";
      }
    }
  }
  const double recall = static_cast<double>(found) / frames;
  RecordProperty("haar_recall", std::to_string(recall));
  std::cout << "Haar recall on rendered faces at 1-2.5 m: " << found << "/" << frames << "\n";
  EXPECT_GE(recall, 0.9);
}

TEST(CameraRigTest, SkeletonsKeepTheSubjectsSegmentLengths) {
  ATTENDANT_REQUIRE_DATA(skeletons, "skeletons/utkinect/joints_s03_e01.txt");
  Scenario scenario = facingScenario(2.5, 1, 3);
  scenario.camera.skeleton_noise = 0.0;
  std::vector<std::string> warnings;
  const auto bodies = loadPeopleBodies(scenario, &warnings);
  ASSERT_TRUE(bodies[0].measured);
  auto dimensions = measureUtKinectSubject(skeletons.substr(0, skeletons.rfind('/')), 3);
  ASSERT_TRUE(dimensions.isOk());
  CameraRig rig(scenario, Rng(1));
  const VisiblePerson person = visible(scenario, bodies);
  std::vector<msg::Skeleton> bodies_seen;
  // The tracker acquires a person after a short while; feed frames until then.
  for (int frame = 0; frame < 30 && bodies_seen.empty(); ++frame) {
    bodies_seen = rig.capture(Stamp::fromSeconds(frame / 30.0), scenario.robot.pose, std::nullopt,
                              0.9, {person})
                      .skeletons.bodies;
  }
  ASSERT_EQ(bodies_seen.size(), 1u);
  const msg::Skeleton& skeleton = bodies_seen[0];
  int checked = 0;
  for (int b = 0; b < msg::kJointCount - 1; ++b) {
    const Bone bone = boneAt(b);
    const int parent = static_cast<int>(boneParent(bone));
    const int child = static_cast<int>(boneChild(bone));
    if (skeleton.states[parent] != msg::JointState::kTracked ||
        skeleton.states[child] != msg::JointState::kTracked) {
      continue;
    }
    const double length = (skeleton.joints[child] - skeleton.joints[parent]).norm();
    EXPECT_NEAR(length, dimensions->length(bone), 1e-6) << boneName(bone);
    ++checked;
  }
  EXPECT_GE(checked, 12);  // a person at 2.5 m is seen from the knees up at least
}

}  // namespace
}  // namespace attendant::sim
