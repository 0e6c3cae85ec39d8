// The s*-as-cost diagnosis (sstar_diagnosis.h) on a real task: Baxter, the grocery cup checkout, a small sampled
// candidate set. It never reports less than the best candidate, what it reports is valid and scores what it says,
// it finds a better motion where the issue-12 run found one, and it is deterministic. The endpoint bound is a true
// bound on every motion, and it sees a person standing at the goal.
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

/// Baxter, its planner and the grocery cup checkout (g04), loaded once per test.
class SstarDiagnosisOnG04 : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string repo = COACTIVE_REPO_DIR;
    model_ = loadRobotModel(repo + "/urdf/baxter.urdf", repo + "/urdf/baxter_config.yaml", "base", "right_gripper");
    ASSERT_TRUE(model_.ok()) << model_.status().toString();
    planner_ = Planner::create(model_.value());
    ASSERT_TRUE(planner_.ok()) << planner_.status().toString();
    scene_ = loadSceneFile(repo + "/tasks/grocery/g04_cup_checkout_a.yaml");
    ASSERT_TRUE(scene_.ok()) << scene_.status().toString();
  }
  Result<RobotModel> model_ = Status::error(StatusCode::kInvalidArgument, "not loaded");
  Result<Planner> planner_ = Status::error(StatusCode::kInvalidArgument, "not loaded");
  Result<Scene> scene_ = Status::error(StatusCode::kInvalidArgument, "not loaded");
};

TEST_F(SstarDiagnosisOnG04, FindsABetterValidMotionNearTheCandidatesAndIsDeterministic) {
  const Result<RobotModel>& model = model_;
  const Result<Planner>& planner = planner_;
  const Result<Scene>& scene = scene_;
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

TEST_F(SstarDiagnosisOnG04, TheEndpointBoundHoldsForEveryMotionAndNamesWhatTheLayoutForces) {
  // A bystander 0.45 m beside the cup's goal: every motion ends within the careful user's 0.40 m of clearance of
  // them, so human_clearance costs every motion at least what it costs at the goal. The bound is at most every
  // sampled and every s*-optimised motion's penalty; without the bystander it is what the start and goal cost anyway.
  const Result<RobotModel>& model = model_;
  const Result<Planner>& planner = planner_;
  const Result<Scene>& scene = scene_;
  const SimulatedExpert expert(userProfileByName(kExpertProfile).value(), jointLimitTable(model.value()));
  SampleRequest request;
  request.count = 8;
  request.seed = 5;
  StompSettings settings;
  settings.iterations = 10;
  settings.rollouts = 6;
  const int human = static_cast<int>(Penalty::kHumanClearance);
  double without = 0.0;
  for (bool bystander : {false, true}) {
    Scene task = scene.value();
    if (bystander) {
      SceneObject person;
      person.id = "bystander";
      person.is_human = true;
      person.shape = Shape::cylinder(0.20, 1.70);
      person.pose.translation() = task.goal.translation() + Eigen::Vector3d(0.0, -0.45, -0.04);
      task.objects.push_back(person);
    }
    const SampleResult sampled = planner->sample(task, request);
    ASSERT_FALSE(sampled.trajectories.empty()) << sampled.status.toString();
    const EndpointBound bound = endpointBound(task, sampled.trajectories.front(), expert);
    for (const Trajectory& t : sampled.trajectories) {
      const EndpointBound other = endpointBound(task, t, expert);
      EXPECT_NEAR(other.total, bound.total, 1e-12) << "every motion shares the start and the goal";
      EXPECT_LE(expert.score(task, t), -bound.total + 1e-3) << t.id << " (within the goal tolerance)";
      for (const UserProfile& profile : userProfiles()) {  // tidy's strict elbow makes the start's posture count
        const SimulatedExpert user(profile, jointLimitTable(model.value()));
        const EndpointBound forced = endpointBound(task, t, user);
        const PenaltyBreakdown paid = user.evaluate(task, t);
        for (int i = 0; i < kNumPenalties; ++i) {
          EXPECT_LE(forced.cost[i], paid.cost(i) + 1e-3) << profile.name << " " << i << " " << t.id;
        }
      }
    }
    const SstarDiagnosis d = optimiseForExpert(task, sampled.trajectories, planner.value(), expert, 3, 2, settings);
    EXPECT_LE(d.optimised, -bound.total + 1e-3) << "no optimiser gets below it";
    if (!bystander) {
      without = bound.total;
      EXPECT_NEAR(bound.cost[human], 0.0, 1e-12) << "the cashier is far from the ends";
    } else {
      EXPECT_GT(bound.cost[human], 0.05) << "the bystander is within the clearance of the goal";
      EXPECT_GT(bound.total, without + 0.05);
    }
  }
  Trajectory one_waypoint;
  one_waypoint.waypoints.resize(1);
  EXPECT_EQ(endpointBound(scene.value(), one_waypoint, expert).total, 0.0);
}

}  // namespace
}  // namespace sim
}  // namespace coactive
