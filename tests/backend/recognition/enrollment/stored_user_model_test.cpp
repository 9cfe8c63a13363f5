#include "backend/recognition/enrollment/stored_user_model.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "backend/recognition/body/model_codec.h"
#include "tests/backend/recognition/body_test_skeleton.h"
#include "tests/support/test_paths.h"

namespace attendant::recognition {
namespace {

// Small synthetic people, so training takes milliseconds and needs no data:
// a face is a person's random pattern plus per-image noise; a body is the
// standing test skeleton at the person's scale with per-frame jitter.
cv::Mat syntheticFace(int person, int image) {
  cv::RNG base(1000 + person);
  cv::Mat face(40, 32, CV_8UC1);
  base.fill(face, cv::RNG::UNIFORM, 40, 215);
  cv::GaussianBlur(face, face, {5, 5}, 1.5);
  cv::Mat noise(40, 32, CV_8UC1);
  cv::RNG(77 * person + image).fill(noise, cv::RNG::UNIFORM, 0, 30);
  return face + noise;
}

std::vector<msg::Skeleton> syntheticTake(double scale, int frames, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<msg::Skeleton> out;
  for (int k = 0; k < frames; ++k) {
    msg::Skeleton s = test_data::standingSkeleton(scale);
    for (auto& joint : s.joints) {
      joint += Eigen::Vector3d(rng.normal(0, 0.004), rng.normal(0, 0.004), rng.normal(0, 0.004));
    }
    out.push_back(s);
  }
  return out;
}

BackgroundSet syntheticBackground() {
  BackgroundSet set;
  for (int person = 1; person <= 4; ++person) {
    for (int image = 1; image <= 10; ++image) {
      set.faces.faces.push_back(syntheticFace(person, image));
      set.faces.labels.push_back(person);
      set.faces.image_numbers.push_back(image);
    }
  }
  const double scales[] = {0.88, 0.94, 1.06, 1.12};
  for (int subject = 2; subject <= 5; ++subject) {
    for (int take = 1; take <= 2; ++take) {
      set.bodies.takes.push_back(
          {subject, take, syntheticTake(scales[subject - 2], 45, 10 * subject + take)});
    }
  }
  return set;
}

EnrollmentSamples syntheticUser(const std::string& name, int person, double scale) {
  EnrollmentSamples s;
  s.name = name;
  s.consent = true;
  for (int image = 1; image <= 16; ++image) s.faces.push_back(syntheticFace(person, image));
  s.skeletons = syntheticTake(scale, 60, 500 + person);
  for (int j = 0; j < msg::kJointCount; j += 2) s.dress.valid.set(j);
  for (int i = 0; i < kDressFeatureCount; ++i) s.dress.features[i] = 0.05f + 0.002f * (i % 17);
  return s;
}

struct Fixture {
  int background_loads = 0;
  UserModelTraining training;

  Fixture() {
    training.face_background = "1-4";
    training.body_background = "2-5";
    training.background = [this]() -> Result<BackgroundSet> {
      ++background_loads;
      return syntheticBackground();
    };
  }
};

// Every score the model gives on a fixed set of queries, for exact comparison.
std::vector<double> allScores(const UserModel& model) {
  std::vector<double> out;
  for (int person : {0, 1, 3}) {
    for (int image = 17; image <= 19; ++image) {
      auto face = model.scoreFace(syntheticFace(person, image));
      EXPECT_TRUE(face.has_value());
      if (!face) continue;
      out.insert(out.end(), {face->distance, face->other_distance, face->normalised,
                             static_cast<double>(face->nearest_label)});
    }
  }
  for (double scale : {0.9, 1.0, 1.1}) {
    const auto frames = syntheticTake(scale, 15, 900);
    std::vector<const msg::Skeleton*> window;
    for (const auto& f : frames) window.push_back(&f);
    auto body = model.scoreBody(window);
    EXPECT_TRUE(body.has_value());
    if (!body) continue;
    out.push_back(body->similarity);
    out.push_back(body->full_body ? 1.0 : 0.0);
  }
  DressSignature dress;
  for (int j = 0; j < 6; ++j) dress.valid.set(j);
  for (int i = 0; i < kDressFeatureCount; ++i) dress.features[i] = 0.03f * (i % 5);
  out.push_back(model.scoreDress(dress).value_or(-1.0));
  return out;
}

class StoredUserModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = testing::scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "/users.db";
    auto store = EnrollmentStore::open(path_);
    ASSERT_TRUE(store.isOk()) << store.status().toString();
    store_ = std::move(store.value());
    ASSERT_TRUE(store_->addUser(syntheticUser("alice", 0, 1.0)).isOk());
    ASSERT_TRUE(store_->addUser(syntheticUser("bob", 5, 0.97)).isOk());
  }

  Result<StoredUserModel> load(const std::string& name, bool force = false) {
    Rng rng(7);
    return loadUserModel(*store_, name, fixture_.training, rng, force);
  }

  std::string path_;
  std::unique_ptr<EnrollmentStore> store_;
  Fixture fixture_;
};

TEST_F(StoredUserModelTest, StoredModelScoresIdenticallyWithoutRetraining) {
  auto first = load("alice");
  ASSERT_TRUE(first.isOk()) << first.status().toString();
  EXPECT_TRUE(first.value().retrained);
  EXPECT_TRUE(first.value().saved);
  EXPECT_FALSE(first.value().warning);
  EXPECT_EQ(first.value().reason, "no stored model");
  EXPECT_TRUE(first.value().model->hasFace());
  EXPECT_EQ(fixture_.background_loads, 1);
  const std::vector<double> trained = allScores(*first.value().model);

  // A fresh handle on the file: what was stored is what is read.
  store_.reset();
  auto reopened = EnrollmentStore::open(path_);
  ASSERT_TRUE(reopened.isOk());
  store_ = std::move(reopened.value());
  auto second = load("alice");
  ASSERT_TRUE(second.isOk()) << second.status().toString();
  EXPECT_FALSE(second.value().retrained);
  EXPECT_TRUE(second.value().reason.empty());
  EXPECT_EQ(fixture_.background_loads, 1);  // no training, no background
  const std::vector<double> loaded = allScores(*second.value().model);
  ASSERT_EQ(loaded.size(), trained.size());
  for (std::size_t i = 0; i < trained.size(); ++i) EXPECT_EQ(loaded[i], trained[i]) << i;
  // Both body-size models came back: the full-body one scores this window.
  const auto frames = syntheticTake(1.0, 15, 901);
  std::vector<const msg::Skeleton*> window;
  for (const auto& f : frames) window.push_back(&f);
  ASSERT_TRUE(second.value().model->scoreBody(window).has_value());
  EXPECT_TRUE(second.value().model->scoreBody(window)->full_body);

  const EnrollmentReport& a = first.value().report;
  const EnrollmentReport& b = second.value().report;
  EXPECT_EQ(b.name, "alice");
  EXPECT_EQ(b.face_samples, a.face_samples);
  EXPECT_EQ(b.skeleton_samples, a.skeleton_samples);
  EXPECT_EQ(b.face.genuine, a.face.genuine);
  EXPECT_EQ(b.face.far, a.face.far);
  EXPECT_EQ(b.body.impostor, a.body.impostor);
  EXPECT_EQ(b.body.frr, a.body.frr);
  EXPECT_EQ(b.train_ms, a.train_ms);
}

TEST_F(StoredUserModelTest, ABodyScoreNeedsEnoughUsableFrames) {
  auto loaded = load("alice");
  ASSERT_TRUE(loaded.isOk()) << loaded.status().toString();
  const UserModel& model = *loaded.value().model;
  // A turn: the left wrist is hidden (inferred) in 7 of the 15 frames, which
  // both body-size methods then skip.
  auto frames = syntheticTake(1.0, 15, 902);
  for (int k = 0; k < 7; ++k) {
    frames[k].states[static_cast<int>(msg::Joint::kWristLeft)] = msg::JointState::kInferred;
  }
  std::vector<const msg::Skeleton*> window;
  for (const auto& f : frames) window.push_back(&f);
  EXPECT_TRUE(model.scoreBody(window).has_value());
  EXPECT_TRUE(model.scoreBody(window, 8).has_value());
  EXPECT_FALSE(model.scoreBody(window, 9).has_value());
}

TEST_F(StoredUserModelTest, ChangedParametersOrSamplesRetrain) {
  ASSERT_TRUE(load("alice").isOk());
  fixture_.training.options.upper_body.svm.c = 2.0;
  auto changed = load("alice");
  ASSERT_TRUE(changed.isOk());
  EXPECT_TRUE(changed.value().retrained);
  EXPECT_FALSE(changed.value().warning);
  EXPECT_NE(changed.value().reason.find("changed"), std::string::npos);
  EXPECT_FALSE(load("alice").value().retrained);  // the retrained model was stored

  // Alice's model under Bob's name: the samples fingerprint differs.
  auto alice = store_->loadModels("alice");
  ASSERT_TRUE(alice.isOk());
  ASSERT_EQ(alice.value().size(), 1u);
  ASSERT_TRUE(store_->putModel("bob", alice.value().front()).isOk());
  auto bob = load("bob");
  ASSERT_TRUE(bob.isOk());
  EXPECT_TRUE(bob.value().retrained);
  EXPECT_NE(bob.value().reason.find("samples"), std::string::npos);

  EXPECT_TRUE(load("alice", true).value().retrained);  // forced
  EXPECT_EQ(load("carol").status().code(), StatusCode::kNotFound);
}

TEST_F(StoredUserModelTest, CorruptOrStaleBlobsAreRetrainedNeverUsed) {
  ASSERT_TRUE(load("alice").isOk());
  const ModelRecord good = store_->loadModels("alice").value().front();
  std::string flipped = good.blob;
  flipped[flipped.size() / 2] ^= 0x20;
  const std::vector<std::pair<std::string, ModelRecord>> cases = {
      {"flipped byte", {good.kind, good.version, good.params, flipped}},
      {"truncated", {good.kind, good.version, good.params, good.blob.substr(0, 100)}},
      {"empty", {good.kind, good.version, good.params, ""}},
      {"garbage", {good.kind, good.version, good.params, std::string(5000, 'x')}},
  };
  for (const auto& [what, record] : cases) {
    ASSERT_TRUE(store_->putModel("alice", record).isOk());
    auto loaded = load("alice");
    ASSERT_TRUE(loaded.isOk()) << what;
    EXPECT_TRUE(loaded.value().retrained) << what;
    EXPECT_TRUE(loaded.value().warning) << what;
    EXPECT_NE(loaded.value().reason.find("corrupt"), std::string::npos)
        << what << ": " << loaded.value().reason;
    EXPECT_FALSE(load("alice").value().retrained) << what << ": the good model is back";
  }
  ModelRecord newer = good;
  newer.version = kUserModelFormatVersion + 1;
  ASSERT_TRUE(store_->putModel("alice", newer).isOk());
  auto stale = load("alice");
  ASSERT_TRUE(stale.isOk());
  EXPECT_TRUE(stale.value().retrained);
  EXPECT_FALSE(stale.value().warning);
  EXPECT_NE(stale.value().reason.find("format version"), std::string::npos);
}

// Damage that keeps the checksum valid (rewritten after the change) reaches
// the decoders themselves: they must refuse or decode, never crash, and a
// decoded model must score without crashing.
TEST_F(StoredUserModelTest, DecodersSurviveDamagedPayloads) {
  ASSERT_TRUE(load("alice").isOk());
  const std::string blob = store_->loadModels("alice").value().front().blob;
  const EnrollmentSamples samples = store_->loadUser("alice").value();
  constexpr std::size_t kHeader = 24;
  const auto withPayload = [&](std::string payload) {
    ModelWriter header;
    ModelReader original(blob);
    std::uint32_t magic = 0;
    std::uint32_t version = 0;
    original.u32(&magic);
    original.u32(&version);
    header.u32(magic);
    header.u32(version);
    header.u64(payload.size());
    header.u64(fnv1a64(payload));
    return header.release() + payload;
  };
  const std::string payload = blob.substr(kHeader);
  int refused = 0;
  int decoded = 0;
  const std::size_t step = std::max<std::size_t>(1, payload.size() / 50);
  for (std::size_t at = 0; at < payload.size(); at += step) {
    std::string damaged = payload;
    damaged[at] = static_cast<char>(damaged[at] ^ 0xff);
    auto model =
        UserModel::deserialize(withPayload(damaged), samples, fixture_.training.options, nullptr);
    if (!model.isOk()) {
      ++refused;
      continue;
    }
    ++decoded;
    allScores(*model.value());
  }
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, payload.size() / 3, payload.size() - 1}) {
    EXPECT_FALSE(UserModel::deserialize(withPayload(payload.substr(0, cut)), samples,
                                        fixture_.training.options, nullptr)
                     .isOk())
        << cut;
  }
  EXPECT_GT(refused, 0);
  EXPECT_GE(refused + decoded, 50);
}

}  // namespace
}  // namespace attendant::recognition
