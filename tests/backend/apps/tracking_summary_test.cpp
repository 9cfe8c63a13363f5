// CLEAR MOT of the people tracks against the ground truth on hand-made
// messages: who the laser sees, hits, misses, false positives and switches.
#include "backend/apps/tracking_summary.h"

#include <gtest/gtest.h>

#include <cmath>

namespace attendant {
namespace {

// A 180 deg scan from the base centre with a wall `wall` m ahead (a return
// on every beam at the wall's range along it), and a person's legs at
// `person` (base frame) replacing the beams that hit her.
std::shared_ptr<msg::LaserScan> scanWith(double wall, std::optional<Eigen::Vector2d> person) {
  auto scan = std::make_shared<msg::LaserScan>();
  scan->start_angle = -0.5 * kPi;
  scan->end_angle = 0.5 * kPi;
  scan->ranges.assign(361, 0.0);
  for (int i = 0; i < 361; ++i) {
    const double a = scan->start_angle + i * kPi / 360.0;
    if (std::cos(a) > 0.05) scan->ranges[i] = wall / std::cos(a);
    if (person && std::abs(a - std::atan2(person->y(), person->x())) < 0.03) {
      scan->ranges[i] = person->norm() - 0.1;
    }
  }
  return scan;
}

msg::GroundTruthPerson personAt(std::uint32_t id, double x, double y) {
  msg::GroundTruthPerson p;
  p.person_id = id;
  p.pose.translation() = Eigen::Vector3d(x, y, 0.0);
  return p;
}

msg::TrackedPerson trackAt(std::uint32_t id, double x, double y) {
  msg::TrackedPerson t;
  t.id = id;
  t.x = x;
  t.y = y;
  t.confirmed = true;
  return t;
}

TEST(TrackingSummary, TheLaserSeesAPersonItHasAReturnOnNotOneBehindAWall) {
  const Pose2D robot{1.0, 2.0, 0.5 * kPi};  // facing +y in the world
  const auto scan = scanWith(5.0, Eigen::Vector2d(3.0, 0.0));
  // 3 m ahead of the robot, that is at (1, 5) in the world: her legs are there.
  EXPECT_TRUE(TrackingSummary::laserSees(*scan, robot, {1.0, 5.0}));
  // Beyond the wall 5 m ahead.
  EXPECT_FALSE(TrackingSummary::laserSees(*scan, robot, {1.5, 8.5}));
  // Behind the robot, outside the 180 deg field of view.
  EXPECT_FALSE(TrackingSummary::laserSees(*scan, robot, {1.0, 0.5}));
  // In the open at the wall's range is seen (the wall returns are there).
  EXPECT_TRUE(TrackingSummary::laserSees(*scan, robot, {-1.0, 7.0}));
}

TEST(TrackingSummary, CountsHitsMissesFalsePositivesAndSwitches) {
  TrackingSummary summary;
  msg::Odometry odometry;  // odom = world here
  summary.onOdometry(odometry);
  // The robot at the origin facing +x; A at 2 m ahead, B at 3 m, C behind
  // the wall at 4 m: not visible, and her coasting track costs nothing.
  msg::GroundTruth truth;
  truth.people = {personAt(1, 2.0, 0.0), personAt(2, 3.0, 1.0), personAt(3, 6.0, 0.0)};
  auto scan = scanWith(4.0, Eigen::Vector2d(2.0, 0.0));
  // B's legs too.
  for (int i = 0; i < 361; ++i) {
    const double a = scan->start_angle + i * kPi / 360.0;
    if (std::abs(a - std::atan2(1.0, 3.0)) < 0.03) scan->ranges[i] = std::hypot(3.0, 1.0) - 0.1;
  }
  summary.onScan(scan);
  auto tracks = std::make_shared<msg::PeopleTracks>();
  // A is tracked (10 cm off), B is missed, C's track coasts, one track on clutter.
  tracks->people = {trackAt(5, 2.1, 0.0), trackAt(6, 6.0, 0.1), trackAt(7, 1.0, -1.5)};
  summary.onTracks(tracks);
  summary.onTruth(truth);
  TrackingCounts c = summary.counts();
  EXPECT_EQ(c.visible, 2u);
  EXPECT_EQ(c.matches, 1u);
  EXPECT_EQ(c.misses, 1u);
  EXPECT_EQ(c.false_positives, 1u);
  EXPECT_EQ(c.id_switches, 0u);
  EXPECT_NEAR(c.motp(), 0.1, 1e-9);
  EXPECT_NEAR(c.mota(), 1.0 - 2.0 / 2.0, 1e-12);

  // Next sample: A's track has a new id (a switch), B is found.
  auto next = std::make_shared<msg::PeopleTracks>();
  next->people = {trackAt(8, 2.0, 0.0), trackAt(9, 3.0, 1.0)};
  summary.onTracks(next);
  summary.onTruth(truth);
  c = summary.counts();
  EXPECT_EQ(c.visible, 4u);
  EXPECT_EQ(c.matches, 3u);
  EXPECT_EQ(c.misses, 1u);
  EXPECT_EQ(c.false_positives, 1u);
  EXPECT_EQ(c.id_switches, 1u);
  EXPECT_NEAR(c.mota(), 1.0 - 3.0 / 4.0, 1e-12);

  nlohmann::json metrics;
  summary.addTo(&metrics);
  EXPECT_NEAR(metrics["mota_frac"].get<double>(), 0.25, 1e-12);
  EXPECT_EQ(metrics["id_switches_count"].get<double>(), 1.0);
}

TEST(TrackingSummary, AddsNothingWithoutPeopleTracks) {
  TrackingSummary summary;
  summary.onTruth(msg::GroundTruth{});
  nlohmann::json metrics = nlohmann::json::object();
  summary.addTo(&metrics);
  EXPECT_TRUE(metrics.empty());
}

}  // namespace
}  // namespace attendant
