// STOMP under geometric costs and the "optimized" generator: the cost goes down, the endpoints stay, every result is
// valid, runs repeat exactly, costs on a collision world equal the callback's, and no object attribute changes what
// is planned.
#include <gtest/gtest.h>

#include "coactive_planner/path_optimizer.h"
#include "coactive_planner/path_tools.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

class PathOptimizerTest : public ::testing::Test {
 protected:
  PathOptimizerTest() : model_(test::baxter()), planner_(test::makePlanner(model_)), scene_(test::checkoutScene()) {}

  /// A valid 30-waypoint seed from the sampler's RRTConnect.
  JointPath seed() {
    PlannerSettings settings;
    settings.sampler.generators = {{"rrt_connect", 1.0}};
    const Planner rrt = test::makePlanner(model_, settings);
    SampleRequest request;
    request.count = 1;
    request.seed = 5;
    request.time_budget = 60.0;
    const SampleResult sampled = rrt.sample(scene_, request);
    EXPECT_FALSE(sampled.trajectories.empty()) << sampled.status.toString();
    return sampled.trajectories.empty() ? JointPath{} : jointPath(sampled.trajectories.front());
  }

  static GeometricCostWeights everyCost() {
    GeometricCostWeights w;
    w.clearance = 100.0;
    w.height = 20.0;
    w.tilt = 5.0;
    w.overhang = 100.0;
    w.approach = 50.0;
    w.joint_margin = 5.0;
    w.length = 0.2;
    w.smoothness = 2.0;
    return w;
  }

  SampleResult sampleOptimized(const Scene& scene, std::uint32_t seed) {
    PlannerSettings settings;
    settings.sampler.generators = {{"optimized", 1.0}};
    const Planner optimized = test::makePlanner(model_, settings);
    SampleRequest request;
    request.count = 6;
    request.seed = seed;
    request.time_budget = 120.0;
    return optimized.sample(scene, request);
  }

  RobotModel model_;
  Planner planner_;
  Scene scene_;
};

TEST_F(PathOptimizerTest, StompLowersItsCostKeepsTheEndpointsAndReturnsOnlyValidPaths) {
  const JointPath path = seed();
  ASSERT_EQ(path.size(), 30u);
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  const double resolution = planner_.settings().sampler.resolution;
  const WaypointCosts costs =
      geometricCosts(model_, scene_, everyCost(), [&](const Eigen::VectorXd& q) { return world.inCollision(q); });
  int rejected = 0;
  const PathAcceptance accept = [&](const JointPath& candidate) {
    const bool valid = checkPath(world, candidate, resolution).ok();
    rejected += valid ? 0 : 1;
    return valid;
  };
  std::mt19937 rng(9);
  const StompResult result = stompOptimize(path, model_, costs, accept, rng);
  EXPECT_LT(result.cost, 0.7 * result.seed_cost) << "the geometric cost went down";
  EXPECT_NEAR(result.cost, costs(result.path).sum(), 1e-9);
  EXPECT_GT(result.accepted_updates, 0);
  EXPECT_EQ(result.path.front(), path.front());
  EXPECT_EQ(result.path.back(), path.back());
  EXPECT_TRUE(checkPath(world, result.path, resolution).ok());
  for (const Eigen::VectorXd& q : result.path) {
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      EXPECT_GE(q[j], model_.limits()[j].lower);
      EXPECT_LE(q[j], model_.limits()[j].upper);
    }
  }
  std::mt19937 again(9);
  EXPECT_EQ(stompOptimize(path, model_, costs, accept, again).path, result.path) << "deterministic per seed";

  // An acceptance that refuses everything keeps the seed: the result never costs more than it.
  std::mt19937 third(9);
  const StompResult refused = stompOptimize(
      path, model_, costs, [](const JointPath&) { return false; }, third);
  EXPECT_EQ(refused.path, path);
  EXPECT_DOUBLE_EQ(refused.cost, refused.seed_cost);
}

/// The upper arm's elevation above horizontal at every interior waypoint of `path` (rad).
std::vector<double> interiorElevations(const RobotModel& model, const JointPath& path) {
  std::vector<double> elevations;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const ArmPoints arm = model.armPoints(path[i]);
    const Eigen::Vector3d upper = arm.elbow - arm.shoulder;
    elevations.push_back(std::asin(upper.z() / upper.norm()));
  }
  return elevations;
}

/// sum of max(0, e - threshold) over `elevations`.
double excess(const std::vector<double>& elevations, double threshold) {
  double total = 0.0;
  for (double e : elevations) total += std::max(0.0, e - threshold);
  return total;
}

// The posture cost alone lowers a raised upper arm: with the threshold 0.2 rad below the seed's largest interior
// elevation, STOMP takes at least 40% off how far the arm rises above it; endpoints kept, every update valid.
TEST_F(PathOptimizerTest, ThePostureCostLowersARaisedArm) {
  const JointPath path = seed();
  ASSERT_EQ(path.size(), 30u);
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  const std::vector<double> before = interiorElevations(model_, path);
  GeometricCostWeights w;
  w.posture = 50.0;
  w.posture_elevation = *std::max_element(before.begin(), before.end()) - 0.2;
  w.smoothness = 0.5;
  const WaypointCosts costs = geometricCosts(scene_, w, world);
  const double resolution = planner_.settings().sampler.resolution;
  CollisionWorld checker(model_, planner_.sharedDisabledPairs(), scene_);
  std::mt19937 rng(3);
  const StompResult result = stompOptimize(
      path, model_, costs, [&](const JointPath& p) { return checkPath(checker, p, resolution).ok(); }, rng);
  EXPECT_LT(result.cost, result.seed_cost);
  const double excess_before = excess(before, w.posture_elevation);
  ASSERT_GT(excess_before, 0.0);
  // The start is held where it is (0.23 rad here), so the arm can come down only gradually after it.
  EXPECT_LT(excess(interiorElevations(model_, result.path), w.posture_elevation), 0.6 * excess_before)
      << "the arm came down";
  EXPECT_EQ(result.path.front(), path.front());
  EXPECT_EQ(result.path.back(), path.back());
  EXPECT_TRUE(checkPath(checker, result.path, resolution).ok());
}

TEST_F(PathOptimizerTest, CostsOnACollisionWorldAreExactlyTheCallbackCosts) {
  const JointPath path = seed();
  ASSERT_EQ(path.size(), 30u);
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  CollisionWorld other(world);
  std::mt19937 rng(12);
  std::normal_distribution<double> noise(0.0, 0.2);
  for (int k = 0; k < 20; ++k) {
    const GeometricCostWeights weights = k == 0 ? everyCost() : GeometricCostWeights::sample(rng);
    const WaypointCosts on_world = geometricCosts(scene_, weights, world);
    const WaypointCosts by_callback =
        geometricCosts(model_, scene_, weights, [&](const Eigen::VectorXd& q) { return other.inCollision(q); });
    JointPath perturbed = path;
    for (std::size_t i = 1; i + 1 < perturbed.size(); ++i) {
      for (Eigen::Index j = 0; j < perturbed[i].size(); ++j) perturbed[i][j] += noise(rng);
      perturbed[i] = model_.clampToLimits(perturbed[i]);
    }
    ASSERT_EQ(on_world(path), by_callback(path)) << "weights " << k;
    ASSERT_EQ(on_world(perturbed), by_callback(perturbed)) << "weights " << k;
  }
  EXPECT_EQ(world.checkCount(), other.checkCount());
}

TEST_F(PathOptimizerTest, PointToShapeDistanceIsExactForThePrimitives) {
  SceneObject box;
  box.shape = Shape::box(0.2, 0.4, 0.6);
  box.pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  EXPECT_NEAR(pointToShapeDistance(box, {1.0, 0.0, 0.0}), 0.0, 1e-12);
  EXPECT_NEAR(pointToShapeDistance(box, {1.4, 0.0, 0.0}), 0.3, 1e-12);
  EXPECT_NEAR(pointToShapeDistance(box, {1.4, 0.5, 0.0}), std::hypot(0.3, 0.3), 1e-12);
  SceneObject cylinder;
  cylinder.shape = Shape::cylinder(0.1, 0.4);
  EXPECT_NEAR(pointToShapeDistance(cylinder, {0.3, 0.0, 0.0}), 0.2, 1e-12);
  EXPECT_NEAR(pointToShapeDistance(cylinder, {0.0, 0.0, 0.5}), 0.3, 1e-12);
  SceneObject sphere;
  sphere.shape = Shape::sphere(0.25);
  EXPECT_NEAR(pointToShapeDistance(sphere, {0.0, 0.5, 0.0}), 0.25, 1e-12);
}

TEST_F(PathOptimizerTest, TheOptimizedGeneratorGivesValidTrajectoriesAndNeverReadsAttributes) {
  const SampleResult first = sampleOptimized(scene_, 4);
  ASSERT_FALSE(first.trajectories.empty()) << first.status.toString();
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  for (const Trajectory& t : first.trajectories) {
    EXPECT_EQ(t.generator, "optimized");
    EXPECT_TRUE(checkTrajectory(world, t, planner_.settings().sampler.resolution).ok()) << t.id;
  }
  // The same scene with every attribute changed (and the held object renamed) plans exactly the same motions.
  Scene relabelled = scene_;
  for (SceneObject& o : relabelled.objects) {
    o.attributes.flip();
    o.type = "something_else";
  }
  relabelled.held.attributes.flip();
  relabelled.held.name = "renamed";
  relabelled.held.type = "renamed";
  const SampleResult second = sampleOptimized(relabelled, 4);
  ASSERT_EQ(second.trajectories.size(), first.trajectories.size());
  for (std::size_t i = 0; i < first.trajectories.size(); ++i) {
    EXPECT_EQ(jointPath(second.trajectories[i]), jointPath(first.trajectories[i])) << "trajectory " << i;
  }
}

}  // namespace
}  // namespace coactive
