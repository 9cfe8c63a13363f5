#include "backend/recognition/eval/online_recognition_scorer.h"

#include <gtest/gtest.h>

#include <optional>

namespace attendant::recognition {
namespace {

constexpr double kFrame = 1.0 / 30.0;  // s

struct TruthPerson {
  std::uint32_t person_id;
  const char* name;
  bool is_user;
  std::uint32_t body_id;
  double x = 2.0;  // m ahead of the robot at the origin
};

msg::GroundTruth truthAt(double t, const std::vector<TruthPerson>& people) {
  msg::GroundTruth truth;
  truth.header.stamp = Stamp::fromSeconds(t);
  for (const TruthPerson& p : people) {
    msg::GroundTruthPerson person;
    person.person_id = p.person_id;
    person.name = p.name;
    person.is_user = p.is_user;
    person.skeleton_body_id = p.body_id;
    person.pose = Eigen::Isometry3d(Eigen::Translation3d(p.x, 0.0, 0.0));
    truth.people.push_back(person);
  }
  return truth;
}

msg::PersonModalityScores scoresOf(std::uint32_t body_id, std::optional<double> face,
                                   std::optional<double> body, std::optional<double> dress) {
  msg::PersonModalityScores s;
  s.body_id = body_id;
  s.has_face = face.has_value();
  s.face_distance = face.value_or(0.0);
  s.has_body = body.has_value();
  s.body_similarity = body.value_or(0.0);
  s.has_dress = dress.has_value();
  s.dress_similarity = dress.value_or(0.0);
  return s;
}

msg::PersonFusion fusionOf(std::uint32_t body_id, double score, bool accepted,
                           const char* block = "full") {
  msg::PersonFusion f;
  f.body_id = body_id;
  f.score = score;
  f.accepted = accepted;
  f.rule_block = block;
  return f;
}

void feedFrame(OnlineRecognitionScorer* scorer, double t,
               std::vector<msg::PersonModalityScores> scores,
               std::vector<msg::PersonFusion> fused) {
  msg::ModalityScores s;
  s.header.stamp = Stamp::fromSeconds(t);
  s.people = std::move(scores);
  scorer->onScores(s);
  msg::FusionResult f;
  f.header.stamp = s.header.stamp;
  f.accept_threshold = 0.75;
  f.people = std::move(fused);
  scorer->onFusion(f);
}

void expectCounts(const ModalityTally& t, std::int64_t tp, std::int64_t fp, std::int64_t fn,
                  std::int64_t tn) {
  EXPECT_EQ(t.counts.tp, tp);
  EXPECT_EQ(t.counts.fp, fp);
  EXPECT_EQ(t.counts.fn, fn);
  EXPECT_EQ(t.counts.tn, tn);
}

// Face 0.5 (distance, <=), body 0.5 and dress 0.8 (similarities, >=).
ModalityThresholds thresholds() { return ModalityThresholds{0.5, 0.5, 0.8}; }

const std::vector<TruthPerson> kAliceAndBob = {{1, "alice", true, 1}, {2, "bob", false, 2}};

TEST(OnlineRecognitionScorerTest, CountsEachModalityAndTheFusionAgainstTheTruth) {
  OnlineRecognitionScorer scorer(thresholds());
  scorer.onGroundTruth(truthAt(0.0, kAliceAndBob));
  scorer.onGroundTruth(truthAt(kFrame, kAliceAndBob));
  // Frame 1: alice accepted everywhere; bob: face rejects, body accepts
  // (false accept), dress rejects, fusion rejects.
  feedFrame(&scorer, 0.0, {scoresOf(1, 0.3, 0.8, 0.9), scoresOf(2, 0.7, 0.6, 0.5)},
            {fusionOf(1, 0.9, true), fusionOf(2, 0.3, false)});
  // Frame 2: alice: no face, body rejects, dress accepts, fusion rejects;
  // bob: face accepts at the threshold, no body, dress accepts, no decision.
  feedFrame(&scorer, kFrame,
            {scoresOf(1, std::nullopt, 0.4, 0.85), scoresOf(2, 0.5, std::nullopt, 0.82)},
            {fusionOf(1, 0.6, false), fusionOf(2, 0.0, false, "none")});

  const OnlineRecognitionReport r = scorer.report();
  EXPECT_EQ(r.camera_frames, 2);
  EXPECT_EQ(r.unmatched, 0);
  EXPECT_EQ(r.all.genuine, 2);
  EXPECT_EQ(r.all.impostor, 2);
  EXPECT_DOUBLE_EQ(r.fused_accept_threshold, 0.75);
  expectCounts(r.all.face, 1, 1, 0, 1);
  EXPECT_EQ(r.all.face.missing_genuine, 1);
  EXPECT_EQ(r.all.face.missing_impostor, 0);
  expectCounts(r.all.body, 1, 1, 1, 0);
  EXPECT_EQ(r.all.body.missing_impostor, 1);
  expectCounts(r.all.dress, 2, 1, 0, 1);
  EXPECT_EQ(r.all.dress.missing(), 0);
  expectCounts(r.all.fused, 1, 0, 1, 1);
  EXPECT_EQ(r.all.fused.missing_impostor, 1);
  // Thesis definitions: FAR = FP / (FP + TN), FRR = FN / (FN + TP).
  EXPECT_DOUBLE_EQ(r.all.body.rates().far, 1.0);
  EXPECT_DOUBLE_EQ(r.all.body.rates().frr, 0.5);
  EXPECT_DOUBLE_EQ(r.all.face.rates().far, 0.5);
  EXPECT_DOUBLE_EQ(r.all.fused.rates().accuracy, 2.0 / 3.0);
  // The raw scores are kept for EER: the face's are distances.
  EXPECT_EQ(r.all.face.scores.polarity, ScorePolarity::kLowerIsMatch);
  EXPECT_EQ(r.all.face.scores.genuine, std::vector<double>{0.3});
  EXPECT_EQ(r.all.fused.scores.impostor, std::vector<double>{0.3});
}

TEST(OnlineRecognitionScorerTest, MissingScoresCountApartFromTheMatrix) {
  OnlineRecognitionScorer scorer(thresholds());
  for (int k = 0; k < 4; ++k) scorer.onGroundTruth(truthAt(k * kFrame, kAliceAndBob));
  // Alice: three frames with no face, one accepted; her body is accepted once
  // and rejected once.
  feedFrame(&scorer, 0.0, {scoresOf(1, std::nullopt, 0.9, 0.9)}, {fusionOf(1, 0.8, true)});
  feedFrame(&scorer, kFrame, {scoresOf(1, std::nullopt, 0.1, 0.9)}, {fusionOf(1, 0.8, true)});
  feedFrame(&scorer, 2 * kFrame, {scoresOf(1, std::nullopt, std::nullopt, 0.9)},
            {fusionOf(1, 0.8, true)});
  feedFrame(&scorer, 3 * kFrame, {scoresOf(1, 0.2, std::nullopt, 0.9)}, {fusionOf(1, 0.8, true)});
  const OnlineRecognitionReport r = scorer.report();
  expectCounts(r.all.face, 1, 0, 0, 0);
  EXPECT_EQ(r.all.face.missing_genuine, 3);
  EXPECT_DOUBLE_EQ(r.all.face.rates().frr, 0.0);
  EXPECT_DOUBLE_EQ(r.all.face.frrWithMissing(), 0.75);
  expectCounts(r.all.body, 1, 0, 1, 0);
  EXPECT_EQ(r.all.body.missing_genuine, 2);
  EXPECT_DOUBLE_EQ(r.all.body.frrWithMissing(), 0.75);
  EXPECT_EQ(r.all.fused.missing(), 0);
  EXPECT_DOUBLE_EQ(r.all.fused.frrWithMissing(), 0.0);
}

TEST(OnlineRecognitionScorerTest, AFusionWithoutScoresHasEveryModalityMissing) {
  OnlineRecognitionScorer scorer(thresholds());
  scorer.onGroundTruth(truthAt(0.0, kAliceAndBob));
  msg::FusionResult f;
  f.people = {fusionOf(2, 0.2, false)};
  scorer.onFusion(f);
  const OnlineRecognitionReport r = scorer.report();
  EXPECT_EQ(r.all.impostor, 1);
  EXPECT_EQ(r.all.face.missing_impostor, 1);
  EXPECT_EQ(r.all.body.missing_impostor, 1);
  EXPECT_EQ(r.all.dress.missing_impostor, 1);
  expectCounts(r.all.fused, 0, 0, 0, 1);
}

TEST(OnlineRecognitionScorerTest, BodyIdsNoTruthPersonCarriesAreUnmatched) {
  OnlineRecognitionScorer scorer(thresholds(), Duration::seconds(0.2));
  scorer.onGroundTruth(truthAt(0.0, {{1, "alice", true, 0}, {2, "bob", false, 2}}));
  // Body 1 appears in the frame at 1/30 s; the truth names it one tick later
  // (published before the next frame's skeletons).
  feedFrame(&scorer, kFrame, {scoresOf(1, 0.2, 0.9, 0.9), scoresOf(7, 0.9, 0.1, 0.1)},
            {fusionOf(1, 0.9, true), fusionOf(7, 0.1, false)});
  scorer.onGroundTruth(truthAt(2 * kFrame, kAliceAndBob));
  // Body 2 was bob's at 2/30 s; 0.5 s later, beyond the tolerance, with no
  // truth in between, it is unmatched too.
  feedFrame(&scorer, 2 * kFrame + 0.5, {scoresOf(2, 0.9, 0.1, 0.1)}, {fusionOf(2, 0.1, false)});
  const OnlineRecognitionReport r = scorer.report();
  EXPECT_EQ(r.camera_frames, 2);
  EXPECT_EQ(r.unmatched, 2);  // body 7 (nobody), body 2 (too late)
  EXPECT_EQ(r.all.genuine, 1);
  EXPECT_EQ(r.all.impostor, 0);
  expectCounts(r.all.fused, 1, 0, 0, 0);
}

TEST(OnlineRecognitionScorerTest, AReusedBodyIdGoesToThePersonNearestInTime) {
  OnlineRecognitionScorer scorer(thresholds());
  scorer.onGroundTruth(truthAt(0.0, {{1, "alice", true, 5}, {2, "bob", false, 0}}));
  scorer.onGroundTruth(truthAt(0.3, {{1, "alice", true, 0}, {2, "bob", false, 5}}));
  feedFrame(&scorer, 0.1, {scoresOf(5, 0.2, 0.9, 0.9)}, {fusionOf(5, 0.9, true)});
  feedFrame(&scorer, 0.25, {scoresOf(5, 0.2, 0.9, 0.9)}, {fusionOf(5, 0.9, true)});
  const OnlineRecognitionReport r = scorer.report();
  expectCounts(r.all.fused, 1, 1, 0, 0);
  ASSERT_EQ(r.people.size(), 2u);
  EXPECT_EQ(r.people[0].name, "alice");
  EXPECT_EQ(r.people[0].fused_accepted, 1);
  EXPECT_EQ(r.people[1].name, "bob");
  EXPECT_EQ(r.people[1].fused_accepted, 1);
}

TEST(OnlineRecognitionScorerTest, SplitsByDistanceAndByPerson) {
  OnlineRecognitionScorer scorer(thresholds());
  // Truth out of order is sorted in.
  scorer.onGroundTruth(truthAt(kFrame, {{1, "alice", true, 1, 3.5}, {2, "bob", false, 2, 2.5}}));
  scorer.onGroundTruth(truthAt(0.0, {{1, "alice", true, 1, 1.5}, {2, "bob", false, 2, 2.5}}));
  feedFrame(&scorer, 0.0, {scoresOf(1, 0.2, 0.9, 0.9), scoresOf(2, 0.9, 0.1, 0.1)},
            {fusionOf(1, 0.9, true), fusionOf(2, 0.1, false, "none")});
  feedFrame(&scorer, kFrame, {scoresOf(1, 0.2, 0.9, 0.9)}, {fusionOf(1, 0.7, false)});
  const OnlineRecognitionReport r = scorer.report();
  EXPECT_EQ(r.by_distance[0].genuine, 1);
  expectCounts(r.by_distance[0].fused, 1, 0, 0, 0);
  EXPECT_EQ(r.by_distance[1].impostor, 1);
  EXPECT_EQ(r.by_distance[1].fused.missing_impostor, 1);
  EXPECT_EQ(r.by_distance[2].genuine, 1);
  expectCounts(r.by_distance[2].fused, 0, 0, 1, 0);
  ASSERT_EQ(r.people.size(), 2u);
  EXPECT_EQ(r.people[0].frames, 2);
  EXPECT_EQ(r.people[0].fused_accepted, 1);
  EXPECT_TRUE(r.people[0].is_user);
  EXPECT_EQ(r.people[1].frames, 1);
  EXPECT_EQ(r.people[1].fused_missing, 1);
}

TEST(OnlineRecognitionScorerTest, ThresholdsComeFromTheModalityConfig) {
  Config config;
  ASSERT_TRUE(config.applyAssignment("recognition.dress.accept_similarity=0.9").isOk());
  const ModalityThresholds t = ModalityThresholds::fromConfig(config);
  EXPECT_DOUBLE_EQ(t.face_accept_distance, 0.42);
  EXPECT_DOUBLE_EQ(t.body_accept_similarity, 0.5);
  EXPECT_DOUBLE_EQ(t.dress_accept_similarity, 0.9);
}

}  // namespace
}  // namespace attendant::recognition
