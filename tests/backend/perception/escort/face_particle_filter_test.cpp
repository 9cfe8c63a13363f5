#include "backend/perception/escort/face_particle_filter.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "tests/backend/perception/escort/escort_sim_scene.h"

namespace attendant::perception {
namespace {

using testing::EscortSimScene;

// The reference histogram from an enrollment frame: the square around the
// projected head of the user looking back.
HsvHistogram enroll(EscortSimScene& scene) {
  const Pose2D chair = EscortSimScene::nominalChair();
  testing::EscortFrame frame = scene.render({chair.x + 0.05, 0.03, 0.0}, testing::seated(true));
  const RgbdGeometry geometry = scene.geometry();
  Eigen::Vector2f px;
  EXPECT_TRUE(geometry.project(frame.head.cast<float>(), &px));
  const float depth = geometry.toOptical(frame.head.cast<float>()).z();
  const int half = static_cast<int>(0.05 * 525.0 / depth);
  return FaceParticleFilter::histogramOf(
      frame.images.rgb, cv::Rect(static_cast<int>(px.x()) - half, static_cast<int>(px.y()) - half,
                                 2 * half + 1, 2 * half + 1));
}

// Without a reference the filter uses the skin colour model of its options.
FaceEstimate runFilter(EscortSimScene& scene, const FaceParticleFilterOptions& options,
                       const Pose2D& chair, bool look_back,
                       const std::optional<HsvHistogram>& reference, int frames,
                       Eigen::Vector3d* head) {
  FaceParticleFilter filter(options, Rng(17));
  if (reference) filter.setReference(*reference);
  const RgbdGeometry geometry = scene.geometry();
  FaceEstimate e;
  for (int i = 0; i < frames; ++i) {
    testing::EscortFrame frame = scene.render(chair, testing::seated(look_back));
    e = filter.update(frame.images, geometry);
    *head = frame.head;
  }
  return e;
}

TEST(FaceParticleFilterTest, BhattacharyyaDistanceIsZeroForEqualAndOneForDisjoint) {
  std::array<float, kFaceHistogramBins> a{}, b{};
  a[0] = 1.0f;
  b[5] = 1.0f;
  EXPECT_NEAR(FaceParticleFilter::bhattacharyya(a, a), 0.0, 1e-6);
  EXPECT_NEAR(FaceParticleFilter::bhattacharyya(a, b), 1.0, 1e-6);
}

// The looking-back user is found and the back of their head is not, for
// one skin tone.
void expectFoundOnlyLookingBack(EscortSimScene& scene, const FaceParticleFilterOptions& options,
                                const std::optional<HsvHistogram>& reference) {
  const Pose2D nominal = EscortSimScene::nominalChair();
  for (const Pose2D& chair : {nominal, Pose2D{nominal.x - 0.05, -0.06, 0.08}}) {
    Eigen::Vector3d head;
    const FaceEstimate back = runFilter(scene, options, chair, true, reference, 10, &head);
    std::printf("  look back: weight sum %.2f at (%.2f %.2f %.2f), head (%.2f %.2f %.2f)\n",
                back.weight_sum, back.position.x(), back.position.y(), back.position.z(), head.x(),
                head.y(), head.z());
    EXPECT_TRUE(back.found) << "weight sum " << back.weight_sum;
    EXPECT_LT((back.position.cast<double>() - head).norm(), 0.15);
    const FaceEstimate forward = runFilter(scene, options, chair, false, reference, 10, &head);
    std::printf("  facing forward: weight sum %.2f (threshold %.2f)\n", forward.weight_sum,
                options.found_weight_sum);
    EXPECT_FALSE(forward.found) << "weight sum " << forward.weight_sum;
  }
}

// The run-time reference: the skin colour model of the config (the paper's
// knowledge-based face colour), for users of light to dark skin.
class SkinModelTest : public ::testing::TestWithParam<sim::RgbColor> {};

TEST_P(SkinModelTest, FindsTheFaceOfAUserLookingBackButNotTheBackOfTheHead) {
  EscortSimScene scene(31);
  if (!scene.hasFaces()) GTEST_SKIP() << "ORL faces not found under ../shared/data";
  const sim::RgbColor skin = GetParam();
  scene.setUserSkin(skin);
  std::printf("skin tone %d %d %d\n", skin[0], skin[1], skin[2]);
  expectFoundOnlyLookingBack(scene, FaceParticleFilterOptions::fromConfig(Config()), std::nullopt);
}

// Light (the simulator's default; a very light one) to dark skin tones.
INSTANTIATE_TEST_SUITE_P(SkinTones, SkinModelTest,
                         ::testing::Values(sim::kDefaultSkinColor, sim::RgbColor{255, 224, 189},
                                           sim::RgbColor{198, 134, 66}, sim::RgbColor{141, 85, 36},
                                           sim::RgbColor{92, 58, 40}));

// An enrollment's own face histogram matches far more closely than the
// population model, so the same filter runs with a sharper colour
// likelihood and a higher threshold.
TEST(FaceParticleFilterTest, AnEnrolledReferenceAlsoFindsTheFace) {
  EscortSimScene scene(31);
  if (!scene.hasFaces()) GTEST_SKIP() << "ORL faces not found under ../shared/data";
  FaceParticleFilterOptions options;
  options.alpha_color = 8.0;
  options.found_weight_sum = 30.0;
  expectFoundOnlyLookingBack(scene, options, enroll(scene));
}

TEST(FaceParticleFilterTest, ParticlesStayInsideTheBox) {
  EscortSimScene scene(32);
  FaceParticleFilterOptions options;
  FaceParticleFilter filter(options, Rng(2));
  const RgbdGeometry geometry = scene.geometry();
  testing::EscortFrame frame = scene.render(EscortSimScene::nominalChair(), testing::seated(true));
  for (int i = 0; i < 5; ++i) filter.update(frame.images, geometry);
  for (const Eigen::Vector3f& p : filter.particles()) {
    EXPECT_GE(p.x(), options.x_min);
    EXPECT_LE(p.x(), options.x_max);
    EXPECT_GE(p.z(), options.z_min);
    EXPECT_LE(p.z(), options.z_max);
  }
}

}  // namespace
}  // namespace attendant::perception
