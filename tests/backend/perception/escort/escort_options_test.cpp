#include <gtest/gtest.h>

#include "backend/core/config/config.h"
#include "backend/perception/escort/bar_particle_filter.h"
#include "backend/perception/escort/face_particle_filter.h"
#include "backend/perception/escort/gesture_recognizer.h"
#include "backend/perception/escort/visual_obstacle_detector.h"

namespace attendant::perception {
namespace {

// The schema's defaults (resources/config/escort.yaml) equal the structs' defaults.
TEST(EscortOptionsTest, ConfigDefaultsMatchTheStructs) {
  const Config config;
  const BarParticleFilterOptions bar = BarParticleFilterOptions::fromConfig(config);
  const BarParticleFilterOptions bar0;
  EXPECT_EQ(bar.particles, bar0.particles);
  EXPECT_DOUBLE_EQ(bar.sigma_shape, bar0.sigma_shape);
  EXPECT_DOUBLE_EQ(bar.sigma_edge, bar0.sigma_edge);
  EXPECT_DOUBLE_EQ(bar.motion_yaw, bar0.motion_yaw);
  EXPECT_DOUBLE_EQ(bar.converged_xy, bar0.converged_xy);
  EXPECT_DOUBLE_EQ(bar.converged_yaw, bar0.converged_yaw);
  EXPECT_DOUBLE_EQ(bar.converged_likelihood, bar0.converged_likelihood);
  const FaceParticleFilterOptions face = FaceParticleFilterOptions::fromConfig(config);
  const FaceParticleFilterOptions face0;
  EXPECT_EQ(face.particles, face0.particles);
  EXPECT_DOUBLE_EQ(face.alpha_color, face0.alpha_color);
  EXPECT_DOUBLE_EQ(face.found_weight_sum, face0.found_weight_sum);
  EXPECT_DOUBLE_EQ(face.z_max, face0.z_max);
  EXPECT_DOUBLE_EQ(face.skin.hue_deg, face0.skin.hue_deg);
  EXPECT_DOUBLE_EQ(face.skin.hue_sigma_deg, face0.skin.hue_sigma_deg);
  EXPECT_DOUBLE_EQ(face.skin.saturation, face0.skin.saturation);
  EXPECT_DOUBLE_EQ(face.skin.saturation_sigma, face0.skin.saturation_sigma);
  EXPECT_DOUBLE_EQ(face.skin.value, face0.skin.value);
  EXPECT_DOUBLE_EQ(face.skin.value_sigma, face0.skin.value_sigma);
  const GestureOptions g = GestureOptions::fromConfig(config);
  const GestureOptions g0;
  EXPECT_DOUBLE_EQ(g.user_min_x, g0.user_min_x);
  EXPECT_DOUBLE_EQ(g.robot_min_x, g0.robot_min_x);
  EXPECT_DOUBLE_EQ(g.robot_min_lateral, g0.robot_min_lateral);
  EXPECT_DOUBLE_EQ(g.robot_min_z, g0.robot_min_z);
  EXPECT_DOUBLE_EQ(g.min_extension, g0.min_extension);
  EXPECT_EQ(g.confirm_frames, g0.confirm_frames);
  const VisualObstacleOptions v = VisualObstacleOptions::fromConfig(config);
  const VisualObstacleOptions v0;
  EXPECT_DOUBLE_EQ(v.stop_distance, v0.stop_distance);
  EXPECT_DOUBLE_EQ(v.chair_max_x, v0.chair_max_x);
  EXPECT_EQ(v.stride, v0.stride);
}

}  // namespace
}  // namespace attendant::perception
