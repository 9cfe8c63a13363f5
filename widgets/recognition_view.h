// Recognition per person: bars for the face, body-size and dress-colour
// match and the fused score against the acceptance threshold, the decision,
// and the fuzzy rules that fired with their strengths.
#pragma once

#include <QRectF>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>
#include <optional>

namespace attendant::widgets {

struct PersonScores {
  QString label;                // "body 3 / track 12"
  std::optional<double> face;   // match in [0, 1], 1 = same person; empty if not measured
  std::optional<double> body;   // [0, 1]
  std::optional<double> dress;  // [0, 1]
  std::optional<double> fused;  // [0, 1]
  bool accepted = false;        // the fused decision
  QStringList fired_rules;      // strongest first, "IF ... THEN ... (0.62)"
};

// The compact form of a fired rule, so that it fits a dock's width:
// "face LOW ∧ body HIGH → user VERY_HIGH  0.62". Variable names are cut at their
// first '_', "and" becomes U+2227, "or" U+2228, "then" U+2192, and the trailing
// "(strength)" is kept. Text that is not "if ... then ..." is returned unchanged.
QString compactRule(const QString& rule);

// GUI thread only.
class RecognitionView : public QWidget {
  Q_OBJECT

 public:
  enum Bar { kFace = 0, kBody, kDress, kFused, kBarCount };

  explicit RecognitionView(QWidget* parent = nullptr);

  void setPeople(const QVector<PersonScores>& people, double accept_threshold);
  int personCount() const { return people_.size(); }
  // The full-scale rectangle of one bar (score 1 fills it) and the filled
  // part, for tests; empty when the row or bar does not exist.
  QRectF barFrame(int person, Bar bar) const;
  QRectF barFill(int person, Bar bar) const;
  // x of the threshold line across the fused bars.
  double thresholdX() const;
  // The strongest fired rules shown per person, and where each one is drawn
  // (word-wrapped to the view's width), its shown text (compact form) and
  // its tooltip (the full rule); empty when the rule is not shown.
  static constexpr int kRulesShown = 3;
  QRectF ruleRect(int person, int rule) const;
  QString ruleText(int person, int rule) const;
  QString ruleToolTip(int person, int rule) const;

  QSize sizeHint() const override { return QSize(360, 260); }

 protected:
  bool event(QEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  double rowHeight(int person) const;
  double rowTop(int person) const;
  std::optional<double> value(int person, Bar bar) const;
  int rulesShown(int person) const;
  double ruleTextWidth() const;
  double ruleHeight(const QString& text) const;
  void updateMinimumHeight();

  QVector<PersonScores> people_;
  double threshold_ = 0.75;
};

}  // namespace attendant::widgets
