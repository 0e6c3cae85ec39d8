// Baselines behind the Ranker interface: Geometric order, Manual rules, MMP-online (dlib structural SVM) and
// Oracle-SVM (dlib SVM-rank), on synthetic candidate sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "coactive_learner/baselines.h"
#include "coactive_learner/metrics.h"
#include "coactive_learner/svm_rankers.h"
#include "synthetic.h"

namespace coactive {
namespace {

using synthetic::Held;

CandidateSet candidateSet(Held held, int variant, int count, std::uint64_t seed) {
  const Scene scene = synthetic::groceryScene(held, variant);
  FeatureExtractor extractor;
  return CandidateSet::build(scene, synthetic::candidates(scene, count, seed), extractor, seed).value();
}

std::vector<double> hiddenScores(const CandidateSet& set) {
  std::vector<double> hidden;
  for (const Trajectory& t : set.trajectories()) hidden.push_back(synthetic::hiddenScore(set.scene(), t));
  return hidden;
}

TEST(Geometric, GenerationOrderAndShortestPath) {
  const CandidateSet set = candidateSet(Held::kCupOfWater, 0, 12, 3);
  GeometricRanker generation;
  std::vector<std::uint32_t> expected(12);
  std::iota(expected.begin(), expected.end(), 0u);
  EXPECT_EQ(rank(generation, set).order, expected);
  ASSERT_TRUE(generation.update(set, Preference::between(set, 0, 5)).ok());
  EXPECT_EQ(rank(generation, set).order, expected) << "never learns";

  GeometricRanker shortest(GeometricRanker::Order::kShortestObjectPath);
  const std::vector<std::uint32_t> order = rank(shortest, set).order;
  for (std::size_t r = 1; r < order.size(); ++r) {
    EXPECT_LE(objectPathLength(set.trajectories()[order[r - 1]]), objectPathLength(set.trajectories()[order[r]]));
  }
  const CandidateSet features_only = CandidateSet::fromFeatures(set.scene(), {}, set.features(), set.tieSeed()).value();
  EXPECT_EQ(rank(shortest, features_only).order, expected) << "no trajectories: generation order";
}

TEST(Manual, KeepsACupOfWaterUprightAndAwayFromTheLaptop) {
  Scene scene = synthetic::groceryScene(Held::kCupOfWater);
  const SceneObject* laptop = scene.findObject("laptop");
  ASSERT_NE(laptop, nullptr);
  const Eigen::Vector3d over = laptop->pose.translation() + Eigen::Vector3d(0, 0, 0.25);
  const Eigen::Vector3d beside = over + Eigen::Vector3d(0, 0.6, 0);
  Trajectory upright_over =
      synthetic::straightCarry(over - Eigen::Vector3d(0.1, 0, 0), over + Eigen::Vector3d(0.1, 0, 0));
  Trajectory upright_beside =
      synthetic::straightCarry(beside - Eigen::Vector3d(0.1, 0, 0), beside + Eigen::Vector3d(0.1, 0, 0));
  Trajectory tilted_beside = upright_beside;
  for (std::size_t j = 0; j < tilted_beside.waypoints.size(); ++j) {
    tilted_beside.waypoints[j].object.linear() =
        Eigen::AngleAxisd(0.8 * std::sin(M_PI * j / 29.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  FeatureExtractor extractor;
  const CandidateSet set =
      CandidateSet::build(scene, {upright_over, tilted_beside, upright_beside}, extractor, 1).value();
  ManualRanker manual;
  Eigen::VectorXd scores;
  manual.score(set, &scores);
  EXPECT_GT(scores[2], scores[1]) << "upright beats tilted for a liquid";
  EXPECT_GT(scores[2], scores[0]) << "beside the laptop beats over it for a liquid";
  ScoreBreakdown breakdown;
  ASSERT_TRUE(manual.breakdown(set, &breakdown));
  EXPECT_TRUE(breakdown.rowwise().sum().isApprox(scores, 1e-12));

  AttributeSet knife;
  knife.set(static_cast<int>(Attribute::kSharp));
  const Eigen::VectorXd w = ManualRanker::weightsFor(knife);
  EXPECT_EQ(w[kObjectCosineOverallIndex], 0.0) << "a knife may tilt";
  EXPECT_LT(w[objectObjectIndex(Attribute::kHuman, Attribute::kSharp, EdgeFeature::kProximityX)], 0.0);
  EXPECT_EQ(w[objectObjectIndex(Attribute::kFragile, Attribute::kHeavy, EdgeFeature::kBelow)], 0.0)
      << "heavy over fragile is left out, as in the paper";
}

TEST(MmpOnline, PutsTheDemonstratedTrajectoryOnTop) {
  const CandidateSet set = candidateSet(Held::kKnife, 0, 30, 6);
  // A candidate on the convex hull of the feature vectors (the maximiser of a fixed direction) is separable.
  const Eigen::VectorXd direction = Eigen::VectorXd::LinSpaced(kFeatureDim, -1.0, 1.0);
  Eigen::Index best = 0;
  (set.features() * direction).maxCoeff(&best);
  const std::size_t shown = best == 0 ? 1 : 0;
  SvmSettings settings;
  settings.c = 1000.0;
  MmpOnlineRanker mmp(settings);
  EXPECT_TRUE(mmp.weights().isZero());
  ASSERT_TRUE(mmp.update(set, Preference::between(set, shown, static_cast<std::size_t>(best))).ok());
  EXPECT_EQ(mmp.examples(), 1u);
  EXPECT_TRUE(mmp.weights().allFinite());
  EXPECT_EQ(rank(mmp, set).order[0], static_cast<std::uint32_t>(best));

  Preference bad = Preference::between(set, 0, 1);
  bad.better.resize(3);
  const Eigen::VectorXd before = mmp.weights();
  EXPECT_EQ(mmp.update(set, bad).code, StatusCode::kDimensionMismatch);
  EXPECT_EQ(mmp.weights(), before);
  EXPECT_EQ(mmp.examples(), 1u);
  mmp.reset();
  EXPECT_EQ(mmp.examples(), 0u);
  EXPECT_TRUE(mmp.weights().isZero());
  settings.c = -1.0;
  EXPECT_THROW(MmpOnlineRanker{settings}, std::invalid_argument);
}

TEST(MmpOnline, RetrainsOnEveryFeedback) {
  const CandidateSet a = candidateSet(Held::kCupOfWater, 0, 20, 1);
  const CandidateSet b = candidateSet(Held::kCupOfWater, 1, 20, 2);
  MmpOnlineRanker mmp;
  ASSERT_TRUE(mmp.update(a, Preference::between(a, 0, 3)).ok());
  const Eigen::VectorXd first = mmp.weights();
  ASSERT_TRUE(mmp.update(b, Preference::between(b, 4, 9)).ok());
  EXPECT_EQ(mmp.examples(), 2u);
  EXPECT_GT((mmp.weights() - first).norm(), 0.0);
  MmpOnlineRanker again;
  ASSERT_TRUE(again.update(b, Preference::between(b, 4, 9)).ok());
  ASSERT_TRUE(again.update(a, Preference::between(a, 0, 3)).ok());
  EXPECT_LT((again.weights() - mmp.weights()).norm(), 1e-2 * std::max(1.0, mmp.weights().norm()))
      << "the same examples in another order give (nearly) the same solution: it retrains on all of them";
}

TEST(OracleSvm, LearnsFromLabelsOfOtherTasks) {
  std::vector<CandidateSet> train_sets, test_sets;
  std::vector<std::vector<double>> train_labels, test_labels;
  for (Held held : {Held::kCupOfWater, Held::kKnife, Held::kMetalBox}) {
    for (int variant = 0; variant < 3; ++variant) {
      CandidateSet set = candidateSet(held, variant, 40, 50 + variant);
      std::vector<double> labels = synthetic::likertByQuintile(hiddenScores(set));
      if (variant < 2) {
        train_sets.push_back(set);
        train_labels.push_back(labels);
      } else {
        test_sets.push_back(set);
        test_labels.push_back(labels);
      }
    }
  }
  std::vector<const CandidateSet*> sets;
  std::vector<const std::vector<double>*> labels;
  for (std::size_t i = 0; i < train_sets.size(); ++i) {
    sets.push_back(&train_sets[i]);
    labels.push_back(&train_labels[i]);
  }
  Result<std::unique_ptr<OracleSvmRanker>> oracle = OracleSvmRanker::train(sets, labels);
  ASSERT_TRUE(oracle.ok()) << oracle.status().toString();
  double ndcg = 0.0, untrained = 0.0;
  GeometricRanker geometric;
  for (std::size_t i = 0; i < test_sets.size(); ++i) {
    ndcg += ndcgAtK(rank(*oracle.value(), test_sets[i]).order, test_labels[i], 3);
    untrained += ndcgAtK(rank(geometric, test_sets[i]).order, test_labels[i], 3);
  }
  ndcg /= test_sets.size();
  untrained /= test_sets.size();
  EXPECT_GT(ndcg, untrained + 0.15) << "oracle " << ndcg << ", generation order " << untrained;

  const Eigen::VectorXd trained = oracle.value()->weights();
  ASSERT_TRUE(oracle.value()->update(test_sets[0], Preference::between(test_sets[0], 0, 1)).ok());
  EXPECT_EQ(oracle.value()->weights(), trained) << "predicts once";
  oracle.value()->reset();
  EXPECT_EQ(oracle.value()->weights(), trained);
}

TEST(OracleSvm, RejectsUnusableTrainingData) {
  const CandidateSet set = candidateSet(Held::kCupOfWater, 0, 5, 1);
  const std::vector<double> flat(5, 3.0);
  const std::vector<double> short_labels(4, 1.0);
  std::vector<double> nan_labels = {1, 2, 3, 4, std::nan("")};
  EXPECT_EQ(OracleSvmRanker::train({&set}, {&flat}).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(OracleSvmRanker::train({&set}, {&short_labels}).status().code, StatusCode::kInvalidArgument);
  EXPECT_EQ(OracleSvmRanker::train({&set}, {&nan_labels}).status().code, StatusCode::kNonFinite);
  EXPECT_EQ(OracleSvmRanker::train({&set}, {}).status().code, StatusCode::kInvalidArgument);
  SvmSettings zero_c;
  zero_c.c = 0.0;
  const std::vector<double> good = {1, 2, 3, 4, 5};
  EXPECT_NE(OracleSvmRanker::train({&set}, {&good}, zero_c).status().message.find("svm.c"), std::string::npos);
}

}  // namespace
}  // namespace coactive
