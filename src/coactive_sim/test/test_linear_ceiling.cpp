// The linear ceiling (linear_ceiling.h) on synthetic candidate sets: where one feature tells the user's labels
// apart, the fitted w puts a satisfying candidate on top of every task; where the satisfying candidate is only told
// apart by a direction that contradicts another task, no single w can do both and the ceiling says so; the planning
// step gets the top candidates under w; bad input is refused.
#include <gtest/gtest.h>

#include <random>

#include "coactive_sim/linear_ceiling.h"

namespace coactive {
namespace sim {
namespace {

int profileIndex(const std::string& name) {
  for (std::size_t i = 0; i < userProfiles().size(); ++i) {
    if (userProfiles()[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

/// A task whose candidates' s* for every profile is `scores`; feature 0 is `f0`, feature 1 is `f1`, the rest noise.
EvalTask syntheticTask(const std::string& name, const std::vector<double>& scores, const std::vector<double>& f0,
                       const std::vector<double>& f1, std::uint32_t seed) {
  TaskInfo info;
  info.setting = "test";
  info.name = name;
  const int n = static_cast<int>(scores.size());
  FeatureMatrix features = FeatureMatrix::Zero(n, kFeatureDim);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Trajectory> trajectories(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 2; k < kFeatureDim; ++k) features(i, k) = noise(rng);
    features(i, 0) = f0[i];
    features(i, 1) = f1[i];
    trajectories[i].id = name + "_" + std::to_string(i);
  }
  EvalTask task{info, CandidateSet::fromFeatures(Scene(), trajectories, features, seed).value()};
  std::vector<int> labels;
  for (double s : scores) labels.push_back(likertLabel(s));
  for (std::size_t p = 0; p < userProfiles().size(); ++p) {
    task.scores.push_back(scores);
    task.profile_labels.push_back(labels);
  }
  return task;
}

TEST(LinearCeiling, OneFeatureThatTellsTheLabelsApartPutsASatisfyingCandidateOnTopEverywhere) {
  // Feature 0 rises with s* in both tasks; feature 1 is larger on the bad candidates of the first task only.
  std::vector<EvalTask> tasks = {
      syntheticTask("a", {-1.5, -0.7, -0.2, 0.0}, {0.0, 1.0, 2.0, 3.0}, {5.0, 0.0, 0.0, 0.0}, 1),
      syntheticTask("b", {0.0, -0.4, -1.2, -2.0}, {4.0, 2.0, 1.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, 2)};
  const int careful = profileIndex("careful");
  ASSERT_GE(careful, 0);
  const Result<LinearCeilingResult> r = linearCeiling(tasks, careful, CeilingSettings{}, nullptr, nullptr);
  ASSERT_TRUE(r.ok()) << r.status().toString();
  EXPECT_EQ(r->satisfiable(), 2);
  EXPECT_EQ(r->topSatisfies(), 2);
  EXPECT_EQ(r->proposedSatisfies(), 2) << "without a proposer the top is what planning keeps";
  EXPECT_DOUBLE_EQ(r->tasks[0].top, 0.0);
  EXPECT_DOUBLE_EQ(r->tasks[1].top, 0.0);
  EXPECT_GT(r->weights[0], 0.0);
}

TEST(LinearCeiling, NoSingleWeightServesTwoTasksThatWantOppositeThings) {
  // The only feature that varies is feature 0: task a's satisfying candidate has the most of it, task b's the least.
  // One w ranks both tasks the same way round, so at most one of them has its satisfying candidate on top.
  std::vector<EvalTask> tasks = {syntheticTask("a", {-1.5, -0.7, 0.0}, {0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}, 1),
                                 syntheticTask("b", {0.0, -0.7, -1.5}, {0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}, 2)};
  for (EvalTask& task : tasks) {  // no noise: feature 0 is all there is
    FeatureMatrix f = task.candidates.features();
    f.rightCols(kFeatureDim - 1).setZero();
    task.candidates = CandidateSet::fromFeatures(Scene(), task.candidates.trajectories(), f, 3).value();
  }
  const Result<LinearCeilingResult> r =
      linearCeiling(tasks, profileIndex("careful"), CeilingSettings{}, nullptr, nullptr);
  ASSERT_TRUE(r.ok()) << r.status().toString();
  EXPECT_EQ(r->satisfiable(), 2);
  EXPECT_LE(r->topSatisfies(), 1);
}

TEST(LinearCeiling, PlanningStartsFromTheTopCandidatesUnderTheFittedWeights) {
  std::vector<EvalTask> tasks = {
      syntheticTask("a", {-1.5, -0.7, -0.5, -0.4}, {0.0, 1.0, 2.0, 3.0}, {0.0, 0.0, 0.0, 0.0}, 1)};
  std::vector<std::string> seen;
  const CeilingProposer proposer = [&](const EvalTask&, const std::vector<Trajectory>& seeds, const TrajectoryScore&) {
    for (const Trajectory& t : seeds) seen.push_back(t.id);
    return std::vector<Trajectory>{};
  };
  FeatureExtractor extractor;
  CeilingSettings settings;
  settings.seeds = 2;
  const Result<LinearCeilingResult> r = linearCeiling(tasks, profileIndex("careful"), settings, &proposer, &extractor);
  ASSERT_TRUE(r.ok()) << r.status().toString();
  EXPECT_EQ(seen, (std::vector<std::string>{"a_3", "a_2"}));
  EXPECT_EQ(r->satisfiable(), 0);
  EXPECT_EQ(r->proposedSatisfies(), 0) << "no proposal: the top's s*";
  EXPECT_DOUBLE_EQ(r->tasks[0].proposed, -0.4);
}

TEST(LinearCeiling, RefusesBadInput) {
  const std::vector<EvalTask> none;
  EXPECT_FALSE(linearCeiling(none, 0, CeilingSettings{}, nullptr, nullptr).ok());
  std::vector<EvalTask> tasks = {syntheticTask("a", {-1.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}, 1)};
  EXPECT_FALSE(linearCeiling(tasks, 99, CeilingSettings{}, nullptr, nullptr).ok());
  CeilingSettings empty;
  empty.c_grid.clear();
  EXPECT_FALSE(linearCeiling(tasks, 0, empty, nullptr, nullptr).ok());
  FeatureExtractor extractor;
  EXPECT_FALSE(linearCeiling(tasks, 0, CeilingSettings{}, nullptr, &extractor).ok()) << "an extractor alone";
  // Every label the same: nothing to fit.
  std::vector<EvalTask> flat = {syntheticTask("f", {0.0, 0.0}, {0.0, 1.0}, {0.0, 0.0}, 1)};
  EXPECT_FALSE(linearCeiling(flat, 0, CeilingSettings{}, nullptr, nullptr).ok());
}

}  // namespace
}  // namespace sim
}  // namespace coactive
