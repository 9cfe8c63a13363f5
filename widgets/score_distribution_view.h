// The validation score distributions of a verifier: histograms of the
// genuine scores (the user's own held-out samples) and of the impostor scores
// (other people's), each as the share of its own samples per bin so that a
// small genuine set is as visible as a large impostor set, with the
// acceptance threshold as a vertical line and the accepted side shaded.
// Plain data in (ScoreDistribution); it emits nothing.
#pragma once

#include <QColor>
#include <QRectF>
#include <QString>
#include <QVector>
#include <QWidget>

namespace attendant::widgets {

struct ScoreDistribution {
  QString title;        // "Face"
  QString score_label;  // the x axis: "normalised distance (low = match)"
  QVector<double> genuine;
  QVector<double> impostor;
  double threshold = 0.5;
  bool accept_below = false;  // accepted at or below the threshold (a distance), else at or above
  double min = 0.0;           // the score axis; scores outside are counted in the end bins
  double max = 1.0;
};

// GUI thread only.
class ScoreDistributionView : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kBins = 20;
  static const QColor kGenuineColor;
  static const QColor kImpostorColor;
  static const QColor kThresholdColor;

  explicit ScoreDistributionView(QWidget* parent = nullptr);

  void setDistribution(const ScoreDistribution& distribution);
  const ScoreDistribution& distribution() const { return distribution_; }
  // Samples per bin (kBins bins over [min, max]); for tests and tooltips.
  QVector<int> genuineCounts() const { return genuine_counts_; }
  QVector<int> impostorCounts() const { return impostor_counts_; }
  // Where the histogram is drawn, and the x of a score in it.
  QRectF plotArea() const;
  double xOf(double score) const;
  // The bar height of a share of a class's samples, from the plot's bottom.
  double yOf(double share) const;
  QSize sizeHint() const override { return {320, 150}; }
  QSize minimumSizeHint() const override { return {200, 110}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QVector<int> binned(const QVector<double>& scores) const;
  // The largest share of any bin of either class: the top of the y axis.
  double topShare() const;

  ScoreDistribution distribution_;
  QVector<int> genuine_counts_;
  QVector<int> impostor_counts_;
};

}  // namespace attendant::widgets
