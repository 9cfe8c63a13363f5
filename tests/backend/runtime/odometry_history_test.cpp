#include "backend/runtime/odometry_history.h"

#include <gtest/gtest.h>

#include <memory>

namespace attendant {
namespace {

std::shared_ptr<const msg::Odometry> sample(double t, double x, double v) {
  auto o = std::make_shared<msg::Odometry>();
  o->header.stamp = Stamp::fromSeconds(t);
  o->pose = {x, 0.0, 0.0};
  o->linear_velocity = v;
  return o;
}

TEST(OdometryHistory, LatestNotAfterAndInterpolatedLookups) {
  OdometryHistory history(3);
  EXPECT_FALSE(history.at(Stamp::fromSeconds(1.0)).has_value());
  EXPECT_FALSE(history.latestNotAfter(Stamp::fromSeconds(1.0)).has_value());
  history.add(sample(0.00, 0.00, 1.0));
  history.add(sample(0.02, 0.02, 1.0));
  // Between two samples: the newest before, or the interpolation.
  EXPECT_DOUBLE_EQ(history.latestNotAfter(Stamp::fromSeconds(0.015))->x, 0.0);
  EXPECT_NEAR(history.at(Stamp::fromSeconds(0.015))->x, 0.015, 1e-12);
  // After the newest: carried forward with its velocity.
  EXPECT_NEAR(history.at(Stamp::fromSeconds(0.03))->x, 0.03, 1e-12);
  EXPECT_DOUBLE_EQ(history.latestNotAfter(Stamp::fromSeconds(0.03))->x, 0.02);
  // The capacity drops the oldest; a stamp before all gives the oldest kept.
  history.add(sample(0.04, 0.04, 1.0));
  history.add(sample(0.06, 0.06, 1.0));
  EXPECT_DOUBLE_EQ(history.at(Stamp::fromSeconds(0.0))->x, 0.02);
  EXPECT_DOUBLE_EQ(history.latestNotAfter(Stamp::fromSeconds(0.0))->x, 0.02);
}

}  // namespace
}  // namespace attendant
