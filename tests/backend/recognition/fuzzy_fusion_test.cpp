// Fuzzy fusion against hand-computed Mamdani inference. Membership
// functions of resources/fusion/user_fusion.fll:
//   face_distance:  LOW trap(0, 0, .42, .48)  MEDIUM tri(.42, .48, .62)  HIGH trap(.48, .62, 1, 1)
//   body, dress:    LOW trap(0, 0, .25, .45)  MEDIUM tri(.25, .45, .65)  HIGH trap(.45, .65, 1, 1)
//   user_score:     triangles VL(-.25,0,.25) L(0,.25,.5) M(.25,.5,.75) H(.5,.75,1) VH(.75,1,1.25)
// AND = min, implication = min (clipping), aggregation = max, centroid on [0, 1].
#include "backend/recognition/fusion/fuzzy_fusion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "backend/recognition/fusion/fll_locator.h"
#include "tests/support/test_paths.h"

namespace attendant::recognition {
namespace {

std::string fllPath() { return testing::sourceDir() + "/resources/fusion/user_fusion.fll"; }

std::unique_ptr<FuzzyFusion> loadFusion() {
  FuzzyFusionOptions o;
  o.rule_file = fllPath();
  Result<std::unique_ptr<FuzzyFusion>> f = FuzzyFusion::load(o);
  EXPECT_TRUE(f.isOk()) << f.status().message();
  return f.isOk() ? std::move(f).value() : nullptr;
}

std::map<std::string, double> firedMap(const FusionResult& r) {
  std::map<std::string, double> m;
  for (const FiredRule& f : r.fired) m[f.rule] = f.activation;
  return m;
}

std::string rule(const std::string& face, const std::string& body, const std::string& dress,
                 const std::string& out) {
  return "if face_distance is " + face + " and body_similarity is " + body +
         " and dress_similarity is " + dress + " then user_score is " + out;
}

TEST(FuzzyFusionTest, TheRuleBaseIsExactlyTables2_5To2_7) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // tables[dress][face][body], levels H, M, L as printed in the thesis.
  const char* const tables[3][3][3] = {
      {{"VH", "H", "H"}, {"H", "M", "M"}, {"H", "M", "L"}},   // 2-5, dress H
      {{"H", "M", "M"}, {"M", "M", "M"}, {"M", "M", "L"}},    // 2-6, dress M
      {{"H", "M", "L"}, {"M", "M", "L"}, {"L", "L", "VL"}}};  // 2-7, dress L
  const char* const similarity[3] = {"HIGH", "MEDIUM", "LOW"};
  // A good face match (table level H) is a LOW face distance.
  const char* const face_distance[3] = {"LOW", "MEDIUM", "HIGH"};
  const std::map<std::string, std::string> output = {
      {"VH", "VERY_HIGH"}, {"H", "HIGH"}, {"M", "MEDIUM"}, {"L", "LOW"}, {"VL", "VERY_LOW"}};
  std::set<std::string> expected;
  for (int d = 0; d < 3; ++d) {
    for (int f = 0; f < 3; ++f) {
      for (int b = 0; b < 3; ++b) {
        expected.insert(
            rule(face_distance[f], similarity[b], similarity[d], output.at(tables[d][f][b])));
      }
    }
  }
  const std::vector<std::string> texts = fusion->ruleTexts();
  EXPECT_EQ(texts.size(), 27u);
  EXPECT_EQ(std::set<std::string>(texts.begin(), texts.end()), expected);
}

TEST(FuzzyFusionTest, ThesisWorkedExampleGivesPoint917) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // Figure 2-17: face 0.412, body 0.991, dress 0.675 -> 0.917.
  // face LOW = 1 (0.412 <= .42), MEDIUM 0; body HIGH = 1; dress HIGH = 1
  // (0.675 >= .65), MEDIUM 0. Only "all good -> VERY_HIGH" fires, at 1;
  // the centroid of VH on [.75, 1] is .75 + (2/3) .25 = 0.9167.
  Result<FusionResult> r = fusion->fuse({0.412, 0.991, 0.675});
  ASSERT_TRUE(r.isOk()) << r.status().message();
  ASSERT_EQ(r->fired.size(), 1u);
  EXPECT_EQ(r->fired[0].rule, rule("LOW", "HIGH", "HIGH", "VERY_HIGH"));
  EXPECT_DOUBLE_EQ(r->fired[0].activation, 1.0);
  EXPECT_NEAR(r->score, 0.91667, 2e-3);
  EXPECT_TRUE(r->accepted);
  EXPECT_EQ(r->rule_block, "full");
}

TEST(FuzzyFusionTest, EightRulesAtHalfStrength) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // face 0.45: LOW (.48-.45)/.06 = .5, MEDIUM (.45-.42)/.06 = .5
  // body 0.55: MEDIUM (.65-.55)/.20 = .5, HIGH (.55-.45)/.20 = .5
  // dress 0.35: LOW (.45-.35)/.20 = .5, MEDIUM (.35-.25)/.20 = .5
  // 2 x 2 x 2 rules, each min = .5. Consequents: face LOW & body HIGH -> HIGH
  // (tables 2-6 and 2-7), the other six -> MEDIUM. max(M, H) clipped at .5
  // is flat at .5 from .375 to .875 with ramps .25-.375 and .875-1:
  // symmetric about .625, the centroid.
  Result<FusionResult> r = fusion->fuse({0.45, 0.55, 0.35});
  ASSERT_TRUE(r.isOk());
  const std::map<std::string, double> fired = firedMap(r.value());
  ASSERT_EQ(fired.size(), 8u);
  for (const auto& [text, a] : fired) EXPECT_NEAR(a, 0.5, 1e-12) << text;
  EXPECT_EQ(fired.count(rule("LOW", "HIGH", "MEDIUM", "HIGH")), 1u);
  EXPECT_EQ(fired.count(rule("LOW", "HIGH", "LOW", "HIGH")), 1u);
  EXPECT_EQ(fired.count(rule("MEDIUM", "MEDIUM", "LOW", "MEDIUM")), 1u);
  EXPECT_NEAR(r->score, 0.625, 2e-3);
  EXPECT_FALSE(r->accepted);
}

TEST(FuzzyFusionTest, UnequalActivations) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // face 0.55: MEDIUM (.62-.55)/.14 = .5, HIGH (.55-.48)/.14 = .5
  // body 0.70: HIGH 1 (MEDIUM 0 above .65)
  // dress 0.30: LOW (.45-.30)/.20 = .75, MEDIUM (.30-.25)/.20 = .25
  //   M,H,L -> min(.5, 1, .75) = .5  MEDIUM  (2-7: face M, body H)
  //   M,H,M -> .25                   MEDIUM  (2-6)
  //   H,H,L -> .5                    LOW     (2-7: face L, body H)
  //   H,H,M -> .25                   MEDIUM  (2-6)
  // max(L, M) clipped at .5: ramp 0-.125, flat .125-.625, ramp .625-.75.
  // Areas .03125 (centroid .0833), .25 (.375), .03125 (.6667):
  // (.0026 + .09375 + .02083) / .3125 = .375.
  Result<FusionResult> r = fusion->fuse({0.55, 0.70, 0.30});
  ASSERT_TRUE(r.isOk());
  const std::map<std::string, double> fired = firedMap(r.value());
  ASSERT_EQ(fired.size(), 4u);
  EXPECT_NEAR(fired.at(rule("MEDIUM", "HIGH", "LOW", "MEDIUM")), 0.5, 1e-12);
  EXPECT_NEAR(fired.at(rule("MEDIUM", "HIGH", "MEDIUM", "MEDIUM")), 0.25, 1e-12);
  EXPECT_NEAR(fired.at(rule("HIGH", "HIGH", "LOW", "LOW")), 0.5, 1e-12);
  EXPECT_NEAR(fired.at(rule("HIGH", "HIGH", "MEDIUM", "MEDIUM")), 0.25, 1e-12);
  EXPECT_NEAR(r->score, 0.375, 2e-3);
}

TEST(FuzzyFusionTest, HighAloneIsAccepted) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // face .70 (HIGH 1: a poor match), body and dress .90 (HIGH 1): only
  // "face L, body H, dress H -> HIGH" (table 2-5) fires. HIGH's centroid is
  // its peak, the threshold .75, give or take rounding in the centroid sum;
  // the thesis accepts it (one modality may fail).
  Result<FusionResult> r = fusion->fuse({0.70, 0.90, 0.90});
  ASSERT_TRUE(r.isOk());
  ASSERT_EQ(r->fired.size(), 1u);
  EXPECT_EQ(r->fired[0].rule, rule("HIGH", "HIGH", "HIGH", "HIGH"));
  EXPECT_NEAR(r->score, 0.75, 1e-9);
  EXPECT_TRUE(r->accepted);
}

TEST(FuzzyFusionTest, MissingFaceIsMarginalised) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // Face unknown, body .8 and dress .8 both HIGH = 1. Dropping the face
  // proposition, the rules (face L/M/H, body H, dress H) give VERY_HIGH,
  // HIGH, HIGH: two distinct rules at 1. max(H, VH): H rising .5-.75,
  // H falling to .5 at .875, VH rising to 1 at 1. Areas .125, .09375,
  // .09375; moments .08333, .07552, .08854 -> .24740 / .3125 = .7917.
  Result<FusionResult> r = fusion->fuse({std::nullopt, 0.8, 0.8});
  ASSERT_TRUE(r.isOk());
  EXPECT_EQ(r->rule_block, "without_face");
  const std::map<std::string, double> fired = firedMap(r.value());
  ASSERT_EQ(fired.size(), 2u);
  EXPECT_DOUBLE_EQ(fired.at("if body_similarity is HIGH and dress_similarity is HIGH then "
                            "user_score is VERY_HIGH"),
                   1.0);
  EXPECT_DOUBLE_EQ(fired.at("if body_similarity is HIGH and dress_similarity is HIGH then "
                            "user_score is HIGH"),
                   1.0);
  EXPECT_NEAR(r->score, 0.7917, 2e-3);
  EXPECT_TRUE(r->accepted);
  EXPECT_FALSE(r->inputs.face_distance.has_value());
  // Body HIGH but dress only MEDIUM: HIGH, MEDIUM, MEDIUM -> rejected.
  r = fusion->fuse({std::nullopt, 0.8, 0.45});
  ASSERT_TRUE(r.isOk());
  EXPECT_FALSE(r->accepted);
  // 9 (body, dress) antecedents with 1-3 distinct outcomes over the face levels.
  EXPECT_EQ(fusion->ruleTexts("without_face").size(), 19u);
}

TEST(FuzzyFusionTest, FaceAloneCannotAccept) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  // Face distance .9 (HIGH = 1), nothing else: the table row "face L"
  // holds H, M, L, VL; their union is a saw from 0 to .75 then a ramp to 1.
  // Six trapezoids of area .09375 (centroids .0556, .1944, .3056, .4444,
  // .5556, .6944) and a triangle .125 (.8333): .31510 / .6875 = .4583.
  Result<FusionResult> r = fusion->fuse({0.9, std::nullopt, std::nullopt});
  ASSERT_TRUE(r.isOk());
  EXPECT_EQ(r->rule_block, "face_only");
  EXPECT_EQ(r->fired.size(), 4u);
  EXPECT_NEAR(r->score, 0.4583, 2e-3);
  // The mirror image for the best face: L, M, H, VH -> 1 - .4583.
  r = fusion->fuse({0.1, std::nullopt, std::nullopt});
  ASSERT_TRUE(r.isOk());
  EXPECT_NEAR(r->score, 0.5417, 2e-3);
  EXPECT_FALSE(r->accepted);
}

TEST(FuzzyFusionTest, InputsAreCheckedAndClamped) {
  std::unique_ptr<FuzzyFusion> fusion = loadFusion();
  ASSERT_NE(fusion, nullptr);
  EXPECT_EQ(fusion->fuse({}).status().code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(fusion->fuse({std::nan(""), std::nullopt, std::nullopt}).isOk());
  Result<FusionResult> r = fusion->fuse({-0.3, 1.7, 1.0});
  ASSERT_TRUE(r.isOk());
  EXPECT_DOUBLE_EQ(*r->inputs.face_distance, 0.0);
  EXPECT_DOUBLE_EQ(*r->inputs.body_similarity, 1.0);
  EXPECT_TRUE(r->accepted);
  EXPECT_TRUE(fusion->ruleTexts("no_such_block").empty());
}

TEST(FuzzyFusionTest, BadRuleBasesAreRejectedWithTheirSource) {
  Result<std::unique_ptr<FuzzyFusion>> r = FuzzyFusion::fromText("Engine: x\n", "x.fll", 0.75);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("x.fll"), std::string::npos);
  const std::string or_rule =
      "Engine: e\nInputVariable: face_distance\n  range: 0 1\n  term: LOW Triangle 0 0 1\n"
      "InputVariable: body_similarity\n  range: 0 1\n  term: LOW Triangle 0 0 1\n"
      "InputVariable: dress_similarity\n  range: 0 1\n  term: LOW Triangle 0 0 1\n"
      "OutputVariable: user_score\n  range: 0 1\n  aggregation: Maximum\n"
      "  defuzzifier: Centroid 100\n  term: LOW Triangle 0 0 1\n"
      "RuleBlock: full\n  conjunction: Minimum\n  disjunction: Maximum\n"
      "  implication: Minimum\n  activation: General\n"
      "  rule: if face_distance is LOW or body_similarity is LOW then user_score is LOW\n";
  r = FuzzyFusion::fromText(or_rule, "or.fll", 0.75);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("'and'"), std::string::npos) << r.status().message();
  std::string renamed = or_rule;
  renamed.replace(renamed.find("RuleBlock: full"), 15, "RuleBlock: main");
  r = FuzzyFusion::fromText(renamed, "renamed.fll", 0.75);
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("'full'"), std::string::npos);
}

TEST(FllLocatorTest, OverridesWinAndMustExist) {
  EXPECT_EQ(findFusionRuleFile(fllPath()).value(), fllPath());
  EXPECT_EQ(findFusionRuleFile("/nope.fll").status().code(), StatusCode::kNotFound);
  ASSERT_EQ(setenv("ATTENDANT_FUSION_FLL", "/nope/env.fll", 1), 0);
  Result<std::string> r = findFusionRuleFile("");
  ASSERT_FALSE(r.isOk());
  EXPECT_NE(r.status().message().find("ATTENDANT_FUSION_FLL"), std::string::npos);
  ASSERT_EQ(setenv("ATTENDANT_FUSION_FLL", fllPath().c_str(), 1), 0);
  EXPECT_EQ(findFusionRuleFile("").value(), fllPath());
  unsetenv("ATTENDANT_FUSION_FLL");
  // Without overrides the compiled-in source tree copy is found.
  r = findFusionRuleFile("");
  ASSERT_TRUE(r.isOk()) << r.status().message();
  EXPECT_NE(r.value().find("fusion/user_fusion.fll"), std::string::npos);
}

}  // namespace
}  // namespace attendant::recognition

namespace attendant::recognition {
namespace {

// The console plots the terms as fuzzylite evaluates them: the face sets of
// the FLL file (LOW trapezoid 0-0.42-0.48, MEDIUM triangle 0.42-0.48-0.62).
TEST(FuzzyFusionTest, MembershipCurvesSampleTheFllTerms) {
  const auto fusion = loadFusion();
  ASSERT_TRUE(fusion);
  const std::vector<MembershipCurve> face = fusion->membershipCurves(kFaceInput, 101);
  ASSERT_EQ(face.size(), 3u);
  EXPECT_EQ(face[0].term, "LOW");
  EXPECT_EQ(face[1].term, "MEDIUM");
  ASSERT_EQ(face[0].points.size(), 101u);
  EXPECT_DOUBLE_EQ(face[0].points.front().first, 0.0);
  EXPECT_DOUBLE_EQ(face[0].points.back().first, 1.0);
  EXPECT_DOUBLE_EQ(face[0].points[40].second, 1.0);   // x 0.40: fully LOW
  EXPECT_NEAR(face[0].points[45].second, 0.5, 1e-9);  // x 0.45: halfway down
  EXPECT_NEAR(face[1].points[45].second, 0.5, 1e-9);  // and halfway up MEDIUM
  EXPECT_DOUBLE_EQ(face[2].points[100].second, 1.0);  // x 1: HIGH
  EXPECT_EQ(fusion->membershipCurves(kUserScoreOutput, 11).size(), 5u);
  EXPECT_TRUE(fusion->membershipCurves("no_such_variable").empty());
}

}  // namespace
}  // namespace attendant::recognition
