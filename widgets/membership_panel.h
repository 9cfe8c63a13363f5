// The fuzzy fusion's membership functions, one small plot per variable
// (face distance, body and dress similarity, user score), with every
// tracked person's current value marked on them: shows why the rules that
// fired did (which sets each input falls in, and how far).
#pragma once

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QVector>
#include <QWidget>
#include <optional>

namespace attendant::widgets {

struct MembershipTerm {
  QString name;            // "LOW"
  QVector<QPointF> curve;  // (x, membership in [0, 1]) in increasing x
};

struct MembershipVariable {
  QString name;  // "face_distance"
  double min = 0.0;
  double max = 1.0;
  QVector<MembershipTerm> terms;
};

struct MembershipMarker {
  double x = 0.0;  // the input's value
  QColor color;
  QString label;  // short: the person's body id
};

// GUI thread only.
class MembershipPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MembershipPanel(QWidget* parent = nullptr);

  void setVariables(const QVector<MembershipVariable>& variables);
  // Markers of one variable (by name); unknown names are ignored.
  void setMarkers(const QString& variable, const QVector<MembershipMarker>& markers);
  // A vertical line across one variable's plot (the accept threshold).
  void setThreshold(const QString& variable, std::optional<double> x);

  int variableCount() const { return variables_.size(); }
  QVector<MembershipMarker> markers(const QString& variable) const;
  // Where one variable's plot area is, and the pixel x of a value in it (tests).
  QRectF plotRect(int variable) const;
  double pixelX(int variable, double x) const;
  // Where each term's name of one variable is drawn, in term order: centred
  // over the term's peak (the middle of a plateau) and moved down a row when
  // it would overlap an earlier name, so close sets stay readable (tests).
  QVector<QRectF> termLabelRects(int variable) const;

  QSize minimumSizeHint() const override { return {240, 160}; }
  QSize sizeHint() const override { return {360, 240}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  int indexOf(const QString& variable) const;
  QFont labelFont() const;

  QVector<MembershipVariable> variables_;
  QVector<QVector<MembershipMarker>> markers_;
  QVector<std::optional<double>> thresholds_;
};

}  // namespace attendant::widgets
