// nDCG@k and regret against hand-computed cases, including the degenerate all-zero-gain case and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "coactive_learner/metrics.h"

namespace coactive {
namespace {

TEST(Ndcg, Gain) {
  EXPECT_EQ(gain(0), 0.0);
  EXPECT_EQ(gain(1), 1.0);
  EXPECT_EQ(gain(5), 31.0);
}

TEST(Ndcg, HandComputedThreeCandidates) {
  const std::vector<double> labels = {3, 1, 2};
  const std::vector<std::uint32_t> order = {1, 0, 2};
  // DCG@3 = 1/log2(2) + 7/log2(3) + 3/log2(4); ideal order (0, 2, 1): 7/1 + 3/log2(3) + 1/2.
  const double dcg = 1.0 + 7.0 / std::log2(3.0) + 1.5;
  const double ideal = 7.0 + 3.0 / std::log2(3.0) + 0.5;
  EXPECT_NEAR(dcgAtK(order, labels, 3), dcg, 1e-12);
  EXPECT_NEAR(idealDcgAtK(labels, 3), ideal, 1e-12);
  EXPECT_NEAR(ndcgAtK(order, labels, 3), dcg / ideal, 1e-12);
  EXPECT_NEAR(ndcgAtK(order, labels, 3), 0.736364, 1e-6);
  EXPECT_NEAR(ndcgAtK(order, labels, 1), 1.0 / 7.0, 1e-12);
  EXPECT_NEAR(ndcgAtK({0, 2, 1}, labels, 3), 1.0, 1e-12);
}

TEST(Ndcg, LikertLabelsAtOneAndThree) {
  const std::vector<double> labels = {2, 5, 4, 1, 5};
  // Top 1 is candidate 2 (label 4): 15 / 31.
  EXPECT_NEAR(ndcgAtK({2, 1, 4, 0, 3}, labels, 1), 15.0 / 31.0, 1e-12);
  // Top 3 (2, 1, 4): 15 + 31/log2(3) + 31/2 against the ideal 31 + 31/log2(3) + 15/2.
  EXPECT_NEAR(ndcgAtK({2, 1, 4, 0, 3}, labels, 3),
              (15.0 + 31.0 / std::log2(3.0) + 15.5) / (31.0 + 31.0 / std::log2(3.0) + 7.5), 1e-12);
  // Equal labels may come in either order.
  EXPECT_NEAR(ndcgAtK({4, 1, 2}, labels, 3), 1.0, 1e-12);
}

TEST(Ndcg, DepthBeyondTheSetIsTruncated) {
  const std::vector<double> labels = {1, 2};
  EXPECT_NEAR(ndcgAtK({1, 0}, labels, 10), 1.0, 1e-12);
  EXPECT_NEAR(ndcgAtK({0, 1}, labels, 10), (1.0 + 3.0 / std::log2(3.0)) / (3.0 + 1.0 / std::log2(3.0)), 1e-12);
}

TEST(Ndcg, AllZeroGainsCountAsIdeal) {
  EXPECT_EQ(ndcgAtK({2, 0, 1}, {0, 0, 0}, 3), 1.0);
  EXPECT_EQ(ndcgAtK({}, {}, 1), 1.0) << "an empty set has nothing to rank";
}

TEST(Ndcg, RejectsBadInput) {
  const std::vector<double> labels = {1, 2, 3};
  EXPECT_THROW(ndcgAtK({0, 1, 2}, labels, 0), std::invalid_argument);
  EXPECT_THROW(ndcgAtK({0}, labels, 2), std::invalid_argument);
  EXPECT_THROW(ndcgAtK({0, 0, 1}, labels, 3), std::invalid_argument);
  EXPECT_THROW(ndcgAtK({0, 7, 1}, labels, 3), std::invalid_argument);
  EXPECT_THROW(ndcgAtK({0, 1, 2}, {1, -1, 2}, 3), std::invalid_argument);
  EXPECT_NO_THROW(ndcgAtK({2}, labels, 1)) << "only the top k must be given";
}

TEST(Regret, PerRoundAndAverageCurve) {
  const std::vector<double> scores = {1.0, 3.0, 2.0};
  EXPECT_EQ(regret(scores, 2), 1.0);
  EXPECT_EQ(regret(scores, 1), 0.0);
  EXPECT_THROW(regret(scores, 3), std::invalid_argument);
  EXPECT_THROW(regret({}, 0), std::invalid_argument);
  const std::vector<double> curve = averageRegretCurve({2.0, 0.0, 1.0, 1.0});
  ASSERT_EQ(curve.size(), 4u);
  EXPECT_EQ(curve[0], 2.0);
  EXPECT_EQ(curve[1], 1.0);
  EXPECT_EQ(curve[2], 1.0);
  EXPECT_EQ(curve[3], 1.0);
  EXPECT_TRUE(averageRegretCurve({}).empty());
}

}  // namespace
}  // namespace coactive
