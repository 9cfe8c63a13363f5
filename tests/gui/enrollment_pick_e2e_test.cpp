// The enrollment wizard's "pick a person": on enroll_live_face.yaml, once two
// people are in the camera's view (from about 9 s: alice, near the optical
// axis, and frank, off it), a click on each one's skeleton in the
// camera view, then on each one's cylinder in the 3D scene, makes the
// Enrollment panel select that person's body id, and Start enrolls that body
// (the backend's /enrollment/status names it). The click positions come from
// what the views were given (the camera's overlay layers, the scene's
// people), not from fixed pixels. Needs an X server for VTK (xvfb-run).
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QImage>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "backend/runtime/backend.h"
#include "gui/console_app.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/skeleton_adapter.h"
#include "tests/support/scenario_backend.h"
#include "tests/support/test_paths.h"
#include "tests/widgets/qt_test_app.h"
#include "widgets/camera_view.h"
#include "widgets/enrollment_panel.h"
#include "widgets/scene3d_view.h"

namespace attendant::gui {
namespace {

// Two people are seen from about 9 s; frank and gina stand facing the robot
// until about 15 s.
constexpr double kLatestStartS = 16.0;
constexpr double kStepS = 0.1;  // simulated seconds per console refresh

QApplication* vtkApp() {
  if (qApp == nullptr) {
    if (qEnvironmentVariableIsEmpty("DISPLAY")) return nullptr;
    // VTK needs a real GL surface: the X server, not the offscreen platform.
    qputenv("QT_QPA_PLATFORM", "xcb");
    widgets::Scene3dView::useVtkSurfaceFormat();
  }
  return &attendant::testing::qtTestApp();
}

// A person as the camera view draws them: the "id N" label of the ids layer
// and the joints of the skeletons layer nearest that label (image pixels).
struct DrawnBody {
  quint32 id = 0;
  QVector<QPointF> joints;
};

double distance(const QPointF& a, const QPointF& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

std::vector<DrawnBody> drawnBodies(const widgets::CameraView& view) {
  std::vector<const QVector<QPointF>*> joint_sets;
  for (const widgets::OverlayItem& item : view.layer(kSkeletonLayer).items) {
    if (item.kind == widgets::OverlayItem::Kind::kPoints) joint_sets.push_back(&item.points);
  }
  static const QRegularExpression kLabel("^id (\\d+)");
  std::vector<DrawnBody> bodies;
  for (const widgets::OverlayItem& item : view.layer(kIdLayer).items) {
    const QRegularExpressionMatch match = kLabel.match(item.text);
    if (item.kind != widgets::OverlayItem::Kind::kText || !match.hasMatch()) continue;
    const QPointF label = item.points.front();
    const QVector<QPointF>* nearest = nullptr;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (const auto* joints : joint_sets) {
      for (const QPointF& joint : *joints) {
        if (distance(joint, label) < nearest_distance) {
          nearest_distance = distance(joint, label);
          nearest = joints;
        }
      }
    }
    if (nearest != nullptr) bodies.push_back({match.captured(1).toUInt(), *nearest});
  }
  return bodies;
}

// The joint of `body` farthest from every other body's joints: a click there
// can only mean `body`.
QPointF loneJoint(const DrawnBody& body, const std::vector<DrawnBody>& all) {
  QPointF best = body.joints.front();
  double best_gap = -1.0;
  for (const QPointF& joint : body.joints) {
    double gap = std::numeric_limits<double>::infinity();
    for (const DrawnBody& other : all) {
      if (other.id == body.id) continue;
      for (const QPointF& theirs : other.joints) gap = std::min(gap, distance(joint, theirs));
    }
    if (gap > best_gap) {
      best_gap = gap;
      best = joint;
    }
  }
  return best;
}

class EnrollmentPickTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (vtkApp() == nullptr) GTEST_SKIP() << "no X server (run under xvfb-run)";
    applyConsoleTheme();
    const std::string store = attendant::testing::scratchDir("enrollment_pick") + "/users.db";
    auto created = attendant::testing::backendOnScenario(
        "enroll_live_face.yaml",
        {"enrollment.store_path=" + store, "enrollment.capture_frames=30"});
    ASSERT_TRUE(created.isOk()) << created.status().message();
    backend_ = std::move(created.value());
    enrollment_sub_ = backend_->subscribe(
        topics::kEnrollmentStatus, [this](const std::shared_ptr<const msg::EnrollmentStatus>& s) {
          std::lock_guard<std::mutex> lock(mutex_);
          last_enrollment_ = s;
        });
    window_ = std::make_unique<MainWindow>();
    controller_ = std::make_unique<ConsoleController>(*backend_, *window_, "test");
    window_->show();
    // The 3D scene is in front of its tab group by default; the enrollment
    // panel is raised so its state is the operator's.
    window_->findChild<QDockWidget*>("enrollmentDock")->raise();
    QApplication::processEvents();
  }
  void TearDown() override {
    controller_.reset();
    window_.reset();
    enrollment_sub_.reset();
    backend_.reset();
  }
  void runFor(double seconds) {
    backend_->runUntil(backend_->now() + Duration::seconds(seconds));
    controller_->refresh();
    QApplication::processEvents();
  }
  // Steps until at least two people are drawn both in the camera view and,
  // with their skeleton, in the 3D scene.
  bool waitForTwoPeople() {
    while (backend_->now().toSeconds() < kLatestStartS) {
      runFor(kStepS);
      const auto& people = window_->sceneView()->people();
      const auto seen = std::count_if(people.begin(), people.end(),
                                      [](const auto& p) { return p.skeleton_body_id != 0; });
      if (drawnBodies(*window_->cameraView()).size() >= 2 && seen >= 2) return true;
    }
    return false;
  }
  std::shared_ptr<const msg::EnrollmentStatus> enrollmentStatus() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_enrollment_;
  }

  std::unique_ptr<Backend> backend_;
  std::unique_ptr<MainWindow> window_;
  std::unique_ptr<ConsoleController> controller_;
  Subscription enrollment_sub_;
  std::mutex mutex_;
  std::shared_ptr<const msg::EnrollmentStatus> last_enrollment_;
};

TEST_F(EnrollmentPickTest, ClickingAPersonInTheCameraOrTheSceneSelectsThemForEnrollment) {
  ASSERT_TRUE(waitForTwoPeople()) << "fewer than two people in view by " << kLatestStartS << " s";
  widgets::EnrollmentPanel* panel = window_->enrollmentPanel();
  ASSERT_EQ(panel->pickedBody(), 0u);
  auto* clear = panel->findChild<QPushButton*>("enrollUnpick");
  ASSERT_NE(clear, nullptr);
  // Each click starts from "nearest the camera's axis", so only it can select the person.
  auto unpick = [&] {
    if (clear->isEnabled()) QTest::mouseClick(clear, Qt::LeftButton);
    ASSERT_EQ(panel->pickedBody(), 0u);
  };

  // Camera view: each person's skeleton, where the overlay draws it.
  widgets::CameraView* camera = window_->cameraView();
  const std::vector<DrawnBody> bodies = drawnBodies(*camera);
  for (const DrawnBody& body : bodies) {
    const QPointF pixel = loneJoint(body, bodies);
    const QPoint at = camera->imageToWidget(pixel).toPoint();
    ASSERT_TRUE(camera->canvas()->rect().contains(at));
    unpick();
    QTest::mouseClick(camera->canvas(), Qt::LeftButton, Qt::NoModifier, at);
    EXPECT_EQ(panel->pickedBody(), body.id) << "clicked body " << body.id << " at image pixel ("
                                            << pixel.x() << ", " << pixel.y() << ")";
    EXPECT_TRUE(panel->pickedText().contains(QString("body %1").arg(body.id)));
  }

  // 3D scene: each person's cylinder at half height, where VTK draws it.
  widgets::Scene3dView* scene = window_->sceneView();
  ASSERT_TRUE(scene->canvas()->isVisible());
  scene->renderNow();
  const QImage with_people = scene->grabFrame();
  scene->setLayerVisible(widgets::Scene3dView::Layer::kPeople, false);
  scene->renderNow();
  const QImage without_people = scene->grabFrame();
  scene->setLayerVisible(widgets::Scene3dView::Layer::kPeople, true);
  scene->renderNow();
  const std::vector<widgets::ScenePerson> people = scene->people();
  int clicked = 0;
  for (const widgets::ScenePerson& person : people) {
    if (person.skeleton_body_id == 0) continue;
    const auto centre = scene->worldToCanvas(person.x, person.y, 0.5 * person.height);
    ASSERT_TRUE(centre.has_value());
    const QPoint at = centre->toPoint();
    ASSERT_TRUE(scene->canvas()->rect().contains(at)) << "person " << person.id;
    // The cylinder is drawn there (the pixel changes with the People layer)...
    ASSERT_NE(with_people.pixel(at), without_people.pixel(at)) << "person " << person.id;
    // ... and no other person's cylinder is drawn near it.
    for (const widgets::ScenePerson& other : people) {
      if (other.id == person.id) continue;
      const auto theirs = scene->worldToCanvas(other.x, other.y, 0.5 * other.height);
      const auto rim = scene->worldToCanvas(other.x + other.radius, other.y, 0.5 * other.height);
      if (!theirs || !rim) continue;
      EXPECT_GT(distance(*theirs, *centre), 3.0 * distance(*theirs, *rim))
          << "person " << other.id << " overlaps person " << person.id << " in the 3D view";
    }
    unpick();
    QTest::mouseClick(scene->canvas(), Qt::LeftButton, Qt::NoModifier, at);
    EXPECT_EQ(panel->pickedBody(), person.skeleton_body_id)
        << "clicked track " << person.id << " at (" << at.x() << ", " << at.y() << ")";
    ++clicked;
  }
  EXPECT_GE(clicked, 2);
  // Both views name the same people: the tracks' skeletons are the drawn bodies.
  for (const widgets::ScenePerson& person : people) {
    if (person.skeleton_body_id == 0) continue;
    EXPECT_TRUE(std::any_of(bodies.begin(), bodies.end(),
                            [&](const DrawnBody& b) { return b.id == person.skeleton_body_id; }))
        << "track " << person.id << " has body " << person.skeleton_body_id;
  }

  // Start enrolls the body picked last, not the one nearest the camera's axis.
  const quint32 picked = panel->pickedBody();
  ASSERT_NE(picked, 0u);
  QTest::keyClicks(panel->nameEdit(), "picked");
  QTest::mouseClick(panel->consentBox(), Qt::LeftButton);
  ASSERT_TRUE(panel->startButton()->isEnabled());
  QTest::mouseClick(panel->startButton(), Qt::LeftButton);
  std::shared_ptr<const msg::EnrollmentStatus> status;
  for (int i = 0; i < 10; ++i) {
    runFor(kStepS);
    status = enrollmentStatus();
    if (status && status->state == msg::EnrollmentStatus::State::kCapturing &&
        status->body_id != 0) {
      break;
    }
  }
  ASSERT_NE(status, nullptr);
  ASSERT_EQ(status->state, msg::EnrollmentStatus::State::kCapturing) << status->detail;
  EXPECT_EQ(status->body_id, picked) << status->detail;
  QTest::mouseClick(panel->cancelButton(), Qt::LeftButton);
  runFor(kStepS);
}

// A click off every person changes nothing; one on the floor just beside a
// person's foot still picks them; hidden people are not picked.
TEST_F(EnrollmentPickTest, AClickBesideThePeopleInTheScenePicksNoOne) {
  ASSERT_TRUE(waitForTwoPeople());
  widgets::Scene3dView* scene = window_->sceneView();
  scene->renderNow();
  const QPoint corner(5, scene->canvas()->height() - 5);
  QTest::mouseClick(scene->canvas(), Qt::LeftButton, Qt::NoModifier, corner);
  EXPECT_EQ(window_->enrollmentPanel()->pickedBody(), 0u);
  EXPECT_FALSE(scene->personAt(corner));
  // Floor points a hand's width outside the cylinder, all round: the ray
  // meets the floor there (or the cylinder, behind it).
  constexpr double kBeside = 0.1;  // m, inside the view's 0.25 m slack
  for (const widgets::ScenePerson& person : scene->people()) {
    for (int k = 0; k < 4; ++k) {
      const double a = 0.5 * M_PI * k;
      const double r = person.radius + kBeside;
      const auto floor =
          scene->worldToCanvas(person.x + r * std::cos(a), person.y + r * std::sin(a), 0.0);
      ASSERT_TRUE(floor.has_value());
      const auto found = scene->personAt(*floor);
      ASSERT_TRUE(found.has_value()) << "person " << person.id << " direction " << k;
      EXPECT_EQ(found->id, person.id) << "direction " << k;
    }
  }
  // Hidden people cannot be clicked.
  scene->setLayerVisible(widgets::Scene3dView::Layer::kPeople, false);
  const widgets::ScenePerson& first = scene->people().front();
  const auto centre = scene->worldToCanvas(first.x, first.y, 0.5 * first.height);
  ASSERT_TRUE(centre.has_value());
  EXPECT_FALSE(scene->personAt(*centre));
}

}  // namespace
}  // namespace attendant::gui
