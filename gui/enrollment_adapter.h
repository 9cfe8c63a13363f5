// /enrollment/status -> the enrollment panel's progress, with the
// validation score distributions once training is done.
#pragma once

#include "backend/msgs/enrollment_msgs.h"
#include "widgets/enrollment_panel.h"

namespace attendant::gui {

// One modality's validation scores as a distribution plot's data.
widgets::ScoreDistribution scoreDistribution(const msg::ValidationScores& scores,
                                             const QString& title, const QString& score_label);

widgets::EnrollmentProgress enrollmentProgress(const msg::EnrollmentStatus& status);

}  // namespace attendant::gui
