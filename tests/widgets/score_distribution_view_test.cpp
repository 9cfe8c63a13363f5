// The validation score histogram on known input: genuine scores around 0.1,
// impostors around 0.85, a threshold at 0.42 accepting below. Bin counts,
// and pixels: green bars where the genuine scores are, red ones where the
// impostors are, the threshold line at its score, nothing drawn in between.
#include "widgets/score_distribution_view.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QPixmap>
#include <cmath>
#include <memory>

#include "tests/widgets/qt_test_app.h"

namespace attendant::widgets {
namespace {

ScoreDistribution knownInput() {
  ScoreDistribution d;
  d.title = "Face";
  d.score_label = "normalised distance";
  d.genuine = {0.11, 0.12, 0.13, 0.14, 0.31};         // bins 2 (four) and 6 (one)
  d.impostor = {0.86, 0.87, 0.88, 0.89, 0.61, 0.62};  // bins 17 (four) and 12 (two)
  d.threshold = 0.42;
  d.accept_below = true;
  return d;
}

bool isGreen(QRgb c) { return qGreen(c) > qRed(c) + 60 && qGreen(c) > qBlue(c) + 60; }
bool isRed(QRgb c) { return qRed(c) > qGreen(c) + 80 && qRed(c) > qBlue(c) + 80; }
bool isThreshold(QRgb c) { return qRed(c) > 200 && qGreen(c) > 170 && qBlue(c) < 140; }

class ScoreDistributionViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    attendant::testing::qtTestApp();
    view_ = std::make_unique<ScoreDistributionView>();
    view_->resize(400, 180);
    view_->setDistribution(knownInput());
    view_->show();
    QApplication::processEvents();
    image_ = view_->grab().toImage();
  }
  // A pixel in the middle of `bin`, `share` of the way up the plot's height.
  QRgb inBin(int bin, double height_fraction) const {
    const double lo = (bin + 0.5) / ScoreDistributionView::kBins;
    const QRectF area = view_->plotArea();
    const int x = static_cast<int>(view_->xOf(lo));
    const int y = static_cast<int>(area.bottom() - height_fraction * area.height());
    return image_.pixel(x, y);
  }

  std::unique_ptr<ScoreDistributionView> view_;  // after the QApplication
  QImage image_;
};

TEST_F(ScoreDistributionViewTest, CountsEachClassPerBin) {
  const QVector<int> genuine = view_->genuineCounts();
  const QVector<int> impostor = view_->impostorCounts();
  ASSERT_EQ(genuine.size(), ScoreDistributionView::kBins);
  EXPECT_EQ(genuine[2], 4);
  EXPECT_EQ(genuine[6], 1);
  EXPECT_EQ(impostor[17], 4);
  EXPECT_EQ(impostor[12], 2);
  int total = 0;
  for (int c : genuine) total += c;
  for (int c : impostor) total += c;
  EXPECT_EQ(total, 11);
  // Out of range scores land in the end bins rather than vanishing.
  ScoreDistribution wide = knownInput();
  wide.genuine = {-0.5, 1.5};
  view_->setDistribution(wide);
  EXPECT_EQ(view_->genuineCounts().front(), 1);
  EXPECT_EQ(view_->genuineCounts().back(), 1);
}

TEST_F(ScoreDistributionViewTest, BarsAndThresholdAreDrawnWhereTheScoresAre) {
  QDir().mkpath(ATTENDANT_SCREENSHOT_DIR);
  image_.save(QString(ATTENDANT_SCREENSHOT_DIR) + "/score_distribution.png");
  // Both classes' tallest bins hold 4/5 and 4/6 of their samples: the
  // genuine bar is the top of the axis, the impostor bar 5/6 of it.
  EXPECT_TRUE(isGreen(inBin(2, 0.5))) << std::hex << inBin(2, 0.5);
  EXPECT_TRUE(isGreen(inBin(2, 0.9)));
  EXPECT_TRUE(isRed(inBin(17, 0.5))) << std::hex << inBin(17, 0.5);
  EXPECT_FALSE(isRed(inBin(17, 0.9))) << "the impostor bar is lower than the genuine one";
  EXPECT_TRUE(isGreen(inBin(6, 0.1)));  // one genuine score of five: a short bar
  EXPECT_FALSE(isGreen(inBin(6, 0.4)));
  EXPECT_TRUE(isRed(inBin(12, 0.3)));
  // Empty bins stay empty.
  for (int bin : {0, 4, 9, 15, 19}) {
    EXPECT_FALSE(isGreen(inBin(bin, 0.1)) || isRed(inBin(bin, 0.1))) << "bin " << bin;
  }
  // The threshold: a vertical line at 0.42 from the top to the bottom.
  const QRectF area = view_->plotArea();
  const int x = static_cast<int>(std::round(view_->xOf(0.42)));
  int line_rows = 0;
  for (int y = static_cast<int>(area.top()) + 16; y < static_cast<int>(area.bottom()); ++y) {
    bool hit = false;
    for (int dx = -1; dx <= 1; ++dx) hit = hit || isThreshold(image_.pixel(x + dx, y));
    line_rows += hit;
  }
  EXPECT_GE(line_rows, static_cast<int>(area.height()) - 20);
  // The accepted side (below the threshold) is shaded lighter than the rejected side.
  const QRgb accepted = inBin(5, 0.7);
  const QRgb rejected = inBin(14, 0.7);
  EXPECT_GT(qGreen(accepted), qGreen(rejected));
}

TEST_F(ScoreDistributionViewTest, WithoutScoresSaysSo) {
  view_->setDistribution({});
  EXPECT_EQ(view_->genuineCounts().size(), ScoreDistributionView::kBins);
  const QImage empty = view_->grab().toImage();
  for (int bin = 0; bin < ScoreDistributionView::kBins; ++bin) {
    const int x = static_cast<int>(view_->xOf((bin + 0.5) / ScoreDistributionView::kBins));
    const QRgb c = empty.pixel(x, static_cast<int>(view_->plotArea().bottom() - 3));
    EXPECT_FALSE(isGreen(c) || isRed(c)) << "bin " << bin;
  }
}

}  // namespace
}  // namespace attendant::widgets
