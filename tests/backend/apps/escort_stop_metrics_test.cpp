// Stop delays and false stops of the escort summary on hand-made runs.
#include "backend/apps/escort_stop_metrics.h"

#include <gtest/gtest.h>

namespace attendant {
namespace {

// Rough ground from x = 4 m to 9 m, as in wheelchair_human_led.
sim::Scenario corridor() {
  sim::Scenario scenario;
  sim::FloorRegion rough;
  rough.name = "rough";
  rough.type = sim::FloorType::kRough;
  rough.min = {4.0, -2.0};
  rough.max = {9.0, 2.0};
  scenario.floor.push_back(rough);
  return scenario;
}

// Pushes at 0.25 m/s from x0 for `seconds`, ground truth at 10 Hz.
double push(EscortStopMetrics& m, double t, double x0, double seconds) {
  for (double s = 0.0; s < seconds - 1e-9; s += 0.1) {
    m.onTruth(t + s, {x0 + 0.25 * s, 0.0}, 0);
  }
  return t + seconds;
}

TEST(EscortStopMetricsTest, DelaysRunFromTheEvidenceToTheSuspension) {
  EscortStopMetrics m;
  m.onTruth(1.0, {0.0, 0.0}, 0);
  m.onState(1.0, "pushing_forward", "GO_FORWARD");
  double t = push(m, 1.0, 0.0, 17.0);  // to x = 4.225: on the rough patch
  m.onOutlier(t);
  m.onState(t + 0.030, "suspended", "collision detected from attitude");
  m.onTruth(t + 3.0, {4.225, 0.0}, 0);
  m.onState(t + 3.0, "pushing_forward", "GO_FORWARD");  // relearns on rough ground
  t = push(m, t + 3.0, 4.25, 16.0);
  m.onObstacleStop(t);
  m.onState(t + 0.045, "suspended", "obstacle ahead");
  nlohmann::json metrics;
  m.addTo(corridor(), &metrics);
  EXPECT_NEAR(metrics["collision_stop_delay_max_ms"].get<double>(), 30.0, 1e-6);
  EXPECT_NEAR(metrics["obstacle_stop_delay_max_ms"].get<double>(), 45.0, 1e-6);
  // The outlier on entering the rough patch is the detection, not a false stop.
  EXPECT_EQ(metrics["false_stops_per_min_even"].get<double>(), 0.0);
  EXPECT_EQ(metrics["false_stops_per_min_rough"].get<double>(), 0.0);
  // Pushed on rough ground before relearning there does not count as rough.
  EXPECT_NEAR(metrics["pushed_even_s"].get<double>(), 15.9, 0.15);  // one 10 Hz sample
  EXPECT_NEAR(metrics["pushed_rough_after_relearning_s"].get<double>(), 15.9, 0.15);
}

TEST(EscortStopMetricsTest, OutliersWithoutCauseAreFalseStopsPerMinuteOfTheirTerrain) {
  EscortStopMetrics m;
  m.onTruth(0.0, {0.0, 0.0}, 0);
  m.onState(0.0, "pushing_forward", "GO_FORWARD");
  double t = push(m, 0.0, 0.0, 12.0);  // even ground only
  m.onOutlier(t);                      // nothing explains it
  m.onState(t + 0.02, "suspended", "collision detected from attitude");
  // Resumed on the rough patch (relearnt there): an outlier there is false too.
  m.onTruth(t + 1.0, {5.0, 0.0}, 0);
  m.onState(t + 1.0, "pushing_forward", "GO_FORWARD");
  t = push(m, t + 1.0, 5.0, 12.0);
  m.onOutlier(t);
  // A contact 0.4 s after the next one explains it: a collision, not false.
  m.onTruth(t + 5.0, {8.0, 0.0}, 1);
  m.onOutlier(t + 4.6);
  nlohmann::json metrics;
  m.addTo(corridor(), &metrics);
  EXPECT_NEAR(metrics["false_stops_per_min_even"].get<double>(), 1.0 / (11.9 / 60.0), 1e-6);
  EXPECT_NEAR(metrics["false_stops_per_min_rough"].get<double>(), 1.0 / (17.0 / 60.0), 1e-6);
  EXPECT_FALSE(metrics.contains("obstacle_stop_delay_max_ms"));
}

}  // namespace
}  // namespace attendant
