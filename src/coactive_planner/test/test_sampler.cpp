// TrajectorySampler: valid, distinct, annotated trajectories; determinism; the upright/tilted mix; goal failures.
#include <gtest/gtest.h>

#include <set>

#include "coactive_planner/path_tools.h"
#include "coactive_planner/sampler.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

bool reaches(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::Isometry3d& tool) {
  const Eigen::Isometry3d reached = model.toolPose(q);
  return (reached.translation() - tool.translation()).norm() < 2e-3 &&
         Eigen::AngleAxisd(reached.linear() * tool.linear().transpose()).angle() < 2e-2;
}

bool sameSet(const std::vector<Trajectory>& a, const std::vector<Trajectory>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].id != b[i].id || a[i].generator != b[i].generator || a[i].size() != b[i].size()) return false;
    for (std::size_t k = 0; k < a[i].size(); ++k) {
      if (a[i].waypoints[k].positions != b[i].waypoints[k].positions) return false;
      if (a[i].waypoints[k].time != b[i].waypoints[k].time) return false;
    }
  }
  return true;
}

class SamplerTest : public ::testing::Test {
 protected:
  SamplerTest() : model_(test::baxter()), planner_(test::makePlanner(model_)), scene_(test::checkoutScene()) {}

  SampleResult sample(int count, std::uint32_t seed, const Planner* planner = nullptr, const Scene* scene = nullptr) {
    SampleRequest request;
    request.count = count;
    request.seed = seed;
    request.time_budget = 120.0;
    return (planner ? *planner : planner_).sample(scene ? *scene : scene_, request);
  }

  RobotModel model_;
  Planner planner_;
  Scene scene_;
};

TEST_F(SamplerTest, ReturnsValidDistinctAnnotatedTrajectories) {
  const SampleResult result = sample(20, 3);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  ASSERT_EQ(result.trajectories.size(), 20u);
  EXPECT_GT(result.stats.collision_checks, 0u);
  EXPECT_GE(result.stats.goal_solutions, 1);

  const Eigen::Isometry3d goal_tool = scene_.goal * scene_.held.grasp.inverse();
  const auto& names = builtinGeneratorNames();
  const double resolution = planner_.settings().sampler.resolution;
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  std::set<std::string> ids;
  for (const Trajectory& trajectory : result.trajectories) {
    SCOPED_TRACE(trajectory.id);
    EXPECT_TRUE(ids.insert(trajectory.id).second);
    EXPECT_EQ(trajectory.id.rfind(trajectory.generator + "_s3_", 0), 0u);
    EXPECT_NE(std::find(names.begin(), names.end(), trajectory.generator), names.end());
    EXPECT_EQ(trajectory.scene_id, scene_.id);
    EXPECT_EQ(trajectory.joint_names, model_.jointNames());
    ASSERT_EQ(trajectory.size(), 30u);
    EXPECT_TRUE(trajectory.waypoints.front().positions.isApprox(scene_.start));
    EXPECT_TRUE(reaches(model_, trajectory.waypoints.back().positions, goal_tool));
    const PathCheck check = checkTrajectory(world, trajectory, resolution);
    EXPECT_TRUE(check.ok()) << check.message;
    for (std::size_t k = 1; k < trajectory.size(); ++k) {
      EXPECT_GT(trajectory.waypoints[k].time, trajectory.waypoints[k - 1].time);
    }
    for (const Waypoint& waypoint : trajectory.waypoints) {
      EXPECT_TRUE(waypoint.object.isApprox(model_.toolPose(waypoint.positions) * scene_.held.grasp, 1e-9));
      EXPECT_TRUE(waypoint.wrist.isApprox(model_.armPoints(waypoint.positions).wrist, 1e-9));
    }
  }
  const double min_distance = planner_.settings().sampler.min_distance;
  for (std::size_t i = 0; i < result.trajectories.size(); ++i) {
    for (std::size_t j = i + 1; j < result.trajectories.size(); ++j) {
      EXPECT_GE(meanJointDistance(jointPath(result.trajectories[i]), jointPath(result.trajectories[j])), min_distance)
          << result.trajectories[i].id << " vs " << result.trajectories[j].id;
    }
  }
}

TEST_F(SamplerTest, SameSeedGivesTheSameSetOnAnyThreadCount) {
  const SampleResult first = sample(12, 5);
  const SampleResult second = sample(12, 5);
  ASSERT_TRUE(first.status.ok()) << first.status.toString();
  EXPECT_TRUE(sameSet(first.trajectories, second.trajectories));
  EXPECT_EQ(first.stats.collision_checks, second.stats.collision_checks);

  PlannerSettings one_thread;
  one_thread.sampler.threads = 1;
  const Planner sequential = test::makePlanner(model_, one_thread);
  EXPECT_TRUE(sameSet(first.trajectories, sample(12, 5, &sequential).trajectories));

  const SampleResult other = sample(12, 6);
  ASSERT_TRUE(other.status.ok());
  EXPECT_FALSE(sameSet(first.trajectories, other.trajectories));
}

TEST_F(SamplerTest, GroceryCheckoutHoldsUprightAndTiltedCandidates) {
  const Scene grocery = test::loadScene(test::repoPath("tasks/grocery/fixture_checkout.yaml"));
  const SampleResult result = sample(100, 1, nullptr, &grocery);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  ASSERT_EQ(result.trajectories.size(), 100u);
  int upright = 0;
  int tilted = 0;
  for (const Trajectory& trajectory : result.trajectories) {
    const double tilt = test::maxTilt(trajectory);
    upright += tilt < test::degrees(15.0) ? 1 : 0;
    tilted += tilt > test::degrees(45.0) ? 1 : 0;
  }
  EXPECT_GE(upright, 20);
  EXPECT_GE(tilted, 20);
  std::set<std::string> generators;
  for (const Trajectory& trajectory : result.trajectories) generators.insert(trajectory.generator);
  EXPECT_GE(generators.size(), 4u);
}

TEST(SamplerPr2Test, KitchenFixtureGivesValidTrajectories) {
  const Result<RobotModel> model =
      RobotModel::fromUrdfFile(test::repoPath("urdf/pr2.urdf"), "base_link", "r_gripper_tool_frame");
  ASSERT_TRUE(model.ok()) << model.status().toString();
  const Planner planner = test::makePlanner(model.value());
  const Scene kitchen = test::loadScene(test::repoPath("tasks/household/fixture_kitchen.yaml"));
  SampleRequest request;
  request.count = 30;
  request.seed = 2;
  request.time_budget = 120.0;
  const SampleResult result = planner.sample(kitchen, request);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  ASSERT_EQ(result.trajectories.size(), 30u);
  CollisionWorld world(model.value(), planner.sharedDisabledPairs(), kitchen);
  int upright = 0;
  for (const Trajectory& trajectory : result.trajectories) {
    const PathCheck check = checkTrajectory(world, trajectory, planner.settings().sampler.resolution);
    EXPECT_TRUE(check.ok()) << trajectory.id << ": " << check.message;
    upright += test::maxTilt(trajectory) < test::degrees(15.0) ? 1 : 0;
  }
  EXPECT_GE(upright, 3);
}

TEST_F(SamplerTest, HonoursTheWaypointCount) {
  SampleRequest request;
  request.count = 4;
  request.seed = 2;
  request.num_waypoints = 12;
  const SampleResult result = planner_.sample(scene_, request);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  for (const Trajectory& trajectory : result.trajectories) EXPECT_EQ(trajectory.size(), 12u);
}

TEST_F(SamplerTest, EveryGeneratorContributes) {
  for (const std::string& name : builtinGeneratorNames()) {
    SCOPED_TRACE(name);
    PlannerSettings settings;
    settings.sampler.generators = {{name, 1.0}};
    const Planner planner = test::makePlanner(model_, settings);
    const SampleResult result = sample(3, 4, &planner);
    ASSERT_TRUE(result.status.ok()) << result.status.toString();
    EXPECT_GE(result.stats.per_generator.count(name) ? result.stats.per_generator.at(name) : 0, 1);
  }
}

TEST_F(SamplerTest, UnreachableOrBlockedGoalIsReported) {
  Scene far = scene_;
  far.goal.translation() = Eigen::Vector3d(2.5, -0.2, -0.165);
  SampleResult result = sample(5, 1, nullptr, &far);
  EXPECT_EQ(result.status.code, StatusCode::kGoalUnreachable);
  EXPECT_NE(result.status.message.find("no IK solution"), std::string::npos) << result.status.message;
  EXPECT_TRUE(result.trajectories.empty());

  Scene blocked = scene_;
  SceneObject box;
  box.id = "box_on_goal";
  box.shape = Shape::box(0.3, 0.3, 0.3);
  box.pose.translation() = scene_.goal.translation();
  blocked.objects.push_back(box);
  result = sample(5, 1, nullptr, &blocked);
  EXPECT_EQ(result.status.code, StatusCode::kGoalUnreachable);
  EXPECT_NE(result.status.message.find("collide"), std::string::npos) << result.status.message;
  EXPECT_NE(result.status.message.find("box_on_goal"), std::string::npos) << result.status.message;
}

TEST_F(SamplerTest, GoalSolutionsAreDistinctAndTheFarthestFromTheJointLimitsFirst) {
  PlannerSettings settings;
  const Result<std::shared_ptr<const TrajectorySampler>> made =
      TrajectorySampler::create(model_, planner_.sharedDisabledPairs(), settings.sampler, settings.collision);
  ASSERT_TRUE(made.ok()) << made.status().toString();
  const TrajectorySampler& sampler = *made.value();
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  const Eigen::Isometry3d goal_tool = scene_.goal * scene_.held.grasp.inverse();
  const Result<std::vector<Eigen::VectorXd>> found = sampler.goalConfigurations(world, goal_tool, scene_.start, 7);
  ASSERT_TRUE(found.ok()) << found.status().toString();
  const std::vector<Eigen::VectorXd>& goals = found.value();
  ASSERT_GE(goals.size(), 2u);
  EXPECT_LE(static_cast<int>(goals.size()), settings.sampler.goal_solutions);
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const Eigen::VectorXd& q = goals[k];
    EXPECT_TRUE(reaches(model_, q, goal_tool)) << k;
    EXPECT_FALSE(world.inCollision(q)) << k;
    if (k > 0) EXPECT_GE(model_.limitMargin(goals[k - 1]), model_.limitMargin(q)) << k;
    for (std::size_t other = 0; other < k; ++other) {
      EXPECT_GT((q - goals[other]).cwiseAbs().maxCoeff(), settings.sampler.goal_solution_separation);
    }
  }
  // No collision-free solution of the same search is farther from the limits than the first one kept.
  std::mt19937 rng(7);
  IkSettings ik = settings.sampler.goal_ik;
  ik.max_attempts = 1;
  for (int attempt = 0; attempt < settings.sampler.goal_ik_attempts; ++attempt) {
    const Eigen::VectorXd seed = attempt == 0 ? scene_.start : model_.randomConfiguration(rng);
    const Result<Eigen::VectorXd> q = model_.inverseKinematics(goal_tool, seed, rng, ik);
    if (q.ok() && !world.inCollision(q.value())) {
      EXPECT_LE(model_.limitMargin(q.value()), model_.limitMargin(goals.front()) + 1e-12);
    }
  }
}

TEST_F(SamplerTest, ExhaustedTimeBudgetReturnsPlanningFailed) {
  SampleRequest request;
  request.count = 10;
  request.seed = 1;
  request.time_budget = 1e-9;
  const SampleResult result = planner_.sample(scene_, request);
  EXPECT_EQ(result.status.code, StatusCode::kPlanningFailed);
  EXPECT_NE(result.status.message.find("time budget"), std::string::npos) << result.status.message;
  EXPECT_LT(result.trajectories.size(), 10u);
}

TEST(SamplerSettingsTest, RejectsUnknownGeneratorsAndBadValues) {
  const RobotModel model = test::baxter();
  PlannerSettings settings;
  settings.sampler.generators = {{"teleport", 1.0}};
  Result<Planner> planner = Planner::create(model, settings);
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.status().message.find("teleport"), std::string::npos);
  settings = PlannerSettings{};
  settings.sampler.num_waypoints = 1;
  EXPECT_EQ(Planner::create(model, settings).status().code, StatusCode::kInvalidArgument);
  settings = PlannerSettings{};
  settings.sampler.generators = {{"rrt", -1.0}};
  EXPECT_EQ(Planner::create(model, settings).status().code, StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace coactive
