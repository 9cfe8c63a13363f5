// The fuzzy fusion's sets and the people's current inputs -> the
// membership panel's plots and markers.
#pragma once

#include <QString>
#include <QVector>
#include <map>

#include "backend/msgs/following_msgs.h"
#include "backend/recognition/fusion/fuzzy_fusion.h"
#include "widgets/membership_panel.h"

namespace attendant::gui {

// The three inputs and the output, in that order, as fuzzylite evaluates
// their terms.
QVector<widgets::MembershipVariable> membershipVariables(const recognition::FuzzyFusion& fusion);

// Per variable name, one marker per person that has the input: the face
// distance, body and dress similarity from `scores`, the fused score from
// `fusion` (may be null). The accepted user is orange, everyone else grey.
std::map<QString, QVector<widgets::MembershipMarker>> membershipMarkers(
    const msg::ModalityScores& scores, const msg::FusionResult* fusion);

}  // namespace attendant::gui
