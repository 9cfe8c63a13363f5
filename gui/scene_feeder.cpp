#include "gui/scene_feeder.h"

#include "widgets/scene3d_view.h"

namespace attendant::gui {

SceneFeeder::SceneFeeder(const Config& config, const std::string& behavior)
    : escort_mount_(cameraMountFromConfig(config, "escort")),
      following_mount_(cameraMountFromConfig(config, "following")) {
  useBehavior(behavior);
}

void SceneFeeder::useBehavior(const std::string& behavior) {
  const bool escort = behavior == "escort";
  robot_kind_ = escort ? widgets::SceneRobotKind::kHumanoid : widgets::SceneRobotKind::kBase;
  cloud_options_.base_from_optical = escort ? escort_mount_ : following_mount_;
}

void SceneFeeder::feed(const BridgeFrame& frame, widgets::Scene3dView& view) {
  if (!frame.states.empty()) useBehavior(frame.states.back()->behavior);
  if (frame.odometry) view.setRobot(scenePose(frame.odometry->pose), robot_kind_);
  if (frame.color) color_ = frame.color;
  if (frame.depth) view.setCloud(depthCloud(*frame.depth, color_.get(), cloud_options_));
  if (frame.laser) view.setLaser(laserPoints(*frame.laser));
  if (frame.people) view.setPeople(trails_.update(*frame.people));
  if (frame.wheelchair) view.setWheelchair(wheelchairPose(*frame.wheelchair));
  if (frame.wheelchair_particles) {
    view.setParticles("wheelchair_bar", particlePoints(*frame.wheelchair_particles));
  }
  if (frame.face_particles) view.setParticles("face", particlePoints(*frame.face_particles));
  // The map's texture is rebuilt only when a map arrives (1 Hz); the pose
  // only moves it.
  if (frame.map_pose) view.setOccupancyGridPose(sceneFromMap(*frame.map_pose));
  if (frame.map) view.setOccupancyGrid(occupancyGrid(*frame.map));
  if (!frame.gait.empty()) view.setFootsteps(footsteps(*frame.gait.back()));
  if (frame.follow) {
    const bool driving = frame.follow->state == msg::FollowState::State::kFollowing ||
                         frame.follow->state == msg::FollowState::State::kSearching;
    view.setGoal(driving
                     ? std::optional<QPointF>(QPointF(frame.follow->goal_x, frame.follow->goal_y))
                     : std::nullopt);
  }
}

void SceneFeeder::clear(widgets::Scene3dView& view) {
  view.setCloud({});
  view.setLaser({});
  view.setPeople({});
  view.setWheelchair(std::nullopt);
  view.setParticles("wheelchair_bar", {});
  view.setParticles("face", {});
  view.setFootsteps({});
  view.setGoal(std::nullopt);
  view.setOccupancyGrid({});
  view.setOccupancyGridPose({});
}

}  // namespace attendant::gui
