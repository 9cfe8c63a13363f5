#include "gui/membership_adapter.h"

#include <QColor>

#include "gui/qt_text.h"

namespace attendant::gui {
namespace {

const QColor kUser(255, 140, 40);
const QColor kOther(170, 175, 185);

}  // namespace

QVector<widgets::MembershipVariable> membershipVariables(const recognition::FuzzyFusion& fusion) {
  QVector<widgets::MembershipVariable> variables;
  for (const char* name : {recognition::kFaceInput, recognition::kBodyInput,
                           recognition::kDressInput, recognition::kUserScoreOutput}) {
    widgets::MembershipVariable variable;
    variable.name = name;
    bool first = true;
    for (const recognition::MembershipCurve& curve : fusion.membershipCurves(name)) {
      widgets::MembershipTerm term{qs(curve.term), {}};
      for (const auto& [x, y] : curve.points) term.curve.append({x, y});
      if (!curve.points.empty()) {
        variable.min =
            first ? curve.points.front().first : std::min(variable.min, curve.points.front().first);
        variable.max =
            first ? curve.points.back().first : std::max(variable.max, curve.points.back().first);
        first = false;
      }
      variable.terms.append(term);
    }
    variables.append(variable);
  }
  return variables;
}

std::map<QString, QVector<widgets::MembershipMarker>> membershipMarkers(
    const msg::ModalityScores& scores, const msg::FusionResult* fusion) {
  std::map<QString, QVector<widgets::MembershipMarker>> markers;
  // Every variable gets an entry, so markers of people who left are cleared.
  for (const char* name : {recognition::kFaceInput, recognition::kBodyInput,
                           recognition::kDressInput, recognition::kUserScoreOutput}) {
    markers[name];
  }
  for (const auto& person : scores.people) {
    bool accepted = false;
    const msg::PersonFusion* fused = nullptr;
    if (fusion != nullptr) {
      for (const auto& f : fusion->people) {
        if (f.body_id == person.body_id) fused = &f;
      }
    }
    if (fused != nullptr) accepted = fused->accepted;
    const QColor color = accepted ? kUser : kOther;
    const QString label = QString::number(person.body_id);
    if (person.has_face)
      markers[recognition::kFaceInput].append({person.face_distance, color, label});
    if (person.has_body)
      markers[recognition::kBodyInput].append({person.body_similarity, color, label});
    if (person.has_dress) {
      markers[recognition::kDressInput].append({person.dress_similarity, color, label});
    }
    if (fused != nullptr)
      markers[recognition::kUserScoreOutput].append({fused->score, color, label});
  }
  return markers;
}

}  // namespace attendant::gui
