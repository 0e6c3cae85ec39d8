// Ranker interface and TPP: the update equals phi(better) - phi(shown), seeded tie-breaking, score breakdown,
// bad preferences, and a seeded learning run where re-rank clicks from a hidden preference raise nDCG@1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coactive_learner/candidate_set.h"
#include "coactive_learner/metrics.h"
#include "coactive_learner/tpp.h"
#include "synthetic.h"

namespace coactive {
namespace {

CandidateSet groceryCandidates(synthetic::Held held, int variant, int count, std::uint64_t seed) {
  const Scene scene = synthetic::groceryScene(held, variant);
  FeatureExtractor extractor;
  Result<CandidateSet> set = CandidateSet::build(scene, synthetic::candidates(scene, count, seed), extractor, seed);
  EXPECT_TRUE(set.ok()) << set.status().toString();
  return set.value();
}

TEST(Tpp, StartsAtZeroAndStepsByTheFeatureDifference) {
  const CandidateSet set = groceryCandidates(synthetic::Held::kCupOfWater, 0, 12, 5);
  TppRanker tpp;
  EXPECT_TRUE(tpp.weights().isZero());
  EXPECT_EQ(tpp.weights().size(), kFeatureDim);
  const Preference first = Preference::between(set, 3, 7);
  ASSERT_TRUE(tpp.update(set, first).ok());
  const Eigen::VectorXd expected = set.featureVector(7) - set.featureVector(3);
  EXPECT_EQ(tpp.weights(), expected) << "w = 0 + phi(better) - phi(shown), exactly";
  EXPECT_GT(expected.head(kObjectObjectDim).cwiseAbs().sum(), 0.0) << "w_O moves";
  EXPECT_GT(expected.tail(kEnvironmentDim).cwiseAbs().sum(), 0.0) << "w_E moves";
  const Preference second = Preference::between(set, 0, 11);
  ASSERT_TRUE(tpp.update(set, second).ok());
  EXPECT_TRUE(tpp.weights().isApprox(expected + set.featureVector(11) - set.featureVector(0), 1e-15));
  // After the update the better trajectory scores higher relative to the shown one than before (w = 0).
  Eigen::VectorXd scores;
  TppRanker single;
  ASSERT_TRUE(single.update(set, first).ok());
  single.score(set, &scores);
  EXPECT_GT(scores[7], scores[3]);
  tpp.reset();
  EXPECT_TRUE(tpp.weights().isZero());
}

TEST(Tpp, SingleGroupAblationLearnsOnlyThatGroup) {
  const CandidateSet set = groceryCandidates(synthetic::Held::kKnife, 0, 8, 2);
  TppRanker robot_only(FeatureGroupMask::only(FeatureGroup::kRobot));
  ASSERT_TRUE(robot_only.update(set, Preference::between(set, 1, 6)).ok());
  const Eigen::VectorXd delta = set.featureVector(6) - set.featureVector(1);
  EXPECT_TRUE(robot_only.weights().segment(kRobotOffset, kRobotDim).isApprox(delta.segment(kRobotOffset, kRobotDim)));
  EXPECT_TRUE(robot_only.weights().head(kRobotOffset).isZero());
  EXPECT_TRUE(robot_only.weights().tail(kFeatureDim - kRobotOffset - kRobotDim).isZero());
}

TEST(Tpp, BadPreferencesLeaveTheWeightsUnchanged) {
  const CandidateSet set = groceryCandidates(synthetic::Held::kCupOfWater, 0, 6, 9);
  TppRanker tpp;
  ASSERT_TRUE(tpp.update(set, Preference::between(set, 0, 1)).ok());
  const Eigen::VectorXd before = tpp.weights();
  Preference short_vector = Preference::between(set, 0, 2);
  short_vector.better.conservativeResize(270);
  EXPECT_EQ(tpp.update(set, short_vector).code, StatusCode::kDimensionMismatch);
  Preference nan = Preference::between(set, 0, 2);
  nan.shown[200] = std::nan("");
  const Status status = tpp.update(set, nan);
  EXPECT_EQ(status.code, StatusCode::kNonFinite);
  EXPECT_NE(status.message.find("shown"), std::string::npos) << status.message;
  Preference bad_index = Preference::between(set, 0, 2);
  bad_index.better_index = 6;
  EXPECT_EQ(tpp.update(set, bad_index).code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(tpp.weights(), before);
  EXPECT_EQ(tpp.setWeights(Eigen::VectorXd::Ones(196)).code, StatusCode::kDimensionMismatch);
  EXPECT_EQ(tpp.weights(), before);
}

TEST(Ranking, TiesFollowTheSeededPermutation) {
  const CandidateSet set = groceryCandidates(synthetic::Held::kMetalBox, 0, 20, 4);
  TppRanker untrained;
  const Ranking a = rank(untrained, set);
  const Ranking b = rank(untrained, set);
  EXPECT_EQ(a.order, b.order) << "ranking twice gives the same order";
  for (std::size_t r = 0; r < a.order.size(); ++r) EXPECT_EQ(set.tieRank()[a.order[r]], r);
  EXPECT_EQ(seededTieRank(20, 4), set.tieRank());
  EXPECT_NE(seededTieRank(20, 5), set.tieRank()) << "another seed, another order";
  // Copies of the set (and of the trajectories) do not change the order: it never depends on addresses.
  const CandidateSet copy = set;
  EXPECT_EQ(rank(untrained, copy).order, a.order);
}

TEST(Ranking, OrderByScoreHandlesTiesAndNan) {
  const Eigen::VectorXd scores = (Eigen::VectorXd(5) << 1.0, 3.0, 3.0, std::nan(""), 2.0).finished();
  std::vector<std::uint32_t> order;
  orderByScore(scores, {0, 4, 1, 2, 3}, &order);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{2, 1, 4, 0, 3}));
  orderByScore(scores, {0, 1, 4, 2, 3}, &order);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 2, 4, 0, 3}));
}

TEST(Ranking, BreakdownSumsToTheScore) {
  const CandidateSet set = groceryCandidates(synthetic::Held::kCupOfWater, 1, 10, 8);
  TppRanker tpp;
  ASSERT_TRUE(tpp.update(set, Preference::between(set, 2, 5)).ok());
  ASSERT_TRUE(tpp.update(set, Preference::between(set, 9, 1)).ok());
  ScoreBreakdown breakdown;
  ASSERT_TRUE(tpp.breakdown(set, &breakdown));
  Eigen::VectorXd scores;
  tpp.score(set, &scores);
  ASSERT_EQ(breakdown.rows(), 10);
  EXPECT_TRUE(breakdown.rowwise().sum().isApprox(scores, 1e-12));
  const FeatureRange o = featureRange(FeatureGroup::kObjectObject);
  EXPECT_NEAR(breakdown(4, 0),
              set.featureVector(4).segment(o.offset, o.size).dot(tpp.weights().segment(o.offset, o.size)), 1e-12);
}

TEST(CandidateSetTest, RejectsWrongFeatureShapes) {
  const Scene scene = synthetic::groceryScene(synthetic::Held::kCupOfWater);
  EXPECT_EQ(CandidateSet::fromFeatures(scene, {}, FeatureMatrix::Zero(3, 270), 1).status().code,
            StatusCode::kDimensionMismatch);
  FeatureMatrix nan = FeatureMatrix::Zero(2, kFeatureDim);
  nan(1, 5) = std::nan("");
  EXPECT_EQ(CandidateSet::fromFeatures(scene, {}, nan, 1).status().code, StatusCode::kNonFinite);
  EXPECT_EQ(
      CandidateSet::fromFeatures(scene, synthetic::candidates(scene, 3, 1), FeatureMatrix::Zero(2, kFeatureDim), 1)
          .status()
          .code,
      StatusCode::kDimensionMismatch);
  Trajectory empty;
  FeatureExtractor extractor;
  const Result<CandidateSet> bad =
      CandidateSet::build(scene, {synthetic::candidates(scene, 1, 1)[0], empty}, extractor, 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message.find("trajectories[1]"), std::string::npos) << bad.status().message;
}

// Re-rank feedback "click one to replace the top": the first trajectory in the predicted order that the hidden
// preference scores above the top one. Averaged over 6 tasks x 3 seeds.
TEST(TppLearning, ReRankClicksRaiseNdcgAtOne) {
  const int kFeedbacks = 10;
  double start_sum = 0.0, end_sum = 0.0;
  int runs = 0;
  for (synthetic::Held held : {synthetic::Held::kCupOfWater, synthetic::Held::kKnife, synthetic::Held::kMetalBox}) {
    for (int variant = 0; variant < 2; ++variant) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const CandidateSet set = groceryCandidates(held, variant, 40, 100 * seed + variant);
        std::vector<double> hidden;
        for (const Trajectory& t : set.trajectories()) hidden.push_back(synthetic::hiddenScore(set.scene(), t));
        const std::vector<double> labels = synthetic::likertByQuintile(hidden);
        TppRanker tpp;
        for (int round = 0; round <= kFeedbacks; ++round) {
          const Ranking ranking = rank(tpp, set);
          if (round == 0) start_sum += ndcgAtK(ranking.order, labels, 1);
          if (round == kFeedbacks) {
            end_sum += ndcgAtK(ranking.order, labels, 1);
            break;
          }
          const std::uint32_t top = ranking.order[0];
          auto better = std::find_if(ranking.order.begin(), ranking.order.end(),
                                     [&](std::uint32_t i) { return hidden[i] > hidden[top]; });
          if (better == ranking.order.end()) continue;  // the top is the user's best: nothing to correct
          ASSERT_TRUE(tpp.update(set, Preference::between(set, top, *better)).ok());
        }
        ++runs;
      }
    }
  }
  const double start = start_sum / runs;
  const double end = end_sum / runs;
  RecordProperty("ndcg1_start", std::to_string(start));
  RecordProperty("ndcg1_after_10", std::to_string(end));
  EXPECT_GT(end, start + 0.2) << "start " << start << ", after " << kFeedbacks << " feedbacks " << end;
}

}  // namespace
}  // namespace coactive
