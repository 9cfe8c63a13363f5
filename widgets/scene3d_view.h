// The 3D scene of the console: the robot, its depth cloud and laser points,
// the tracked people with their trails, the wheelchair, particle sets,
// footsteps and the goal, over a ground grid and an occupancy map. VTK (QVTKOpenGLNativeWidget)
// stays behind a pimpl. Mouse: left drag orbits, middle (or shift + left)
// pans, the wheel zooms; the toolbar has the preset views and a menu that
// shows or hides each layer.
//
// The application must call Scene3dView::useVtkSurfaceFormat() before
// constructing QApplication, and needs an X server (Xvfb in tests): VTK does
// not render on Qt's offscreen platform.
#pragma once

#include <QImage>
#include <QString>
#include <QWidget>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "widgets/scene3d_types.h"

namespace attendant::widgets {

// GUI thread only. Setters replace one layer and schedule one render on the
// event loop, so several setters in a row cost one frame.
class Scene3dView : public QWidget {
  Q_OBJECT

 public:
  enum class Preset {
    kTop,          // straight down on the robot, forward up, orthographic
    kBehindRobot,  // perspective, from behind and above the robot
  };

  // The layers the operator can hide; all are shown at the start.
  enum class Layer { kCloud, kLaser, kMap, kPeople, kTrails, kParticles, kFootsteps };

  explicit Scene3dView(QWidget* parent = nullptr);
  ~Scene3dView() override;

  // Sets the OpenGL surface format VTK needs as the application default
  // (QVTKOpenGLNativeWidget::defaultFormat()); call before QApplication.
  static void useVtkSurfaceFormat();

  // World frame. The robot-frame layers move with it.
  void setRobot(const ScenePose& pose, SceneRobotKind kind);
  // Robot frame.
  void setCloud(const SceneCloud& cloud);
  void setLaser(const std::vector<float>& xyz);
  void setWheelchair(const std::optional<ScenePose>& pose);
  // One named set per filter ("wheelchair_bar", "face"); an empty set hides it.
  void setParticles(const QString& name, const SceneParticles& particles);
  // World frame.
  void setPeople(const std::vector<ScenePerson>& people);
  void setFootsteps(const std::vector<SceneFootstep>& footsteps);
  void setGoal(const std::optional<QPointF>& goal);
  // The grid in its own frame, on the floor just below the other layers:
  // occupied cells dark, free light, unknown faint. Rebuilds its texture, so
  // call it when a new map arrives (1 Hz), not per frame. An empty grid hides it.
  void setOccupancyGrid(const SceneOccupancyGrid& grid);
  // Places the grid: world frame <- grid frame (for SLAM, odom <- map).
  // Cheap (one matrix); identity until called.
  void setOccupancyGridPose(const ScenePose& world_from_grid);

  void setLayerVisible(Layer layer, bool visible);
  bool layerVisible(Layer layer) const;
  // Short names for the command line ("cloud", "laser", "map", "people",
  // "trails", "particles", "footsteps").
  static std::vector<std::string> layerNames();
  static std::optional<Layer> layerNamed(const std::string& name);

  // Moves the camera to a preset around the robot's current pose.
  void setPreset(Preset preset);
  // When on (the default), the camera moves with the robot.
  void setFollowRobot(bool follow);

  // Renders now (instead of on the event loop) and returns the time, ms.
  double renderNow();
  // The last rendered frame as the widget shows it.
  QImage grabFrame();
  // Wall time of the last render, ms (VTK's Render, including the cloud upload).
  double lastRenderMs() const;
  std::size_t cloudPoints() const;

  // Picking a person with the mouse (the enrollment's "click a person").
  // The widget that takes the mouse; the positions below are in its
  // coordinates, valid once it has been shown (VTK knows its size then).
  QWidget* canvas() const;
  // Where a world point is drawn; nothing when it is behind the camera.
  std::optional<QPointF> worldToCanvas(double x, double y, double z) const;
  // The person drawn at `pos`, nearest the camera: the ray through the pixel
  // against each person's cylinder (side and top), else the person standing
  // nearest where the ray meets the floor, within 0.25 m of their cylinder.
  // Nothing when the People layer is hidden.
  std::optional<ScenePerson> personAt(const QPointF& pos) const;
  // The people of the last setPeople(), world frame.
  const std::vector<ScenePerson>& people() const;

 signals:
  void rendered(double milliseconds, int cloud_points);
  // A left click on a person (press and release without a drag, which
  // orbits): their track id and skeleton body id (0: not in the camera view).
  void personClicked(quint32 track_id, quint32 skeleton_body_id);

 protected:
  // The canvas's left press and release, to tell a click from an orbit;
  // VTK still gets every event.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Impl;
  void scheduleRender();
  std::unique_ptr<Impl> impl_;
};

}  // namespace attendant::widgets
