#include "widgets/enrollment_panel.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QGroupBox>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

using State = EnrollmentProgress::State;

EnrollmentProgress capturing() {
  EnrollmentProgress p;
  p.state = State::kCapturing;
  p.person = "carol";
  p.frames_seen = 12;
  p.frames_target = 30;
  p.frames_rejected = 3;
  p.last_rejection = "face too blurred";
  p.face_samples = 7;
  p.skeleton_samples = 9;
  return p;
}

TEST(EnrollmentPanelTest, ShowsThePickedPersonUntilCleared) {
  attendant::testing::qtTestApp();
  EnrollmentPanel panel;
  EXPECT_EQ(panel.pickedBody(), 0u);
  EXPECT_TRUE(panel.pickedText().contains("nearest the camera"));
  panel.setPickedBody(4);
  EXPECT_EQ(panel.pickedBody(), 4u);
  EXPECT_TRUE(panel.pickedText().contains("body 4"));
  auto* clear = panel.findChild<QPushButton*>("enrollUnpick");
  ASSERT_NE(clear, nullptr);
  ASSERT_TRUE(clear->isEnabled());
  QTest::mouseClick(clear, Qt::LeftButton);
  EXPECT_EQ(panel.pickedBody(), 0u);
  EXPECT_FALSE(clear->isEnabled());
}

TEST(EnrollmentPanelTest, StartNeedsANameAndTheConsent) {
  attendant::testing::qtTestApp();
  EnrollmentPanel panel;
  panel.show();
  QSignalSpy starts(&panel, &EnrollmentPanel::startRequested);
  EXPECT_FALSE(panel.startButton()->isEnabled());
  EXPECT_FALSE(panel.cancelButton()->isEnabled());

  QTest::keyClicks(panel.nameEdit(), "  carol ");
  EXPECT_FALSE(panel.startButton()->isEnabled()) << "no consent yet";
  EXPECT_TRUE(panel.startButton()->toolTip().contains("consent"));
  QTest::mouseClick(panel.consentBox(), Qt::LeftButton);
  ASSERT_TRUE(panel.consentBox()->isChecked());
  EXPECT_TRUE(panel.startButton()->isEnabled());

  // Another name: the consent was for carol.
  QTest::keyClick(panel.nameEdit(), Qt::Key_A);
  EXPECT_FALSE(panel.consentBox()->isChecked());
  EXPECT_FALSE(panel.startButton()->isEnabled());
  QTest::keyClick(panel.nameEdit(), Qt::Key_Backspace);
  QTest::mouseClick(panel.consentBox(), Qt::LeftButton);

  // A name of blanks is no name.
  panel.nameEdit()->setText("   ");
  EXPECT_FALSE(panel.startButton()->isEnabled());
  panel.nameEdit()->setText("  carol ");
  ASSERT_TRUE(panel.startButton()->isEnabled());

  QTest::mouseClick(panel.startButton(), Qt::LeftButton);
  ASSERT_EQ(starts.count(), 1);
  EXPECT_EQ(starts.at(0).at(0).toString(), "carol");
  // The consent is used up by the request.
  EXPECT_FALSE(panel.consentBox()->isChecked());
  EXPECT_FALSE(panel.startButton()->isEnabled());

  panel.setConnected(false);
  QTest::mouseClick(panel.consentBox(), Qt::LeftButton);
  EXPECT_FALSE(panel.startButton()->isEnabled());
  panel.setConnected(true);
  EXPECT_TRUE(panel.startButton()->isEnabled());
}

TEST(EnrollmentPanelTest, ProgressAndQualityFeedbackFollowTheStatus) {
  attendant::testing::qtTestApp();
  EnrollmentPanel panel;
  panel.show();
  QSignalSpy cancels(&panel, &EnrollmentPanel::cancelRequested);
  panel.nameEdit()->setText("dave");
  panel.consentBox()->setChecked(true);

  panel.setProgress(capturing());
  EXPECT_EQ(panel.state(), State::kCapturing);
  EXPECT_TRUE(panel.stateText().contains("CAPTURING"));
  EXPECT_TRUE(panel.stateText().contains("carol"));
  EXPECT_EQ(panel.progressBar()->maximum(), 30);
  EXPECT_EQ(panel.progressBar()->value(), 12);
  const QString feedback = panel.feedbackText();
  EXPECT_TRUE(feedback.contains("face samples 7")) << feedback.toStdString();
  EXPECT_TRUE(feedback.contains("skeleton samples 9")) << feedback.toStdString();
  EXPECT_TRUE(feedback.contains("3 of 12")) << feedback.toStdString();
  EXPECT_TRUE(feedback.contains("face too blurred")) << feedback.toStdString();
  EXPECT_TRUE(panel.resultText().isEmpty());
  // One enrollment at a time; the capture can be cancelled.
  EXPECT_FALSE(panel.startButton()->isEnabled());
  ASSERT_TRUE(panel.cancelButton()->isEnabled());
  QTest::mouseClick(panel.cancelButton(), Qt::LeftButton);
  EXPECT_EQ(cancels.count(), 1);

  EnrollmentProgress training = capturing();
  training.state = State::kTraining;
  training.frames_seen = 30;
  panel.setProgress(training);
  EXPECT_FALSE(panel.cancelButton()->isEnabled());
  EXPECT_FALSE(panel.startButton()->isEnabled());
  EXPECT_EQ(panel.progressBar()->value(), 30);

  EnrollmentProgress done = training;
  done.state = State::kDone;
  done.face_samples = 21;
  done.skeleton_samples = 27;
  done.face_far = 0.0;
  done.face_frr = 0.05;
  done.body_far = 0.125;
  done.body_frr = 0.0;
  done.user_id = 4;
  EXPECT_TRUE(panel.validationBox()->isHidden()) << "no scores before training ends";
  done.face_distribution.genuine = {0.1, 0.2};
  done.face_distribution.impostor = {0.7, 0.8, 0.9};
  done.body_distribution.genuine = {0.9};
  panel.setProgress(done);
  EXPECT_FALSE(panel.validationBox()->isHidden());
  EXPECT_FALSE(panel.faceDistributionView()->isHidden());
  EXPECT_EQ(panel.faceDistributionView()->distribution().impostor.size(), 3);
  EXPECT_EQ(panel.bodyDistributionView()->distribution().genuine.size(), 1);
  {
    // A look at the whole panel after training, both modalities drawn.
    EnrollmentProgress shown = done;
    shown.face_distribution.title = "Face (FAR 0.0 %, FRR 5.0 %)";
    shown.face_distribution.threshold = 0.42;
    shown.face_distribution.accept_below = true;
    shown.body_distribution.title = "Upper body (FAR 12.5 %, FRR 0.0 %)";
    shown.body_distribution.genuine = {0.81, 0.86, 0.9, 0.93};
    shown.body_distribution.impostor = {0.02, 0.04, 0.05, 0.1, 0.3, 0.62, 0.05, 0.01};
    shown.body_distribution.threshold = 0.5;
    panel.setProgress(shown);
    panel.resize(440, 760);
    QApplication::processEvents();
    QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
    EXPECT_TRUE(
        panel.grab().save(QString(ATTENDANT_SCREENSHOT_DIR) + "/enrollment_panel_done.png"));
  }
  EXPECT_TRUE(panel.feedbackText().contains("face samples 21"));
  const QString result = panel.resultText();
  EXPECT_TRUE(result.contains("enrolled")) << result.toStdString();
  EXPECT_TRUE(result.contains("user 4")) << result.toStdString();
  EXPECT_TRUE(result.contains("FRR 5.0 %")) << result.toStdString();
  EXPECT_TRUE(result.contains("FAR 12.5 %")) << result.toStdString();
  EXPECT_FALSE(panel.cancelButton()->isEnabled());
  EXPECT_TRUE(panel.startButton()->isEnabled());  // dave, with consent, may be next
  done.face_samples = 0;                          // the person had their back to the camera
  panel.setProgress(done);
  EXPECT_TRUE(panel.resultText().contains("no face samples")) << panel.resultText().toStdString();
  EXPECT_TRUE(panel.resultText().contains("FAR 12.5 %"));
  EXPECT_TRUE(panel.faceDistributionView()->isHidden()) << "no face model, no face scores";

  EnrollmentProgress failed = capturing();
  failed.state = State::kFailed;
  failed.detail = "too few face samples (2 of 10)";
  panel.setProgress(failed);
  EXPECT_TRUE(panel.validationBox()->isHidden());
  EXPECT_TRUE(panel.resultText().contains("failed"));
  EXPECT_TRUE(panel.resultText().contains("too few face samples"));

  panel.showReply("ENROLL_START", false, "an enrollment is already capturing");
  EXPECT_TRUE(panel.replyText().contains("refused"));
  EXPECT_TRUE(panel.replyText().contains("already capturing"));
}

TEST(EnrollmentPanelTest, DeleteAsksForConfirmationFirst) {
  attendant::testing::qtTestApp();
  EnrollmentPanel panel;
  panel.show();
  // The enrolled users table deletes; the id box is for a remote robot only.
  EXPECT_FALSE(panel.deleteByIdVisible());
  EXPECT_FALSE(panel.deleteEdit()->isVisible());
  panel.setDeleteByIdVisible(true);
  EXPECT_TRUE(panel.deleteEdit()->isVisible());
  QSignalSpy deletes(&panel, &EnrollmentPanel::deleteRequested);
  QStringList questions;
  bool answer = false;
  panel.setDeleteConfirmation([&](const QString& question) {
    questions.append(question);
    return answer;
  });
  EXPECT_FALSE(panel.deleteButton()->isEnabled());
  QTest::keyClicks(panel.deleteEdit(), " 7 ");
  ASSERT_TRUE(panel.deleteButton()->isEnabled());

  QTest::mouseClick(panel.deleteButton(), Qt::LeftButton);
  ASSERT_EQ(questions.size(), 1);
  EXPECT_TRUE(questions.at(0).contains("7"));
  EXPECT_EQ(deletes.count(), 0) << "declined: nothing is deleted";
  EXPECT_EQ(panel.deleteEdit()->text(), " 7 ");

  answer = true;
  QTest::mouseClick(panel.deleteButton(), Qt::LeftButton);
  EXPECT_EQ(questions.size(), 2);
  ASSERT_EQ(deletes.count(), 1);
  EXPECT_EQ(deletes.at(0).at(0).toString(), "7");
  EXPECT_TRUE(panel.deleteEdit()->text().isEmpty());
  EXPECT_FALSE(panel.deleteButton()->isEnabled());
}

}  // namespace
}  // namespace attendant::widgets
