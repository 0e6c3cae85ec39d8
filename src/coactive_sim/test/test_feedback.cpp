// Re-rank feedback simulators (what each strategy clicks, noise, satisfaction) and the alpha / slack estimator.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "coactive_sim/feedback.h"

namespace coactive {
namespace sim {
namespace {

FeedbackSettings exact() {
  FeedbackSettings s;
  s.judgement_noise = 0.0;
  return s;
}

using Outcome = FeedbackResponse::Outcome;

// Candidates 0..7 with known scores; the learner's order puts a poor one on top.
const std::vector<double> kScores = {-0.9, -0.5, -0.2, -0.05, -0.7, -0.3, -0.6, -0.8};
const std::vector<int> kOrder = {6, 4, 1, 7, 5, 2, 0, 3};

TEST(Rerank, ClickOneToReplaceTopClicksTheFirstBetterInPredictedOrder) {
  std::mt19937 rng(1);
  const RerankSimulator sim(RerankStrategy::kClickOneToReplaceTop, exact());
  const FeedbackResponse r = sim.respond(kScores, kOrder, rng);
  EXPECT_EQ(r.outcome, Outcome::kBetter);
  EXPECT_EQ(r.shown, 6);
  EXPECT_EQ(r.better, 1);  // 4 (-0.7) is worse than the top (-0.6); 1 (-0.5) is the first better one
  EXPECT_EQ(r.inspected, 3);
  // With a scan limit of one the user gives up before finding it.
  FeedbackSettings limited = exact();
  limited.max_scan = 1;
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneToReplaceTop, limited).respond(kScores, kOrder, rng).outcome,
            Outcome::kNoBetter);
}

TEST(Rerank, ClickOneFromFiveClicksTheBestOfTheTopFive) {
  std::mt19937 rng(1);
  const FeedbackResponse r = RerankSimulator(RerankStrategy::kClickOneFromFive, exact()).respond(kScores, kOrder, rng);
  EXPECT_EQ(r.outcome, Outcome::kBetter);
  EXPECT_EQ(r.better, 5);  // top five: 6, 4, 1, 7, 5 -> best is 5 (-0.3), not 3 (-0.05), which is not shown
  EXPECT_EQ(r.inspected, 5);
}

TEST(Rerank, IdealArgmaxClicksTheTrueBestWhateverTheNoiseAndOrder) {
  // alpha = 1: the candidate with the highest true s* (3, -0.05), even with judgement noise; nothing when the top is
  // already the best.
  FeedbackSettings noisy;
  noisy.judgement_noise = 0.5;
  const RerankSimulator sim(RerankStrategy::kIdealArgmax, noisy);
  std::mt19937 rng(5);
  for (int round = 0; round < 50; ++round) {
    const FeedbackResponse r = sim.respond(kScores, kOrder, rng);
    ASSERT_EQ(r.outcome, Outcome::kBetter);
    ASSERT_EQ(r.better, 3);
  }
  const std::vector<int> best_first = {3, 6, 4, 1, 7, 5, 2, 0};
  EXPECT_NE(RerankSimulator(RerankStrategy::kIdealArgmax, exact()).respond(kScores, best_first, rng).outcome,
            Outcome::kBetter);
  EXPECT_EQ(strategyFromName("ideal_argmax"), RerankStrategy::kIdealArgmax);
}

TEST(Rerank, ApproximateArgmaxClicksTheBestOfFiveRandomOthers) {
  std::mt19937 rng(3);
  const RerankSimulator sim(RerankStrategy::kApproximateArgmax, exact());
  std::vector<int> clicked(kScores.size(), 0);
  for (int round = 0; round < 500; ++round) {
    const FeedbackResponse r = sim.respond(kScores, kOrder, rng);
    ASSERT_EQ(r.inspected, 6);
    ASSERT_EQ(r.outcome, Outcome::kBetter);  // 5 of the 7 others always include one better than -0.6
    ASSERT_NE(r.better, 6);
    ASSERT_GT(kScores[r.better], kScores[6]);
    ++clicked[r.better];
  }
  // The best (3) is drawn in 5/7 of the rounds; when it is drawn it wins.
  EXPECT_NEAR(clicked[3] / 500.0, 5.0 / 7.0, 0.06);
  EXPECT_GT(clicked[2], 0);  // sometimes only the second best is among the five
}

TEST(Rerank, NoBetterWhenTheTopIsBestAndSatisfiedWhenGoodEnough) {
  std::mt19937 rng(1);
  const std::vector<int> best_first = {3, 2, 5, 1, 6, 4, 7, 0};
  for (RerankStrategy s :
       {RerankStrategy::kClickOneToReplaceTop, RerankStrategy::kClickOneFromFive, RerankStrategy::kApproximateArgmax}) {
    EXPECT_EQ(RerankSimulator(s, exact()).respond(kScores, best_first, rng).outcome, Outcome::kNoBetter)
        << strategyName(s);
  }
  FeedbackSettings picky = exact();
  picky.stop_when_satisfied = true;
  picky.satisfied_score = -0.1;
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneFromFive, picky).respond(kScores, best_first, rng).outcome,
            Outcome::kSatisfied);
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneFromFive, picky).respond(kScores, kOrder, rng).outcome,
            Outcome::kBetter);
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneFromFive, picky).respond(kScores, {}, rng).outcome,
            Outcome::kNoBetter);
}

TEST(Rerank, NoisyUsersMostlyClickTrulyBetterTrajectoriesAndAreReproducible) {
  std::mt19937 world(11);
  std::uniform_real_distribution<double> score(-1.5, 0.0);
  FeedbackSettings noisy;
  noisy.judgement_noise = 0.05;
  for (RerankStrategy strategy :
       {RerankStrategy::kClickOneToReplaceTop, RerankStrategy::kClickOneFromFive, RerankStrategy::kApproximateArgmax}) {
    const RerankSimulator sim(strategy, noisy);
    int better = 0;
    int truly_better = 0;
    for (int round = 0; round < 2000; ++round) {
      std::vector<double> scores(40);
      for (double& s : scores) s = score(world);
      std::vector<int> order(scores.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), world);
      std::mt19937 a(round), b(round);
      const FeedbackResponse r = sim.respond(scores, order, a);
      const FeedbackResponse again = sim.respond(scores, order, b);
      ASSERT_EQ(r.better, again.better);
      ASSERT_EQ(r.outcome, again.outcome);
      if (r.outcome != Outcome::kBetter) continue;
      ++better;
      if (scores[r.better] > scores[r.shown]) ++truly_better;
    }
    ASSERT_GT(better, 1000) << strategyName(strategy);
    EXPECT_GT(static_cast<double>(truly_better) / better, 0.9) << strategyName(strategy);
  }
}

TEST(Rerank, SettingsAndNamesAreChecked) {
  FeedbackSettings s;
  EXPECT_TRUE(s.validate().ok());
  s.judgement_noise = -1.0;
  EXPECT_NE(s.validate().message.find("judgement_noise"), std::string::npos);
  s = FeedbackSettings{};
  s.shown = 1;
  EXPECT_NE(s.validate().message.find("shown"), std::string::npos);
  for (RerankStrategy r :
       {RerankStrategy::kClickOneToReplaceTop, RerankStrategy::kClickOneFromFive, RerankStrategy::kApproximateArgmax}) {
    EXPECT_EQ(strategyFromName(strategyName(r)), r);
  }
  EXPECT_FALSE(strategyFromName("click_all").has_value());
}

TEST(Informativeness, HandComputedAlphaAndSlack) {
  InformativenessMeter m;
  m.add(0.0, 0.5, 1.0);     // gap 1.0, gain 0.5
  m.add(-1.0, -0.8, -0.6);  // gap 0.4, gain 0.2
  Informativeness s = m.summary();
  EXPECT_EQ(s.rounds, 2);
  EXPECT_NEAR(s.alpha, 0.7 / 1.4, 1e-12);
  EXPECT_NEAR(s.mean_slack, 0.0, 1e-12);
  EXPECT_NEAR(s.min_ratio, 0.5, 1e-12);

  m.add(-0.5, -0.7, 0.5);  // gap 1.0, gain -0.2: feedback worse than the top
  m.add(0.0, 0.0, 0.0);    // top already best, no feedback: gap 0, gain 0
  s = m.summary();
  EXPECT_EQ(s.rounds, 4);
  EXPECT_EQ(s.informative_rounds, 3);
  const double alpha = (0.5 + 0.2 - 0.2) / (1.0 + 0.4 + 1.0);
  EXPECT_NEAR(s.alpha, alpha, 1e-12);
  // Slacks: max(0, alpha - 0.5), max(0, 0.4 alpha - 0.2), alpha + 0.2, 0.
  const double slack = std::max(0.0, alpha - 0.5) + std::max(0.0, 0.4 * alpha - 0.2) + (alpha + 0.2);
  EXPECT_NEAR(s.mean_slack, slack / 4.0, 1e-12);
  EXPECT_NEAR(s.max_slack, alpha + 0.2, 1e-12);
  EXPECT_NEAR(s.min_ratio, -0.2, 1e-12);
  EXPECT_NEAR(s.worse_share, 0.25, 1e-12);
}

TEST(Informativeness, StrategiesOnRandomRankingsAreInformative) {
  std::mt19937 world(5);
  std::uniform_real_distribution<double> score(-1.5, 0.0);
  FeedbackSettings settings;
  settings.judgement_noise = 0.05;
  std::vector<double> alpha;
  for (RerankStrategy strategy :
       {RerankStrategy::kClickOneToReplaceTop, RerankStrategy::kClickOneFromFive, RerankStrategy::kApproximateArgmax}) {
    const RerankSimulator sim(strategy, settings);
    InformativenessMeter meter;
    std::mt19937 rng(9);
    for (int round = 0; round < 1000; ++round) {
      std::vector<double> scores(50);
      for (double& s : scores) s = score(world);
      std::vector<int> order(scores.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), world);
      const FeedbackResponse r = sim.respond(scores, order, rng);
      const double best = *std::max_element(scores.begin(), scores.end());
      meter.add(scores[r.shown], r.outcome == Outcome::kBetter ? scores[r.better] : scores[r.shown], best);
    }
    const Informativeness s = meter.summary();
    EXPECT_GT(s.alpha, 0.1) << strategyName(strategy);
    EXPECT_LE(s.alpha, 1.0) << strategyName(strategy);
    alpha.push_back(s.alpha);
  }
  // The first better one in a random order improves less, on average, than the best of five.
  EXPECT_LT(alpha[0], alpha[1]);
}

}  // namespace
}  // namespace sim
}  // namespace coactive
