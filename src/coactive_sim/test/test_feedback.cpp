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

FeedbackSettings jnd(double noise) {
  FeedbackSettings s;
  s.judgement_noise = noise;
  return protocolSettings(UserProtocol::kJnd, s);
}

TEST(JndUsers, ProtocolSettingsChangeOnlyTheJudgement) {
  FeedbackSettings base;
  base.judgement_noise = 0.07;
  base.max_scan = 12;
  const FeedbackSettings paper = protocolSettings(UserProtocol::kPaper, base);
  EXPECT_EQ(paper.min_improvement, 0.0);
  EXPECT_FALSE(paper.confirm_before_click);
  EXPECT_FALSE(paper.satisfied_needs_no_better);
  const FeedbackSettings people = protocolSettings(UserProtocol::kJnd, base);
  EXPECT_EQ(people.min_improvement, kJustNoticeableDifference);
  EXPECT_TRUE(people.confirm_before_click);
  EXPECT_TRUE(people.satisfied_needs_no_better);
  EXPECT_EQ(people.judgement_noise, 0.07);
  EXPECT_EQ(people.max_scan, 12);
  EXPECT_EQ(protocolFromName("jnd"), UserProtocol::kJnd);
  EXPECT_EQ(protocolFromName("paper"), UserProtocol::kPaper);
  EXPECT_FALSE(protocolFromName("people").has_value());
}

TEST(JndUsers, AbstainWhenNothingIsBetterByTheJnd) {
  // Exact judgement: 1 beats the top by 0.05 only (below the JND), so the jnd user abstains where the paper's
  // user clicks it; once 2 beats the top by 0.3 the jnd user clicks 2.
  const std::vector<double> scores = {-0.60, -0.55, -0.90};
  const std::vector<int> order = {0, 1, 2};
  std::mt19937 rng(3);
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneToReplaceTop, exact()).respond(scores, order, rng).better, 1);
  const FeedbackResponse none =
      RerankSimulator(RerankStrategy::kClickOneToReplaceTop, jnd(0.0)).respond(scores, order, rng);
  EXPECT_EQ(none.outcome, Outcome::kNoBetter);
  const std::vector<double> clear = {-0.60, -0.55, -0.30};
  const FeedbackResponse clicked =
      RerankSimulator(RerankStrategy::kClickOneToReplaceTop, jnd(0.0)).respond(clear, order, rng);
  EXPECT_EQ(clicked.outcome, Outcome::kBetter);
  EXPECT_EQ(clicked.better, 2);
  for (RerankStrategy strategy : {RerankStrategy::kClickOneFromFive, RerankStrategy::kApproximateArgmax}) {
    EXPECT_EQ(RerankSimulator(strategy, jnd(0.0)).respond(scores, order, rng).outcome, Outcome::kNoBetter);
    EXPECT_EQ(RerankSimulator(strategy, jnd(0.0)).respond(clear, order, rng).better, 2);
  }
}

TEST(JndUsers, SatisfiedOnlyWhenNothingShownLooksBetter) {
  // The top (-0.05) is acceptable to the user (satisfied_score -0.10), but 1 is clearly better.
  const std::vector<double> scores = {-0.05, 0.0, -0.9};
  const std::vector<int> order = {0, 2, 1};
  FeedbackSettings paper = exact();
  paper.stop_when_satisfied = true;
  FeedbackSettings people = jnd(0.0);
  people.stop_when_satisfied = true;
  std::mt19937 rng(4);
  // The paper's user stops at an acceptable top; 1 beats it by 0.05 < JND, so the jnd user is satisfied too.
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneToReplaceTop, paper).respond(scores, order, rng).outcome,
            Outcome::kSatisfied);
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneToReplaceTop, people).respond(scores, order, rng).outcome,
            Outcome::kSatisfied);
  // A clearly better trajectory (by 0.2) below an acceptable top: the jnd user clicks it instead.
  const std::vector<double> clearer = {-0.08, 0.12, -0.9};
  const FeedbackResponse r =
      RerankSimulator(RerankStrategy::kClickOneToReplaceTop, people).respond(clearer, order, rng);
  EXPECT_EQ(r.outcome, Outcome::kBetter);
  EXPECT_EQ(r.better, 1);
  // An unacceptable top with nothing better: no feedback, not satisfied.
  const std::vector<double> poor = {-0.5, -0.45, -0.9};
  EXPECT_EQ(RerankSimulator(RerankStrategy::kClickOneToReplaceTop, people).respond(poor, order, rng).outcome,
            Outcome::kNoBetter);
}

TEST(JndUsers, RarelyClickWorseThanTheTopWhereThePaperUsersOftenDo) {
  // Near-ties under judgement noise 0.05: every candidate is within 0.05 of the top's true s*, half of them below.
  // The paper's users click the first that looks better by any margin; the jnd users need the margin twice.
  std::mt19937 world(17);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  const RerankSimulator paper(RerankStrategy::kClickOneToReplaceTop, [] {
    FeedbackSettings s;
    s.judgement_noise = 0.05;
    return s;
  }());
  const RerankSimulator people(RerankStrategy::kClickOneToReplaceTop, jnd(0.05));
  InformativenessMeter paper_meter, people_meter;
  std::mt19937 rng_paper(1), rng_people(1);
  for (int round = 0; round < 2000; ++round) {
    std::vector<double> scores(20);
    scores[0] = -0.5;
    for (std::size_t i = 1; i < scores.size(); ++i) scores[i] = -0.5 + offset(world);
    std::vector<int> order(scores.size());
    std::iota(order.begin(), order.end(), 0);
    const double best = *std::max_element(scores.begin(), scores.end());
    const FeedbackResponse a = paper.respond(scores, order, rng_paper);
    const FeedbackResponse b = people.respond(scores, order, rng_people);
    const bool clicked_a = a.outcome == Outcome::kBetter, clicked_b = b.outcome == Outcome::kBetter;
    paper_meter.add(scores[0], clicked_a ? scores[a.better] : scores[0], best, clicked_a);
    people_meter.add(scores[0], clicked_b ? scores[b.better] : scores[0], best, clicked_b);
  }
  const Informativeness p = paper_meter.summary(), j = people_meter.summary();
  EXPECT_GT(p.feedbacks, 1500);            // the paper's users click in almost every round
  EXPECT_GT(p.worse_feedback_share, 0.3);  // and often on a worse trajectory
  EXPECT_LT(j.feedbacks, p.feedbacks / 4);
  EXPECT_LT(j.worse_feedback_share, p.worse_feedback_share);
}

TEST(Informativeness, HandComputedAlphaAndSlack) {
  InformativenessMeter m;
  m.add(0.0, 0.5, 1.0, true);     // gap 1.0, gain 0.5
  m.add(-1.0, -0.8, -0.6, true);  // gap 0.4, gain 0.2
  Informativeness s = m.summary();
  EXPECT_EQ(s.rounds, 2);
  EXPECT_NEAR(s.alpha, 0.7 / 1.4, 1e-12);
  EXPECT_NEAR(s.mean_slack, 0.0, 1e-12);
  EXPECT_NEAR(s.min_ratio, 0.5, 1e-12);

  m.add(-0.5, -0.7, 0.5, true);  // gap 1.0, gain -0.2: feedback worse than the top
  m.add(0.0, 0.0, 0.0, false);   // top already best, no feedback: gap 0, gain 0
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
  // Of the three feedbacks given, one was worse than the top.
  EXPECT_EQ(s.feedbacks, 3);
  EXPECT_NEAR(s.worse_feedback_share, 1.0 / 3.0, 1e-12);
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
      const bool clicked = r.outcome == Outcome::kBetter;
      meter.add(scores[r.shown], clicked ? scores[r.better] : scores[r.shown], best, clicked);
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
