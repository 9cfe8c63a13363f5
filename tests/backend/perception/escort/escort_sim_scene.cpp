#include "tests/backend/perception/escort/escort_sim_scene.h"

#include "backend/sim/face_texture.h"
#include "backend/sim/robot_body.h"
#include "tests/support/test_paths.h"

namespace attendant::testing {

EscortSimScene::EscortSimScene(std::uint64_t seed, std::vector<sim::BoxObstacle> boxes) {
  scenario_.seed = seed;
  scenario_.robot.type = sim::RobotType::kHumanoidWheelchair;
  scenario_.boxes = std::move(boxes);
  rig_ = std::make_unique<sim::CameraRig>(scenario_, Rng(seed));
  body_.kinematics = std::make_unique<sim::HumanKinematics>(sim::BodyDimensions::typicalAdult());
  const std::string orl = sharedDataPath("faces/orl");
  if (!orl.empty()) {
    Result<sim::OrlFaceSet> faces = sim::OrlFaceSet::load(orl, 1);
    if (faces.isOk()) body_.faces = std::move(faces).value();
  }
  user_.name = "user";
  user_.role = sim::PersonRole::kWheelchairUser;
  user_.upper_color = {150, 40, 40};
  user_.lower_color = {40, 40, 60};
  setUserSkin(sim::kDefaultSkinColor);
}

void EscortSimScene::setUserSkin(const sim::RgbColor& skin) {
  user_.skin_color = skin;
  body_.face_textures.clear();
  if (!body_.faces) return;
  for (const cv::Mat& grey : body_.faces->images()) {
    body_.face_textures.push_back(sim::colorizeFace(grey, skin));
  }
}

Pose2D EscortSimScene::nominalChair() {
  const sim::RobotSpec spec;
  return {spec.push_distance + 0.5 * sim::RobotBody::kWheelchairLength, 0.0, 0.0};
}

perception::RgbdGeometry EscortSimScene::geometry() const {
  const sim::CameraMount mount = sim::cameraMountFor(sim::RobotType::kHumanoidWheelchair);
  return perception::RgbdGeometry({}, perception::baseFromOpticalMount(mount.offset, mount.pitch));
}

EscortFrame EscortSimScene::render(const Pose2D& chair,
                                   const std::optional<sim::PersonActivity>& user) {
  std::vector<sim::VisiblePerson> people;
  EscortFrame out;
  if (user) {
    const sim::VisiblePerson person =
        sim::visiblePerson(1, user_, body_, sim::worldPose(body_, chair, *user));
    out.head = person.pose.joints[static_cast<int>(msg::Joint::kHead)];
    out.hand_right = person.pose.joints[static_cast<int>(msg::Joint::kHandRight)];
    people.push_back(person);
  }
  const Stamp stamp = Stamp::fromNanoseconds(++frame_ * 33'333'333);
  out.capture = rig_->capture(stamp, Pose2D{}, chair, sim::RobotBody::kGripBarHeight, people);
  out.images = perception::wrapImages(out.capture.color, out.capture.depth).value();
  return out;
}

sim::PersonActivity seated(bool look_back, bool raise_hand, bool point,
                           sim::PointDirection direction) {
  sim::PersonActivity a;
  a.sitting = true;
  a.looking_back = look_back;
  a.raising_hand = raise_hand;
  a.pointing = point;
  a.point_direction = direction;
  return a;
}

}  // namespace attendant::testing
