#include "widgets/simulation_controls.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

QVector<ScenarioChoice> scenarios() {
  return {{"default", "/scenarios/default.yaml"}, {"follow_short", "/scenarios/follow_short.yaml"}};
}

RestartRequest requestAt(const QSignalSpy& spy, int index) {
  return spy.at(index).at(0).value<RestartRequest>();
}

TEST(SimulationControlsTest, RestartSendsTheChosenScenarioAndSeed) {
  attendant::testing::qtTestApp();
  SimulationControls controls;
  controls.setScenarios(scenarios());
  controls.setCurrentScenario("/scenarios/default.yaml");
  controls.show();
  QSignalSpy restarts(&controls, &SimulationControls::restartRequested);

  // An empty seed box keeps the scenario's own seed.
  QTest::mouseClick(controls.restartButton(), Qt::LeftButton);
  ASSERT_EQ(restarts.count(), 1);
  EXPECT_EQ(requestAt(restarts, 0).scenario_path, "/scenarios/default.yaml");
  EXPECT_FALSE(requestAt(restarts, 0).seed.has_value());

  controls.scenarioBox()->setCurrentIndex(1);
  QTest::keyClicks(controls.seedEdit(), "18446744073709551615");
  QTest::mouseClick(controls.restartButton(), Qt::LeftButton);
  ASSERT_EQ(restarts.count(), 2);
  EXPECT_EQ(requestAt(restarts, 1).scenario_path, "/scenarios/follow_short.yaml");
  ASSERT_TRUE(requestAt(restarts, 1).seed.has_value());
  EXPECT_EQ(*requestAt(restarts, 1).seed, 18446744073709551615ull);

  // Return in the seed box restarts too.
  controls.seedEdit()->setText("7");
  QTest::keyClick(controls.seedEdit(), Qt::Key_Return);
  ASSERT_EQ(restarts.count(), 3);
  EXPECT_EQ(*requestAt(restarts, 2).seed, 7u);
}

TEST(SimulationControlsTest, AnOutOfRangeSeedIsRefusedWithWhatIsAllowed) {
  attendant::testing::qtTestApp();
  SimulationControls controls;
  controls.setScenarios(scenarios());
  QSignalSpy restarts(&controls, &SimulationControls::restartRequested);
  controls.seedEdit()->setText("18446744073709551616");  // 2^64
  QTest::mouseClick(controls.restartButton(), Qt::LeftButton);
  EXPECT_EQ(restarts.count(), 0);
  EXPECT_TRUE(controls.messageIsError());
  EXPECT_TRUE(controls.messageText().contains("18446744073709551615"))
      << controls.messageText().toStdString();

  EXPECT_FALSE(parseSeedText("12a").error.isEmpty());
  EXPECT_FALSE(parseSeedText("-1").error.isEmpty());
  EXPECT_EQ(parseSeedText(" 42 ").seed.value_or(0), 42u);
  EXPECT_FALSE(parseSeedText("").seed.has_value());
  EXPECT_TRUE(parseSeedText("").error.isEmpty());
}

TEST(SimulationControlsTest, BrowseAddsAFileOutsideTheFolderAndSelectsIt) {
  attendant::testing::qtTestApp();
  SimulationControls controls;
  controls.setScenarios(scenarios());
  controls.setScenarioDirectory("/scenarios");
  QString asked_in;
  controls.setFilePicker([&asked_in](const QString& directory) {
    asked_in = directory;
    return QString("/elsewhere/my_trial.yaml");
  });
  QTest::mouseClick(controls.browseButton(), Qt::LeftButton);
  EXPECT_EQ(asked_in, "/scenarios");
  EXPECT_EQ(controls.selectedScenario(), "/elsewhere/my_trial.yaml");
  EXPECT_EQ(controls.scenarioBox()->currentText(), "my_trial");
  EXPECT_EQ(controls.scenarioBox()->count(), 3);

  // A cancelled dialog changes nothing.
  controls.setFilePicker([](const QString&) { return QString(); });
  QTest::mouseClick(controls.browseButton(), Qt::LeftButton);
  EXPECT_EQ(controls.selectedScenario(), "/elsewhere/my_trial.yaml");
  // A new list keeps the chosen file.
  controls.setScenarios(scenarios());
  EXPECT_EQ(controls.selectedScenario(), "/elsewhere/my_trial.yaml");
}

TEST(SimulationControlsTest, StepIsEnabledOnlyWhilePaused) {
  attendant::testing::qtTestApp();
  SimulationControls controls;
  controls.show();
  QSignalSpy pauses(&controls, &SimulationControls::pauseToggled);
  QSignalSpy steps(&controls, &SimulationControls::stepRequested);
  EXPECT_FALSE(controls.stepButton()->isEnabled());
  EXPECT_EQ(controls.pauseButton()->text(), "Pause");

  QTest::mouseClick(controls.pauseButton(), Qt::LeftButton);
  ASSERT_EQ(pauses.count(), 1);
  EXPECT_TRUE(pauses.at(0).at(0).toBool());
  EXPECT_EQ(controls.pauseButton()->text(), "Resume");
  ASSERT_TRUE(controls.stepButton()->isEnabled());
  QTest::mouseClick(controls.stepButton(), Qt::LeftButton);
  QTest::mouseClick(controls.stepButton(), Qt::LeftButton);
  EXPECT_EQ(steps.count(), 2);

  QTest::mouseClick(controls.pauseButton(), Qt::LeftButton);
  EXPECT_FALSE(pauses.at(1).at(0).toBool());
  EXPECT_FALSE(controls.stepButton()->isEnabled());
  // The menu's Pause (setPaused) emits nothing back.
  controls.setPaused(true);
  EXPECT_EQ(pauses.count(), 2);
  EXPECT_TRUE(controls.stepButton()->isEnabled());
}

TEST(SimulationControlsTest, UnavailableDisablesEverythingWithTheReason) {
  attendant::testing::qtTestApp();
  SimulationControls controls;
  controls.setScenarios(scenarios());
  controls.setPaused(true);
  controls.setAvailable(false, "a recorded session is played from the timeline");
  QSignalSpy restarts(&controls, &SimulationControls::restartRequested);
  for (QWidget* control : std::initializer_list<QWidget*>{
           controls.scenarioBox(), controls.seedEdit(), controls.browseButton(),
           controls.restartButton(), controls.pauseButton(), controls.stepButton()}) {
    EXPECT_FALSE(control->isEnabled()) << control->objectName().toStdString();
    EXPECT_TRUE(control->toolTip().contains("timeline")) << control->objectName().toStdString();
  }
  QTest::mouseClick(controls.restartButton(), Qt::LeftButton);
  EXPECT_EQ(restarts.count(), 0);

  controls.setAvailable(true);
  EXPECT_TRUE(controls.restartButton()->isEnabled());
  EXPECT_FALSE(controls.restartButton()->toolTip().contains("timeline"));
}

TEST(SimulationControlsTest, AnErrorShowsWholeOnItsOwnLineUntilDismissed) {
  attendant::testing::qtTestApp();
  SimulationControls controls;
  controls.show();
  EXPECT_FALSE(controls.messageLine()->isVisible());
  const QString long_error = "Cannot restart: broken.yaml:2: " + QString(300, 'x');
  controls.showMessage(long_error, true);
  EXPECT_EQ(controls.messageText(), long_error);
  EXPECT_TRUE(controls.messageIsError());
  EXPECT_TRUE(controls.messageLine()->isVisible());
  auto* text = controls.findChild<QLabel*>("simulationMessage");
  ASSERT_NE(text, nullptr);
  EXPECT_EQ(text->text(), long_error) << "not elided";
  EXPECT_TRUE(text->wordWrap());
  QTest::mouseClick(controls.findChild<QPushButton*>("dismissMessageButton"), Qt::LeftButton);
  EXPECT_FALSE(controls.messageLine()->isVisible());

  controls.showMessage("restarted default with seed 11", false);
  EXPECT_FALSE(controls.messageIsError());
  EXPECT_TRUE(controls.messageLine()->isVisible());
}

}  // namespace
}  // namespace attendant::widgets
