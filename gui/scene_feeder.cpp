#include "gui/scene_feeder.h"

#include "widgets/scene3d_view.h"

namespace attendant::gui {

SceneFeeder::SceneFeeder(const Config& config, const std::string& behavior)
    : escort_mount_(cameraMountFromConfig(config, "escort")),
      following_mount_(cameraMountFromConfig(config, "following")) {
  useBehavior(behavior);
  flush_.setSingleShot(true);
  flush_.callOnTimeout([this] {
    if (view_ != nullptr) apply(*view_);
  });
}

void SceneFeeder::useBehavior(const std::string& behavior) {
  const bool escort = behavior == "escort";
  robot_kind_ = escort ? widgets::SceneRobotKind::kHumanoid : widgets::SceneRobotKind::kBase;
  cloud_options_.base_from_optical = escort ? escort_mount_ : following_mount_;
}

namespace {
template <typename T>
void keepNewest(std::shared_ptr<const T>* kept, const std::shared_ptr<const T>& arrived) {
  if (arrived) *kept = arrived;
}
}  // namespace

void SceneFeeder::feed(const BridgeFrame& frame, widgets::Scene3dView& view) {
  if (!frame.states.empty()) useBehavior(frame.states.back()->behavior);
  if (frame.color) color_ = frame.color;
  // Trails need every people message, not only the newest.
  if (frame.people) pending_people_ = trails_.update(*frame.people);
  keepNewest(&pending_.odometry, frame.odometry);
  keepNewest(&pending_.depth, frame.depth);
  keepNewest(&pending_.laser, frame.laser);
  keepNewest(&pending_.wheelchair, frame.wheelchair);
  keepNewest(&pending_.wheelchair_particles, frame.wheelchair_particles);
  keepNewest(&pending_.face_particles, frame.face_particles);
  keepNewest(&pending_.map_pose, frame.map_pose);
  keepNewest(&pending_.map, frame.map);
  keepNewest(&pending_.follow, frame.follow);
  if (!frame.gait.empty()) pending_.gait = {frame.gait.back()};
  const qint64 period_ms = max_rate_hz_ > 0.0 ? static_cast<qint64>(1000.0 / max_rate_hz_) : 0;
  if (since_update_.isValid() && since_update_.elapsed() < period_ms) {
    view_ = &view;
    if (!flush_.isActive()) flush_.start(static_cast<int>(period_ms - since_update_.elapsed()));
    return;
  }
  apply(view);
}

void SceneFeeder::apply(widgets::Scene3dView& view) {
  flush_.stop();
  since_update_.start();
  BridgeFrame frame;
  std::swap(frame, pending_);
  if (frame.odometry) view.setRobot(scenePose(frame.odometry->pose), robot_kind_);
  if (frame.depth) view.setCloud(depthCloud(*frame.depth, color_.get(), cloud_options_));
  if (frame.laser) view.setLaser(laserPoints(*frame.laser));
  if (pending_people_) view.setPeople(*pending_people_);
  pending_people_.reset();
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
