// The s*-as-cost diagnosis (sstar_diagnosis.h) on a real task: Baxter, the grocery cup checkout, a small sampled
// candidate set. It never reports less than the best candidate, what it reports is valid and scores what it says,
// it finds a better motion where the issue-12 run found one, and it is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "coactive_core/scene_yaml.h"
#include "coactive_planner/robot_model.h"
#include "coactive_sim/sstar_diagnosis.h"

#ifndef COACTIVE_REPO_DIR
#error "COACTIVE_REPO_DIR must point at the repository (for urdf/ and tasks/)"
#endif

namespace coactive {
namespace sim {
namespace {

TEST(SstarDiagnosis, FindsABetterValidMotionNearTheCandidatesAndIsDeterministic) {
  const std::string repo = COACTIVE_REPO_DIR;
  RobotModelOptions options;
  ASSERT_TRUE(loadRobotConfig(repo + "/urdf/baxter_config.yaml", &options).ok());
  Result<RobotModel> model = RobotModel::fromUrdfFile(repo + "/urdf/baxter.urdf", "base", "right_gripper", options);
  ASSERT_TRUE(model.ok()) << model.status().toString();
  Result<Planner> planner = Planner::create(model.value());
  ASSERT_TRUE(planner.ok()) << planner.status().toString();
  Result<Scene> scene = loadSceneFile(repo + "/tasks/grocery/g04_cup_checkout_a.yaml");
  ASSERT_TRUE(scene.ok()) << scene.status().toString();
  SampleRequest request;
  request.count = 12;
  request.seed = 3;
  const SampleResult sampled = planner->sample(scene.value(), request);
  ASSERT_FALSE(sampled.trajectories.empty()) << sampled.status.toString();
  const SimulatedExpert expert(userProfileByName(kExpertProfile).value(), jointLimitTable(model.value()));

  StompSettings settings;
  settings.iterations = 20;
  settings.rollouts = 8;
  const SstarDiagnosis d =
      optimiseForExpert(scene.value(), sampled.trajectories, planner.value(), expert, 7, 2, settings);
  double best = -1e9;
  for (const Trajectory& t : sampled.trajectories) best = std::max(best, expert.score(scene.value(), t));
  EXPECT_DOUBLE_EQ(d.best_candidate, best);
  EXPECT_GT(d.optimised, d.best_candidate + 0.05) << "g04's candidates leave room the optimiser finds";
  ASSERT_FALSE(d.best.waypoints.empty());
  EXPECT_TRUE(planner->complete(scene.value(), d.best, 0).status.ok()) << "the reported motion is valid";
  EXPECT_NEAR(expert.score(scene.value(), d.best), d.optimised, 1e-9);
  EXPECT_EQ(d.best.waypoints.front().positions, sampled.trajectories.front().waypoints.front().positions);

  const SstarDiagnosis again =
      optimiseForExpert(scene.value(), sampled.trajectories, planner.value(), expert, 7, 2, settings);
  EXPECT_EQ(again.optimised, d.optimised);

  const SstarDiagnosis none = optimiseForExpert(scene.value(), {}, planner.value(), expert, 7);
  EXPECT_TRUE(none.best.waypoints.empty());
}

}  // namespace
}  // namespace sim
}  // namespace coactive
