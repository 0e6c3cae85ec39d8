// TPP's variants (tpp_variants.h): the scales, the scaled step, and what standardisation buys: a ranking that does
// not depend on the units a feature happens to be measured in, where the paper's TPP does.
#include <gtest/gtest.h>

#include <random>

#include "coactive_learner/candidate_set.h"
#include "coactive_learner/tpp.h"
#include "coactive_learner/tpp_variants.h"

namespace coactive {
namespace {

/// A synthetic candidate set: `n` candidates, every feature uniform in [0, 1) from `seed`, feature 5 constant.
FeatureMatrix randomFeatures(int n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  FeatureMatrix f(n, kFeatureDim);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kFeatureDim; ++j) f(i, j) = unit(rng);
  }
  f.col(5).setConstant(0.25);
  return f;
}

CandidateSet setOf(const FeatureMatrix& f) {
  Result<CandidateSet> set = CandidateSet::fromFeatures(Scene(), {}, f, 0);
  EXPECT_TRUE(set.ok()) << set.status().toString();
  return set.value();
}

TEST(FeatureScales, StandardDeviationPerFeatureAndZeroForConstantOnes) {
  FeatureMatrix a = FeatureMatrix::Zero(2, kFeatureDim);
  FeatureMatrix b = FeatureMatrix::Zero(2, kFeatureDim);
  a(0, 0) = 1.0;  // feature 0 over the pooled rows: 1, 3, 0, 0 -> mean 1, sd sqrt(1.5)
  a(1, 0) = 3.0;
  a.col(1).setConstant(7.0);  // constant over the pool: scale 0
  b.col(1).setConstant(7.0);
  a.col(2).setConstant(1.0);  // constant within each set but not in the pool
  b.col(2).setConstant(2.0);
  const Eigen::VectorXd scales = featureScales({&a, &b});
  EXPECT_NEAR(scales[0], std::sqrt(1.5), 1e-12);
  EXPECT_EQ(scales[1], 0.0);
  EXPECT_NEAR(scales[2], 0.5, 1e-12);
  EXPECT_EQ(featureScales({&a})[2], 0.0);
  EXPECT_EQ(inverseScales(scales)[1], 0.0);
  EXPECT_NEAR(inverseScales(scales)[2], 2.0, 1e-12);
  EXPECT_TRUE(featureScales({}).isZero());
}

TEST(FeatureScales, InvalidScalesAreRefusedWithAReason) {
  EXPECT_EQ(validateFeatureScales(Eigen::VectorXd::Ones(3)).code, StatusCode::kDimensionMismatch);
  Eigen::VectorXd s = Eigen::VectorXd::Ones(kFeatureDim);
  s[4] = std::nan("");
  EXPECT_EQ(validateFeatureScales(s).code, StatusCode::kNonFinite);
  s[4] = -1.0;
  EXPECT_NE(validateFeatureScales(s).message.find(">= 0"), std::string::npos);
  EXPECT_NE(validateFeatureScales(Eigen::VectorXd::Zero(kFeatureDim)).message.find("all 0"), std::string::npos);
  EXPECT_TRUE(validateFeatureScales(Eigen::VectorXd::Ones(kFeatureDim)).ok());
  EXPECT_THROW(ScaledTppRanker(Eigen::VectorXd::Zero(kFeatureDim)), std::invalid_argument);
}

TEST(ScaledTpp, StepsByTheDifferenceOverTheSquaredScale) {
  const CandidateSet set = setOf(randomFeatures(10, 3));
  Eigen::VectorXd scales = Eigen::VectorXd::Constant(kFeatureDim, 2.0);
  scales[7] = 0.0;  // never learned
  ScaledTppRanker ranker(scales);
  const Preference p = Preference::between(set, 2, 6);
  ASSERT_TRUE(ranker.update(set, p).ok());
  Eigen::VectorXd expected = (set.featureVector(6) - set.featureVector(2)) / 4.0;
  expected[7] = 0.0;
  EXPECT_TRUE(ranker.weights().isApprox(expected, 1e-14));
  // With unit scales it is the paper's TPP exactly.
  ScaledTppRanker unit(Eigen::VectorXd::Ones(kFeatureDim));
  TppRanker tpp;
  ASSERT_TRUE(unit.update(set, p).ok());
  ASSERT_TRUE(tpp.update(set, p).ok());
  EXPECT_EQ(unit.weights(), tpp.weights());
  // A bad preference changes nothing.
  Preference bad = p;
  bad.better.resize(3);
  EXPECT_FALSE(ranker.update(set, bad).ok());
  EXPECT_TRUE(ranker.weights().isApprox(expected, 1e-14));
}

TEST(StandardisedTpp, RankingDoesNotDependOnTheUnitsOfAFeature) {
  // The same preferences on the same candidates, once with feature 0 in units 1000 times larger. The standardised
  // ranker ranks identically; the paper's TPP is dominated by the rescaled feature and ranks differently.
  const FeatureMatrix f = randomFeatures(30, 11);
  FeatureMatrix rescaled = f;
  rescaled.col(0) *= 1000.0;
  const CandidateSet a = setOf(f), b = setOf(rescaled);
  StandardisedTppRanker sa, sb;
  TppRanker ta, tb;
  for (const auto& [shown, better] : std::vector<std::pair<int, int>>{{0, 4}, {9, 17}, {3, 22}}) {
    ASSERT_TRUE(sa.update(a, Preference::between(a, shown, better)).ok());
    ASSERT_TRUE(sb.update(b, Preference::between(b, shown, better)).ok());
    ASSERT_TRUE(ta.update(a, Preference::between(a, shown, better)).ok());
    ASSERT_TRUE(tb.update(b, Preference::between(b, shown, better)).ok());
  }
  EXPECT_EQ(rank(sa, a).order, rank(sb, b).order);
  EXPECT_NE(rank(ta, a).order, rank(tb, b).order);
  // The constant feature 5 learns nothing; the breakdown sums to the score.
  EXPECT_EQ(sa.weights()[5], 0.0);
  Eigen::VectorXd scores;
  sa.score(a, &scores);
  ScoreBreakdown parts;
  ASSERT_TRUE(sa.breakdown(a, &parts));
  EXPECT_TRUE(parts.rowwise().sum().isApprox(scores, 1e-12));
  sa.reset();
  EXPECT_TRUE(sa.weights().isZero());
}

}  // namespace
}  // namespace coactive
