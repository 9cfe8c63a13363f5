#include "widgets/scene3d_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "widgets/scene3d_mesh.h"

namespace attendant::widgets {
namespace {

using scene3d::buildRobot;
using scene3d::buildWheelchair;
using scene3d::compose;
using scene3d::fillOccupancyImage;
using scene3d::fillPoints;
using scene3d::MeshBuilder;
using scene3d::poseMatrix;
using scene3d::Rgb;
using scene3d::rgbOf;
using scene3d::segmentHitsPerson;
using scene3d::Vec3;

constexpr double kGridHalfExtent = 15.0;    // m, around the robot
constexpr double kGridSpacing = 1.0;        // m
constexpr double kTopViewHalfHeight = 5.0;  // m shown above and below the robot in the top view
constexpr double kTopViewHeight = 30.0;     // m, camera height of the top view
constexpr double kBehindDistance = 4.0;     // m behind the robot
constexpr double kBehindHeight = 3.0;       // m above the floor
constexpr double kBehindLookAhead = 1.5;    // m ahead of the robot
constexpr double kBehindViewAngle = 45.0;   // deg, vertical
constexpr double kPersonOpacity = 0.6;
constexpr int kRingSegments = 32;         // per person outline ring
constexpr double kRingLift = 0.02;        // m, rings above the floor grid and the top cap
constexpr double kFootLength = 0.22;      // m
constexpr double kFootWidth = 0.10;       // m
constexpr double kFootThickness = 0.015;  // m
// Below the ground grid (0) and the footsteps, far enough for the depth
// buffer to keep them apart in the top view from 30 m.
constexpr double kMapHeight = -0.02;   // m
constexpr double kArrowLength = 0.12;  // m, particle pose arrows
constexpr double kArrowHead = 0.04;    // m
constexpr int kLayerCount = 7;
// m beyond a person's radius where a click on the floor still picks them
// (their foot ring, trail end, or a thin cylinder seen from far above).
constexpr double kPickSlack = 0.25;
// Indexed by Scene3dView::Layer.
constexpr std::array<const char*, kLayerCount> kLayerNames{
    "cloud", "laser", "map", "people", "trails", "particles", "footsteps"};

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data, bool scalars) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetScalarVisibility(scalars);
  if (scalars) mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

}  // namespace

struct Scene3dView::Impl {
  QVTKOpenGLNativeWidget* vtk = nullptr;
  QLabel* status = nullptr;
  QToolButton* follow_button = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;

  vtkNew<vtkPolyData> grid_data;
  vtkNew<vtkPolyData> robot_data;
  vtkNew<vtkPolyData> cloud_data;
  vtkNew<vtkPolyData> laser_data;
  vtkNew<vtkPolyData> chair_data;
  vtkNew<vtkPolyData> trail_data;
  vtkNew<vtkPolyData> outline_data;  // the people's rings (People layer)
  vtkNew<vtkPolyData> footstep_data;
  vtkNew<vtkPolyData> goal_data;
  vtkNew<vtkCylinderSource> cylinder;
  vtkNew<vtkPlaneSource> map_plane;
  vtkNew<vtkImageData> map_image;
  vtkNew<vtkTexture> map_texture;
  vtkSmartPointer<vtkActor> grid, robot, cloud, laser, chair, trails, outlines, footsteps, goal,
      map;
  std::vector<vtkSmartPointer<vtkActor>> people;  // pool, grown on demand
  struct ParticleLayer {
    vtkSmartPointer<vtkPolyData> data;
    vtkSmartPointer<vtkActor> actor;
    bool empty = true;
  };
  std::map<QString, ParticleLayer> particles;
  std::size_t people_shown = 0;
  std::vector<ScenePerson> people_data;  // the last setPeople(), for picking
  QPoint press_pos;                      // canvas, px: the left press a click starts with
  bool press_pending = false;
  bool map_loaded = false;
  std::array<bool, kLayerCount> shown{};
  std::array<QAction*, kLayerCount> layer_actions{};

  ScenePose robot_pose;
  std::optional<SceneRobotKind> robot_kind;
  std::optional<ScenePose> chair_pose;
  vtkSmartPointer<vtkMatrix4x4> robot_matrix = poseMatrix({});
  std::array<double, 2> grid_centre{{1e9, 1e9}};
  Preset preset = Preset::kBehindRobot;
  bool follow = true;
  bool render_pending = false;
  double last_render_ms = 0.0;
  std::size_t cloud_points = 0;

  bool isShown(Layer layer) const { return shown[static_cast<std::size_t>(layer)]; }

  // Each actor is visible when its layer is on and it has something to draw.
  void applyVisibility() {
    cloud->SetVisibility(isShown(Layer::kCloud));
    laser->SetVisibility(isShown(Layer::kLaser));
    map->SetVisibility(isShown(Layer::kMap) && map_loaded);
    trails->SetVisibility(isShown(Layer::kTrails));
    outlines->SetVisibility(isShown(Layer::kPeople));
    footsteps->SetVisibility(isShown(Layer::kFootsteps));
    for (std::size_t i = 0; i < people.size(); ++i) {
      people[i]->SetVisibility(isShown(Layer::kPeople) && i < people_shown);
    }
    for (auto& [name, layer] : particles) {
      layer.actor->SetVisibility(isShown(Layer::kParticles) && !layer.empty);
    }
  }

  // Robot-frame actors: their user matrix is the robot's world pose.
  std::vector<vtkActor*> robotFrameActors() {
    std::vector<vtkActor*> out{robot, cloud, laser};
    for (auto& [name, layer] : particles) out.push_back(layer.actor);
    return out;
  }

  void placeRobotFrame() {
    robot_matrix = poseMatrix(robot_pose);
    for (vtkActor* actor : robotFrameActors()) actor->SetUserMatrix(robot_matrix);
    chair->SetVisibility(chair_pose.has_value());
    if (chair_pose) chair->SetUserMatrix(poseMatrix(compose(robot_pose, *chair_pose)));
  }

  void updateGrid() {
    const double cx = std::round(robot_pose.x / kGridSpacing) * kGridSpacing;
    const double cy = std::round(robot_pose.y / kGridSpacing) * kGridSpacing;
    if (cx == grid_centre[0] && cy == grid_centre[1]) return;
    grid_centre = {cx, cy};
    MeshBuilder mesh;
    const Rgb line{70, 74, 82};
    const Rgb axis_x{150, 70, 70};
    const Rgb axis_y{70, 150, 70};
    const int n = static_cast<int>(kGridHalfExtent / kGridSpacing);
    for (int i = -n; i <= n; ++i) {
      const double x = cx + i * kGridSpacing;
      const double y = cy + i * kGridSpacing;
      mesh.segment(x, cy - kGridHalfExtent, x, cy + kGridHalfExtent, 0.0,
                   std::abs(x) < 1e-9 ? axis_y : line);
      mesh.segment(cx - kGridHalfExtent, y, cx + kGridHalfExtent, y, 0.0,
                   std::abs(y) < 1e-9 ? axis_x : line);
    }
    mesh.build(grid_data);
  }

  void applyPreset() {
    vtkCamera* camera = renderer->GetActiveCamera();
    const double c = std::cos(robot_pose.yaw);
    const double s = std::sin(robot_pose.yaw);
    if (preset == Preset::kTop) {
      camera->ParallelProjectionOn();
      camera->SetParallelScale(kTopViewHalfHeight);
      camera->SetFocalPoint(robot_pose.x, robot_pose.y, 0.0);
      camera->SetPosition(robot_pose.x, robot_pose.y, kTopViewHeight);
      camera->SetViewUp(c, s, 0.0);
    } else {
      camera->ParallelProjectionOff();
      camera->SetViewAngle(kBehindViewAngle);
      camera->SetFocalPoint(robot_pose.x + kBehindLookAhead * c,
                            robot_pose.y + kBehindLookAhead * s, 0.5);
      camera->SetPosition(robot_pose.x - kBehindDistance * c, robot_pose.y - kBehindDistance * s,
                          kBehindHeight);
      camera->SetViewUp(0.0, 0.0, 1.0);
    }
  }
};

Scene3dView::Scene3dView(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  setObjectName("scene3dView");
  Impl& d = *impl_;
  d.vtk = new QVTKOpenGLNativeWidget(this);
  d.vtk->setObjectName("scene3dCanvas");
  d.vtk->installEventFilter(this);
  // No multisampling: VTK's default of 8 samples costs llvmpipe (software
  // rendering, the usual case on the robot's laptop and in CI) several times
  // the frame time.
  d.window->SetMultiSamples(0);
  d.vtk->setRenderWindow(d.window);
  d.window->AddRenderer(d.renderer);
  d.renderer->SetBackground(0.11, 0.12, 0.14);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  if (vtkRenderWindowInteractor* interactor = d.window->GetInteractor()) {
    interactor->SetInteractorStyle(style);
  }

  d.grid = makeActor(d.grid_data, true);
  d.grid->GetProperty()->LightingOff();
  d.robot = makeActor(d.robot_data, true);
  d.cloud = makeActor(d.cloud_data, true);
  d.cloud->GetProperty()->SetPointSize(2.0f);
  d.cloud->GetProperty()->LightingOff();
  d.laser = makeActor(d.laser_data, false);
  d.laser->GetProperty()->SetPointSize(4.0f);
  d.laser->GetProperty()->SetColor(1.0, 0.25, 0.25);
  d.laser->GetProperty()->LightingOff();
  buildWheelchair(d.chair_data);
  d.chair = makeActor(d.chair_data, true);
  d.chair->SetVisibility(false);
  d.trails = makeActor(d.trail_data, true);
  d.trails->GetProperty()->SetLineWidth(2.5f);
  d.trails->GetProperty()->LightingOff();
  d.outlines = makeActor(d.outline_data, true);
  d.outlines->GetProperty()->SetLineWidth(2.0f);
  d.outlines->GetProperty()->LightingOff();
  d.footsteps = makeActor(d.footstep_data, true);
  d.goal = makeActor(d.goal_data, true);
  d.goal->SetVisibility(false);
  // The cylinder source's axis is y, unit size: each person scales and turns it.
  d.cylinder->SetResolution(24);
  d.cylinder->SetHeight(1.0);
  d.cylinder->SetRadius(1.0);
  // The map: one textured plane, a texel per cell, without smoothing so the
  // cells stay crisp.
  d.map_texture->SetInputData(d.map_image);
  d.map_texture->InterpolateOff();
  d.map_texture->RepeatOff();
  d.map_texture->EdgeClampOn();
  d.map_texture->SetColorModeToDirectScalars();
  vtkNew<vtkPolyDataMapper> map_mapper;
  map_mapper->SetInputConnection(d.map_plane->GetOutputPort());
  map_mapper->ScalarVisibilityOff();
  d.map = vtkSmartPointer<vtkActor>::New();
  d.map->SetMapper(map_mapper);
  d.map->SetTexture(d.map_texture);
  d.map->GetProperty()->LightingOff();
  d.map->GetProperty()->SetColor(1.0, 1.0, 1.0);
  d.map->SetVisibility(false);
  d.shown.fill(true);
  for (vtkActor* actor :
       {d.map.Get(), d.grid.Get(), d.robot.Get(), d.cloud.Get(), d.laser.Get(), d.chair.Get(),
        d.trails.Get(), d.outlines.Get(), d.footsteps.Get(), d.goal.Get()}) {
    d.renderer->AddActor(actor);
  }
  d.updateGrid();
  d.applyPreset();

  auto* top = new QToolButton(this);
  top->setText(tr("Top"));
  top->setObjectName("scene3dTop");
  top->setToolTip(tr("Look straight down on the robot, forward up"));
  auto* behind = new QToolButton(this);
  behind->setText(tr("Behind robot"));
  behind->setObjectName("scene3dBehind");
  behind->setToolTip(tr("Look from behind and above the robot"));
  d.follow_button = new QToolButton(this);
  d.follow_button->setText(tr("Follow"));
  d.follow_button->setObjectName("scene3dFollow");
  d.follow_button->setCheckable(true);
  d.follow_button->setChecked(true);
  d.follow_button->setToolTip(tr("Move the camera with the robot"));
  auto* layers = new QToolButton(this);
  layers->setText(tr("Layers"));
  layers->setObjectName("scene3dLayers");
  layers->setToolTip(tr("Show or hide the layers of the scene"));
  layers->setPopupMode(QToolButton::InstantPopup);
  auto* layer_menu = new QMenu(layers);
  const std::array<std::pair<Layer, QString>, kLayerCount> layer_names{{
      {Layer::kCloud, tr("Point cloud")},
      {Layer::kLaser, tr("Laser")},
      {Layer::kMap, tr("Occupancy map")},
      {Layer::kPeople, tr("People")},
      {Layer::kTrails, tr("Trails")},
      {Layer::kParticles, tr("Particles")},
      {Layer::kFootsteps, tr("Footsteps")},
  }};
  for (const auto& [layer, name] : layer_names) {
    QAction* action = layer_menu->addAction(name);
    action->setCheckable(true);
    action->setChecked(true);
    d.layer_actions[static_cast<std::size_t>(layer)] = action;
    connect(action, &QAction::toggled, this,
            [this, layer = layer](bool on) { setLayerVisible(layer, on); });
  }
  layers->setMenu(layer_menu);
  d.status = new QLabel(this);
  d.status->setObjectName("scene3dStatus");
  connect(top, &QToolButton::clicked, this, [this] { setPreset(Preset::kTop); });
  connect(behind, &QToolButton::clicked, this, [this] { setPreset(Preset::kBehindRobot); });
  connect(d.follow_button, &QToolButton::toggled, this, &Scene3dView::setFollowRobot);

  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  bar->addWidget(top);
  bar->addWidget(behind);
  bar->addWidget(d.follow_button);
  bar->addWidget(layers);
  bar->addStretch(1);
  bar->addWidget(d.status);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addLayout(bar);
  layout->addWidget(d.vtk, 1);
}

Scene3dView::~Scene3dView() = default;

void Scene3dView::useVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

void Scene3dView::setRobot(const ScenePose& pose, SceneRobotKind kind) {
  Impl& d = *impl_;
  if (d.follow) {
    // Translate the camera with the robot, keeping the operator's orbit.
    vtkCamera* camera = d.renderer->GetActiveCamera();
    const double dx = pose.x - d.robot_pose.x;
    const double dy = pose.y - d.robot_pose.y;
    double p[3], f[3];
    camera->GetPosition(p);
    camera->GetFocalPoint(f);
    camera->SetPosition(p[0] + dx, p[1] + dy, p[2]);
    camera->SetFocalPoint(f[0] + dx, f[1] + dy, f[2]);
  }
  d.robot_pose = pose;
  if (d.robot_kind != kind) {
    d.robot_kind = kind;
    buildRobot(kind, d.robot_data);
  }
  d.placeRobotFrame();
  d.updateGrid();
  scheduleRender();
}

void Scene3dView::setCloud(const SceneCloud& cloud) {
  fillPoints(cloud.xyz, &cloud.rgb, impl_->cloud_data);
  impl_->cloud_points = cloud.size();
  scheduleRender();
}

void Scene3dView::setLaser(const std::vector<float>& xyz) {
  fillPoints(xyz, nullptr, impl_->laser_data);
  scheduleRender();
}

void Scene3dView::setWheelchair(const std::optional<ScenePose>& pose) {
  impl_->chair_pose = pose;
  impl_->placeRobotFrame();
  scheduleRender();
}

void Scene3dView::setParticles(const QString& name, const SceneParticles& particles) {
  Impl& d = *impl_;
  auto it = d.particles.find(name);
  if (it == d.particles.end()) {
    Impl::ParticleLayer layer;
    layer.data = vtkSmartPointer<vtkPolyData>::New();
    layer.actor = makeActor(layer.data, false);
    layer.actor->GetProperty()->SetPointSize(3.0f);
    layer.actor->GetProperty()->SetLineWidth(1.5f);
    layer.actor->GetProperty()->LightingOff();
    layer.actor->SetUserMatrix(d.robot_matrix);
    d.renderer->AddActor(layer.actor);
    it = d.particles.emplace(name, layer).first;
  }
  const std::size_t n = particles.xyz.size() / 3;
  if (n > 0 && particles.yaw.size() == n) {
    // Pose arrows on the particle's height: a shaft along the heading and a
    // two-stroke head, all lines of one poly data.
    MeshBuilder arrows;
    const Rgb unused{0, 0, 0};  // the actor's colour is the set's
    for (std::size_t i = 0; i < n; ++i) {
      const double x = particles.xyz[3 * i];
      const double y = particles.xyz[3 * i + 1];
      const double z = particles.xyz[3 * i + 2];
      const double yaw = particles.yaw[i];
      const double tx = x + kArrowLength * std::cos(yaw);
      const double ty = y + kArrowLength * std::sin(yaw);
      arrows.segment(x, y, tx, ty, z, unused);
      for (const double side : {-1.0, 1.0}) {
        const double back = yaw + M_PI + side * 0.45;
        arrows.segment(tx, ty, tx + kArrowHead * std::cos(back), ty + kArrowHead * std::sin(back),
                       z, unused);
      }
    }
    arrows.build(it->second.data);
  } else {
    fillPoints(particles.xyz, nullptr, it->second.data);
  }
  it->second.actor->GetProperty()->SetColor(particles.color.redF(), particles.color.greenF(),
                                            particles.color.blueF());
  it->second.empty = n == 0;
  d.applyVisibility();
  scheduleRender();
}

void Scene3dView::setPeople(const std::vector<ScenePerson>& people) {
  Impl& d = *impl_;
  d.people_data = people;
  while (d.people.size() < people.size()) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(d.cylinder->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetOrientation(90.0, 0.0, 0.0);  // the source's y axis becomes z
    // Translucent, so the person's own depth points show inside the track.
    actor->GetProperty()->SetOpacity(kPersonOpacity);
    d.renderer->AddActor(actor);
    d.people.push_back(actor);
  }
  MeshBuilder trails;
  MeshBuilder outlines;
  d.people_shown = people.size();
  for (std::size_t i = 0; i < people.size(); ++i) {
    vtkActor* actor = d.people[i];
    const ScenePerson& person = people[i];
    actor->SetScale(person.radius, person.height, person.radius);
    actor->SetPosition(person.x, person.y, 0.5 * person.height);
    actor->GetProperty()->SetColor(person.color.redF(), person.color.greenF(),
                                   person.color.blueF());
    const bool outlined = person.outline.isValid();
    trails.polyline(person.trail, 0.02,
                    rgbOf(outlined ? person.outline : person.color.lighter(120)));
    if (!outlined) continue;
    // Rings round the top and the foot: the outline of a dark body.
    QVector<QPointF> ring;
    for (int k = 0; k <= kRingSegments; ++k) {
      const double a = 2.0 * M_PI * k / kRingSegments;
      ring.append(
          QPointF(person.x + person.radius * std::cos(a), person.y + person.radius * std::sin(a)));
    }
    outlines.polyline(ring, person.height + kRingLift, rgbOf(person.outline));
    outlines.polyline(ring, kRingLift, rgbOf(person.outline));
  }
  trails.build(d.trail_data);
  outlines.build(d.outline_data);
  d.applyVisibility();
  scheduleRender();
}

void Scene3dView::setFootsteps(const std::vector<SceneFootstep>& footsteps) {
  MeshBuilder mesh;
  for (const SceneFootstep& step : footsteps) {
    // Left feet blue, right green; planned steps dimmer than the standing feet.
    const QColor base = step.left ? QColor(90, 150, 255) : QColor(90, 220, 130);
    const QColor color = step.planned ? base.darker(160) : base;
    mesh.box(step.pose.x, step.pose.y, 0.5 * kFootThickness, step.pose.yaw, kFootLength, kFootWidth,
             kFootThickness, rgbOf(color));
  }
  mesh.build(impl_->footstep_data);
  scheduleRender();
}

void Scene3dView::setGoal(const std::optional<QPointF>& goal) {
  Impl& d = *impl_;
  d.goal->SetVisibility(goal.has_value());
  if (goal) {
    MeshBuilder mesh;
    const Rgb yellow{250, 215, 40};
    mesh.box(goal->x(), goal->y(), 0.01, 0.25 * M_PI, 0.30, 0.30, 0.02, yellow);
    mesh.box(goal->x(), goal->y(), 0.40, 0.0, 0.04, 0.04, 0.80, yellow);
    mesh.build(d.goal_data);
  }
  scheduleRender();
}

void Scene3dView::setOccupancyGrid(const SceneOccupancyGrid& grid) {
  Impl& d = *impl_;
  d.map_loaded = !grid.empty() && grid.resolution > 0.0;
  if (d.map_loaded) {
    fillOccupancyImage(grid, d.map_image);
    const double x0 = grid.origin_x;
    const double y0 = grid.origin_y;
    d.map_plane->SetOrigin(x0, y0, kMapHeight);
    d.map_plane->SetPoint1(x0 + grid.width * grid.resolution, y0, kMapHeight);
    d.map_plane->SetPoint2(x0, y0 + grid.height * grid.resolution, kMapHeight);
  }
  d.applyVisibility();
  scheduleRender();
}

void Scene3dView::setOccupancyGridPose(const ScenePose& world_from_grid) {
  impl_->map->SetUserMatrix(poseMatrix(world_from_grid));
  scheduleRender();
}

void Scene3dView::setLayerVisible(Layer layer, bool visible) {
  Impl& d = *impl_;
  const auto index = static_cast<std::size_t>(layer);
  d.shown[index] = visible;
  if (QAction* action = d.layer_actions[index];
      action != nullptr && action->isChecked() != visible) {
    action->setChecked(visible);
  }
  d.applyVisibility();
  scheduleRender();
}

bool Scene3dView::layerVisible(Layer layer) const { return impl_->isShown(layer); }

std::vector<std::string> Scene3dView::layerNames() {
  return {kLayerNames.begin(), kLayerNames.end()};
}

std::optional<Scene3dView::Layer> Scene3dView::layerNamed(const std::string& name) {
  for (std::size_t i = 0; i < kLayerNames.size(); ++i) {
    if (name == kLayerNames[i]) return static_cast<Layer>(i);
  }
  return std::nullopt;
}

void Scene3dView::setPreset(Preset preset) {
  impl_->preset = preset;
  impl_->applyPreset();
  scheduleRender();
}

void Scene3dView::setFollowRobot(bool follow) {
  impl_->follow = follow;
  if (impl_->follow_button->isChecked() != follow) impl_->follow_button->setChecked(follow);
}

void Scene3dView::scheduleRender() {
  if (impl_->render_pending) return;
  impl_->render_pending = true;
  QTimer::singleShot(0, this, [this] {
    if (impl_->render_pending) renderNow();
  });
}

double Scene3dView::renderNow() {
  Impl& d = *impl_;
  d.render_pending = false;
  // A hidden view (a tab behind another) draws when it is shown again.
  if (!d.vtk->isVisible()) return 0.0;
  QElapsedTimer timer;
  timer.start();
  d.renderer->ResetCameraClippingRange();
  d.window->Render();
  d.last_render_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
  d.status->setText(tr("%1 pts  %2 ms")
                        .arg(static_cast<qulonglong>(d.cloud_points))
                        .arg(d.last_render_ms, 0, 'f', 1));
  emit rendered(d.last_render_ms, static_cast<int>(d.cloud_points));
  return d.last_render_ms;
}

QImage Scene3dView::grabFrame() {
  impl_->renderer->ResetCameraClippingRange();
  return impl_->vtk->grabFramebuffer();
}

double Scene3dView::lastRenderMs() const { return impl_->last_render_ms; }

QWidget* Scene3dView::canvas() const { return impl_->vtk; }

const std::vector<ScenePerson>& Scene3dView::people() const { return impl_->people_data; }

// VTK's display coordinates are device pixels from the bottom left; the
// canvas's are logical pixels from the top left (as QVTKInteractorAdapter
// converts the mouse events).
std::optional<QPointF> Scene3dView::worldToCanvas(double x, double y, double z) const {
  const Impl& d = *impl_;
  vtkCamera* camera = d.renderer->GetActiveCamera();
  double to_point[3], direction[3];
  camera->GetDirectionOfProjection(direction);
  const double* eye = camera->GetPosition();
  to_point[0] = x - eye[0];
  to_point[1] = y - eye[1];
  to_point[2] = z - eye[2];
  const bool in_front =
      camera->GetParallelProjection() ||
      to_point[0] * direction[0] + to_point[1] * direction[1] + to_point[2] * direction[2] > 0.0;
  if (!in_front) return std::nullopt;
  d.renderer->SetWorldPoint(x, y, z, 1.0);
  d.renderer->WorldToDisplay();
  double display[3];
  d.renderer->GetDisplayPoint(display);
  const double ratio = d.vtk->devicePixelRatioF();
  const int height = d.window->GetSize()[1];
  return QPointF(display[0] / ratio, (height - 1 - display[1]) / ratio);
}

std::optional<ScenePerson> Scene3dView::personAt(const QPointF& pos) const {
  const Impl& d = *impl_;
  if (!d.isShown(Layer::kPeople) || d.people_data.empty()) return std::nullopt;
  const double ratio = d.vtk->devicePixelRatioF();
  const int height = d.window->GetSize()[1];
  const double display_x = pos.x() * ratio;
  const double display_y = height - 1 - pos.y() * ratio;
  // The segment through the pixel from the near to the far clipping plane.
  d.renderer->ResetCameraClippingRange();
  auto unproject = [&](double depth) {
    d.renderer->SetDisplayPoint(display_x, display_y, depth);
    d.renderer->DisplayToWorld();
    double world[4];
    d.renderer->GetWorldPoint(world);
    return Vec3{world[0], world[1], world[2]};
  };
  const Vec3 near_point = unproject(0.0);
  const Vec3 far_point = unproject(1.0);
  std::optional<std::size_t> hit;
  double hit_t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.people_data.size(); ++i) {
    const auto t = segmentHitsPerson(near_point, far_point, d.people_data[i]);
    if (t && *t < hit_t) {
      hit = i;
      hit_t = *t;
    }
  }
  if (hit) return d.people_data[*hit];
  // Missed every body: the person standing nearest the floor point.
  const double dz = far_point[2] - near_point[2];
  if (std::abs(dz) < 1e-12) return std::nullopt;
  const double t = -near_point[2] / dz;
  if (t < 0.0 || t > 1.0) return std::nullopt;
  const double fx = near_point[0] + t * (far_point[0] - near_point[0]);
  const double fy = near_point[1] + t * (far_point[1] - near_point[1]);
  double best_gap = kPickSlack;
  for (std::size_t i = 0; i < d.people_data.size(); ++i) {
    const ScenePerson& person = d.people_data[i];
    const double gap = std::hypot(fx - person.x, fy - person.y) - person.radius;
    if (gap <= best_gap) {
      best_gap = gap;
      hit = i;
    }
  }
  if (hit) return d.people_data[*hit];
  return std::nullopt;
}

bool Scene3dView::eventFilter(QObject* watched, QEvent* event) {
  Impl& d = *impl_;
  if (watched != d.vtk) return QWidget::eventFilter(watched, event);
  if (event->type() == QEvent::MouseButtonPress) {
    const auto* mouse = static_cast<QMouseEvent*>(event);
    d.press_pending = mouse->button() == Qt::LeftButton && mouse->modifiers() == Qt::NoModifier;
    d.press_pos = mouse->pos();
  } else if (event->type() == QEvent::MouseButtonRelease) {
    const auto* mouse = static_cast<QMouseEvent*>(event);
    const bool click =
        d.press_pending && mouse->button() == Qt::LeftButton &&
        (mouse->pos() - d.press_pos).manhattanLength() <= QApplication::startDragDistance();
    d.press_pending = false;
    if (click) {
      if (const auto person = personAt(mouse->pos())) {
        emit personClicked(person->id, person->skeleton_body_id);
      }
    }
  }
  return false;  // VTK's interactor gets every event too
}

std::size_t Scene3dView::cloudPoints() const { return impl_->cloud_points; }

}  // namespace attendant::widgets
