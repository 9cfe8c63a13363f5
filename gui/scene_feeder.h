// Feeds the 3D scene view from the bridge's frames: what each refresh
// brought goes through the scene adapters into the view's layers, at most
// setMaxRate() times a second (the console's --scene-rate). Under Mesa llvmpipe a render of the
// scene costs more than the rest of a console frame, and the issue asks for 10 fps in 3D against 30
// for the 2D views: a refresh that comes too soon keeps the newest of each item for the next update
// (a timer applies it if no refresh follows, as when a paused review seeks once).
#pragma once

#include <QElapsedTimer>
#include <QTimer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/core/config/config.h"
#include "gui/backend_bridge.h"
#include "gui/scene_adapter.h"
#include "widgets/scene3d_types.h"

namespace attendant::widgets {
class Scene3dView;
}

namespace attendant::gui {

// GUI thread only.
class SceneFeeder {
 public:
  // The behaviour picks the robot model and the camera mount: "escort" is
  // the humanoid pushing the wheelchair, anything else the wheeled base.
  // A behaviour reported in /behavior/state later wins (a session opened in
  // view mode starts as "none" and replays the recorded behaviour).
  SceneFeeder(const Config& config, const std::string& behavior);

  void feed(const BridgeFrame& frame, widgets::Scene3dView& view);
  // Hz; 0 (the default, which deterministic tests rely on): every feed.
  void setMaxRate(double hz) { max_rate_hz_ = hz; }
  // Empties what the feeder drew (a restarted simulation starts afresh; the
  // other behaviour may draw none of it).
  static void clear(widgets::Scene3dView& view);

 private:
  void useBehavior(const std::string& behavior);
  // Hands what came since the last update to the view.
  void apply(widgets::Scene3dView& view);

  Eigen::Isometry3d escort_mount_;
  Eigen::Isometry3d following_mount_;
  DepthCloudOptions cloud_options_;
  widgets::SceneRobotKind robot_kind_;
  std::shared_ptr<const msg::RawImage> color_;  // the latest, to colour the cloud
  PeopleTrails trails_;
  // The newest of each item since the last update (null: nothing new).
  BridgeFrame pending_;
  std::optional<std::vector<widgets::ScenePerson>> pending_people_;
  double max_rate_hz_ = 0.0;
  QElapsedTimer since_update_;
  QTimer flush_;
  widgets::Scene3dView* view_ = nullptr;  // the view the pending items are for
};

}  // namespace attendant::gui
