#include "widgets/behavior_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QFontMetricsF>
#include <QImage>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

bool highlighted(const BehaviorView& view, const QString& state) {
  return view.diagram()->current() == state && view.diagram()->states().count(state) == 1;
}

// The colour of the diagram at the left inside edge of a state's box (the
// name is drawn in the middle).
QColor fillOf(StateDiagram& diagram, const QString& state) {
  const QImage image = diagram.grab().toImage();
  const QRectF box = diagram.stateRect(state);
  return image.pixelColor(
      QPoint(static_cast<int>(box.left() + 3), static_cast<int>(box.center().y())));
}

TEST(BehaviorViewTest, HighlightsExactlyTheCurrentState) {
  attendant::testing::qtTestApp();
  BehaviorView view;
  view.setMachine("escort", {"waiting_for_instruction", "pushing_forward", "suspended"}, {});
  view.setCurrentState("escort", "pushing_forward", "GO_FORWARD", 1.5);
  EXPECT_TRUE(highlighted(view, "pushing_forward"));
  EXPECT_FALSE(highlighted(view, "waiting_for_instruction"));
  view.setCurrentState("escort", "suspended", "emergency stop", 3.0);
  EXPECT_TRUE(highlighted(view, "suspended"));
  EXPECT_FALSE(highlighted(view, "pushing_forward"));
  EXPECT_EQ(view.currentState(), "suspended");
}

TEST(BehaviorViewTest, UnknownStatesAreAddedAndHistoryIsKept) {
  attendant::testing::qtTestApp();
  BehaviorView view;
  view.setCurrentState("following", "searching", "user lost", 2.0);
  EXPECT_TRUE(highlighted(view, "searching"));
  view.addTransition(2.0, "following", "searching", "user lost");
  view.addSpeech(2.0, "Where are you?");
  EXPECT_EQ(view.transitionCount(), 1);
  EXPECT_EQ(view.lastSpeech(), "Where are you?");
}

TEST(StateDiagramTest, FillsTheCurrentStateAndListsItsExits) {
  attendant::testing::qtTestApp();
  StateDiagram diagram;
  diagram.resize(420, 320);
  diagram.setMachine({"IDLE", "TRACKING", "FOLLOWING"},
                     {{"IDLE", "TRACKING", "FOLLOW_ME"},
                      {"TRACKING", "FOLLOWING", "user recognised"},
                      {"TRACKING", "IDLE", "STOP_FOLLOWING"},
                      {"FOLLOWING", "IDLE", "STOP_FOLLOWING"}});
  diagram.setCurrent("TRACKING");
  EXPECT_EQ(diagram.exits(), QStringList({"user recognised", "STOP_FOLLOWING"}));
  EXPECT_EQ(fillOf(diagram, "TRACKING"), StateDiagram::kCurrentFill);
  EXPECT_EQ(fillOf(diagram, "IDLE"), StateDiagram::kStateFill);
  // Boxes do not overlap and stay inside the widget.
  const QRectF idle = diagram.stateRect("IDLE");
  const QRectF tracking = diagram.stateRect("TRACKING");
  const QRectF following = diagram.stateRect("FOLLOWING");
  EXPECT_FALSE(idle.intersects(tracking));
  EXPECT_FALSE(tracking.intersects(following));
  for (const QRectF& r : {idle, tracking, following}) {
    EXPECT_TRUE(QRectF(diagram.rect()).contains(r));
  }
  diagram.setCurrent("FOLLOWING");
  EXPECT_EQ(diagram.exits(), QStringList({"STOP_FOLLOWING"}));
  EXPECT_EQ(fillOf(diagram, "FOLLOWING"), StateDiagram::kCurrentFill);
  EXPECT_EQ(fillOf(diagram, "TRACKING"), StateDiagram::kStateFill);
}

TEST(StateDiagramTest, ALongTriggerListIsCutToWhatFitsWithTheRestCounted) {
  attendant::testing::qtTestApp();
  const QFontMetricsF metrics(QApplication::font());
  const QStringList stop = {"STOP", "EMERGENCY_STOP", "obstacle_ahead", "collision",
                            "stop_gesture"};
  EXPECT_EQ(triggerLabel(stop, metrics, 1e6), stop.join(", "));
  const double two = metrics.horizontalAdvance("STOP, EMERGENCY_STOP +3");
  EXPECT_EQ(triggerLabel(stop, metrics, two), "STOP, EMERGENCY_STOP +3");
  EXPECT_EQ(triggerLabel(stop, metrics, two - 1.0), "STOP +4");
  EXPECT_EQ(triggerLabel(stop, metrics, 1.0), "STOP +4") << "the first trigger always shows";
  EXPECT_EQ(triggerLabel({"GO_FORWARD"}, metrics, 1.0), "GO_FORWARD");
}

TEST(StateDiagramTest, EdgesNamingUnknownStatesAddThem) {
  attendant::testing::qtTestApp();
  StateDiagram diagram;
  diagram.setMachine({"a"}, {{"a", "b", "go"}});
  EXPECT_EQ(diagram.states(), QStringList({"a", "b"}));
  diagram.setCurrent("c");
  EXPECT_EQ(diagram.states(), QStringList({"a", "b", "c"}));
  EXPECT_TRUE(diagram.exits().isEmpty());
}

}  // namespace
}  // namespace attendant::widgets
