#include "widgets/recognition_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QFontMetricsF>
#include <QPixmap>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

TEST(RecognitionViewTest, BarsAreProportionalAndTheThresholdIsDrawn) {
  attendant::testing::qtTestApp();
  RecognitionView view;
  view.resize(420, 300);
  PersonScores user;
  user.label = "body 1";
  user.face = 0.8;
  user.body = 0.5;
  user.dress = 1.0;
  user.fused = 0.9;
  user.accepted = true;
  user.fired_rules = QStringList{"if face is HIGH and body is HIGH then VERY_HIGH  (0.62)"};
  PersonScores other;
  other.label = "body 2";
  other.body = 0.25;  // face and dress missing
  other.fused = 0.3;
  view.setPeople({user, other}, 0.75);
  view.show();
  QApplication::processEvents();
  ASSERT_EQ(view.personCount(), 2);

  const QRectF frame = view.barFrame(0, RecognitionView::kBody);
  EXPECT_NEAR(view.barFill(0, RecognitionView::kBody).width(), 0.5 * frame.width(), 1e-9);
  EXPECT_NEAR(view.barFill(0, RecognitionView::kDress).width(), frame.width(), 1e-9);
  EXPECT_TRUE(view.barFill(1, RecognitionView::kFace).isNull());  // missing modality
  EXPECT_NEAR(view.thresholdX(), frame.left() + 0.75 * frame.width(), 1e-9);
  // The second person's rows start below the first's (its rule line included).
  EXPECT_GT(view.barFrame(1, RecognitionView::kFace).top(),
            view.barFrame(0, RecognitionView::kFused).bottom() + 10);

  const QImage image = view.grab().toImage();
  const QRectF fused = view.barFrame(0, RecognitionView::kFused);
  const QColor line =
      image.pixelColor(static_cast<int>(view.thresholdX()), static_cast<int>(fused.center().y()));
  EXPECT_GT(line.red(), 200);
  EXPECT_GT(line.green(), 180);  // the yellow threshold line
  const QColor filled =
      image.pixelColor(static_cast<int>(fused.left() + 5), static_cast<int>(fused.center().y()));
  EXPECT_GT(filled.red(), 200);  // accepted: orange
  EXPECT_LT(filled.blue(), 120);
}

TEST(RecognitionViewTest, CompactRuleKeepsEveryTermTheConsequentAndTheStrength) {
  EXPECT_EQ(
      compactRule("if face_distance is LOW and body_similarity is HIGH and dress_similarity "
                  "is HIGH then user_score is VERY_HIGH  (0.82)"),
      QString::fromUtf8("face LOW \u2227 body HIGH \u2227 dress HIGH \u2192 user VERY_HIGH  0.82"));
  EXPECT_EQ(compactRule("if body_similarity is HIGH or dress_similarity is not LOW then "
                        "user_score is HIGH"),
            QString::fromUtf8("body HIGH \u2228 dress not LOW \u2192 user HIGH"));
  EXPECT_EQ(compactRule("no rule here (0.5)"), "no rule here (0.5)");
}

// Two rules that differ only at their end must look different at the
// dock's width: the old view cut both at the right edge.
TEST(RecognitionViewTest, FiredRulesFitTheWidthAndShowTheirConsequentAndStrength) {
  attendant::testing::qtTestApp();
  const QStringList rules = {
      "if face_distance is LOW and body_similarity is HIGH and dress_similarity is HIGH then "
      "user_score is VERY_HIGH  (0.82)",
      "if face_distance is MEDIUM and body_similarity is HIGH and dress_similarity is HIGH then "
      "user_score is HIGH  (0.41)",
      "if face_distance is HIGH and body_similarity is HIGH and dress_similarity is HIGH then "
      "user_score is MEDIUM  (0.12)",
      "if face_distance is HIGH and body_similarity is LOW and dress_similarity is LOW then "
      "user_score is VERY_LOW  (0.05)"};
  for (const int width : {240, 300, 420}) {
    RecognitionView view;
    view.resize(width, 300);
    PersonScores user;
    user.label = "body 1";
    user.body = 0.9;
    user.fused = 0.8;
    user.fired_rules = rules;
    PersonScores other;
    other.label = "body 2";
    other.fused = 0.2;
    other.fired_rules = rules.mid(3);
    view.setPeople({user, other}, 0.75);
    const QFontMetricsF metrics(view.font());
    QStringList shown;
    for (int r = 0; r < RecognitionView::kRulesShown; ++r) {
      const QString text = view.ruleText(0, r);
      const QRectF at = view.ruleRect(0, r);
      shown.append(text);
      EXPECT_EQ(view.ruleToolTip(0, r), rules[r]);
      EXPECT_LE(at.right(), width) << text.toStdString();
      // Every word fits in the rule's rectangle once wrapped.
      const QRectF needed = metrics.boundingRect(QRectF(0, 0, at.width(), 1e6),
                                                 Qt::AlignLeft | Qt::TextWordWrap, text);
      EXPECT_LE(needed.width(), at.width() + 0.5) << text.toStdString();
      EXPECT_LE(needed.height(), at.height() + 0.5) << text.toStdString();
      if (r > 0) {
        EXPECT_GE(at.top(), view.ruleRect(0, r - 1).bottom());
      }
    }
    EXPECT_TRUE(view.ruleText(0, 3).isEmpty());  // only the strongest three
    EXPECT_TRUE(shown[0].contains("VERY_HIGH") && shown[0].contains("0.82"));
    EXPECT_TRUE(shown[1].contains("user HIGH") && shown[1].contains("0.41"));
    EXPECT_TRUE(shown[2].contains("user MEDIUM") && shown[2].contains("0.12"));
    EXPECT_NE(shown[0], shown[1]);
    // The next person starts below the last wrapped rule.
    EXPECT_GT(view.barFrame(1, RecognitionView::kFace).top(), view.ruleRect(0, 2).bottom());
    EXPECT_GE(view.minimumHeight(), view.ruleRect(1, 0).bottom());
  }
}

}  // namespace
}  // namespace attendant::widgets
