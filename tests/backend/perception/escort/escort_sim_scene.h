// Test fixture: frames of the real simulator's head camera over the
// wheelchair (attendant::sim::CameraRig, humanoid mount), with the seated
// user in a chosen activity, and the escort perception's camera geometry.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "backend/perception/escort/rgbd_geometry.h"
#include "backend/sim/camera_rig.h"
#include "backend/sim/people_bodies.h"
#include "backend/sim/robot_body.h"

namespace attendant::testing {

struct EscortFrame {
  sim::CameraCapture capture;     // owns the image buffers
  perception::RgbdImages images;  // views into capture
  Eigen::Vector3d head{0, 0, 0};  // the user's Head joint, base frame (robot at the origin)
  Eigen::Vector3d hand_right{0, 0, 0};
};

// Not thread-safe.
class EscortSimScene {
 public:
  // The robot stands at the world origin facing +x. `boxes` are obstacles;
  // faces from ../shared/data/faces/orl subject 1 (in the default skin tone)
  // when available.
  explicit EscortSimScene(std::uint64_t seed, std::vector<sim::BoxObstacle> boxes = {});

  // The chair's seat frame in the base frame; the user sits in it when given.
  EscortFrame render(const Pose2D& chair, const std::optional<sim::PersonActivity>& user);

  // Where the simulator puts the chair behind which the robot pushes.
  static Pose2D nominalChair();
  // The grip-bar model frame for a seat pose (bar kGripBarBehindSeat behind the seat).
  static Pose2D barOf(const Pose2D& chair) {
    return chair.compose({-sim::RobotBody::kGripBarBehindSeat, 0.0, 0.0});
  }
  perception::RgbdGeometry geometry() const;
  // The user's skin tone (face texture, neck, forearms); default
  // sim::kDefaultSkinColor.
  void setUserSkin(const sim::RgbColor& skin);
  bool hasFaces() const { return body_.faces.has_value(); }

 private:
  sim::Scenario scenario_;
  std::unique_ptr<sim::CameraRig> rig_;
  sim::PersonSpec user_;  // default skin and hair colours
  sim::PersonBody body_;
  std::int64_t frame_ = 0;
};

sim::PersonActivity seated(bool look_back = false, bool raise_hand = false, bool point = false,
                           sim::PointDirection direction = sim::PointDirection::kForward);

}  // namespace attendant::testing
