// The "via_around" and "via_low" generators: footprint geometry, clearance and height claims on the followed paths,
// valid and deterministic sampler sets with only these generators (Baxter checkout and PR2 kitchen fixtures).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "coactive_planner/detour.h"
#include "coactive_planner/path_tools.h"
#include "coactive_planner/sampler.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

/// The test's own footprint distance, for objects standing upright (boxes at any yaw, cylinders, spheres).
double uprightFootprintDistance(const SceneObject& object, const Eigen::Vector2d& xy) {
  EXPECT_GT(std::abs(object.pose.linear()(2, 2)), 0.999) << object.id << " is not upright";
  if (object.shape.type != Shape::Type::kBox) {
    return std::max(0.0, (xy - object.pose.translation().head<2>()).norm() - object.shape.dimensions.x());
  }
  const Eigen::Vector3d local = object.pose.inverse() * Eigen::Vector3d(xy.x(), xy.y(), object.pose.translation().z());
  const double dx = std::max(0.0, std::abs(local.x()) - 0.5 * object.shape.dimensions.x());
  const double dy = std::max(0.0, std::abs(local.y()) - 0.5 * object.shape.dimensions.y());
  return std::hypot(dx, dy);
}

double objectTop(const SceneObject& object) {
  return object.pose.translation().z() + object.shape.verticalHalfExtent(object.pose.linear());
}

double highestSurface(const Scene& scene, const Eigen::Vector2d& xy, double radius) {
  double top = -std::numeric_limits<double>::infinity();
  for (const SceneObject& object : scene.objects) {
    if (uprightFootprintDistance(object, xy) <= radius) top = std::max(top, objectTop(object));
  }
  return top;
}

/// Largest horizontal distance from the held cylinder's centre to a point of it, by sampling its two rims.
double heldHorizontalExtent(const Shape& cylinder, const Eigen::Isometry3d& pose) {
  double extent = 0.0;
  for (int i = 0; i < 72; ++i) {
    const double angle = 2.0 * M_PI * i / 72;
    for (double end : {-0.5, 0.5}) {
      const Eigen::Vector3d local(cylinder.dimensions.x() * std::cos(angle), cylinder.dimensions.x() * std::sin(angle),
                                  end * cylinder.dimensions.y());
      extent = std::max(extent, (pose.linear() * local).head<2>().norm());
    }
  }
  return extent;
}

/// Index of the path configuration whose held object centre is nearest `point`.
std::size_t nearestIndex(const RobotModel& model, const Scene& scene, const JointPath& path,
                         const Eigen::Vector3d& point, double* distance) {
  std::size_t best = 0;
  *distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double d = ((model.toolPose(path[k]) * scene.held.grasp).translation() - point).norm();
    if (d < *distance) {
      *distance = d;
      best = k;
    }
  }
  return best;
}

class DetourTest : public ::testing::Test {
 protected:
  DetourTest() : model_(test::baxter()), planner_(test::makePlanner(model_)) {
    Result<Scene> prepared =
        planner_.prepareScene(test::loadScene(test::repoPath("tasks/grocery/fixture_checkout.yaml")), true);
    if (!prepared.ok()) throw std::runtime_error(prepared.status().toString());
    scene_ = prepared.value();
    const SamplerSettings settings;
    task_.model = &model_;
    task_.scene = &scene_;
    task_.start = scene_.start;
    task_.start_object = model_.toolPose(scene_.start) * scene_.held.grasp;
    task_.goal_tool = scene_.goal * scene_.held.grasp.inverse();
    task_.goals = {scene_.start};  // unused by the tool-path generators
    task_.resolution = settings.resolution;
    task_.path_ik = settings.path_ik;
    task_.goal_ik = settings.goal_ik;
  }

  SampleResult sampleWith(const std::string& generator, int count, std::uint32_t seed) {
    PlannerSettings settings;
    settings.sampler.generators = {{generator, 1.0}};
    const Planner planner = test::makePlanner(model_, settings);
    SampleRequest request;
    request.count = count;
    request.seed = seed;
    request.time_budget = 120.0;
    return planner.sample(scene_, request);
  }

  RobotModel model_;
  Planner planner_;
  Scene scene_;
  PlanningTask task_;
};

TEST(DetourGeometry, FootprintsAndRadii) {
  SceneObject box;
  box.shape = Shape::box(0.4, 0.2, 0.1);
  box.pose = Eigen::Translation3d(1.0, 2.0, 0.5) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  const Eigen::Vector2d local_x = box.pose.linear().col(0).head<2>();
  const Eigen::Vector2d centre(1.0, 2.0);
  EXPECT_NEAR(footprintDistance(box, centre + (0.2 + 0.3) * local_x), 0.3, 1e-9);
  EXPECT_EQ(footprintDistance(box, centre + 0.15 * local_x), 0.0);
  EXPECT_NEAR(shapeTop(box), 0.55, 1e-12);

  SceneObject cylinder;
  cylinder.shape = Shape::cylinder(0.05, 0.3);
  cylinder.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.15);
  EXPECT_NEAR(footprintDistance(cylinder, Eigen::Vector2d(0.0, 0.25)), 0.2, 1e-12);
  // Lying on its side the footprint is its length by its diameter (the bounding box outline).
  cylinder.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(footprintDistance(cylinder, Eigen::Vector2d(0.0, 0.25)), 0.1, 1e-9);

  EXPECT_NEAR(horizontalRadius(Shape::cylinder(0.04, 0.12), Eigen::Vector3d::UnitZ()), 0.04, 1e-12);
  EXPECT_NEAR(horizontalRadius(Shape::box(0.3, 0.4, 0.1), Eigen::Vector3d::UnitZ()), 0.25, 1e-12);
  const Shape cup = Shape::cylinder(0.04, 0.12);
  for (double tilt : {0.3, 0.9, 1.6}) {
    const Eigen::Isometry3d pose(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
    EXPECT_GE(horizontalRadius(cup, pose.linear().col(2)) + 1e-9, heldHorizontalExtent(cup, pose));
  }

  // Precomputed footprints: the same distances and tops, a bound that never claims too much, the same surfaces.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const Scene checkout = test::checkoutScene();
  const std::vector<ObjectFootprint> footprints = objectFootprints(checkout);
  ASSERT_EQ(footprints.size(), checkout.objects.size());
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d xy(coordinate(rng), coordinate(rng));
    const double radius = 0.1 * (k % 4);
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < footprints.size(); ++i) {
      const double distance = footprintDistance(checkout.objects[i], xy);
      ASSERT_EQ(footprints[i].distance(xy), distance);
      ASSERT_EQ(footprints[i].top(), shapeTop(checkout.objects[i]));
      if (footprints[i].fartherThan(xy, radius)) ASSERT_GT(distance, radius);
      if (distance <= radius) top = std::max(top, shapeTop(checkout.objects[i]));
    }
    ASSERT_EQ(surfaceHeight(footprints, xy, radius), top);
    ASSERT_EQ(surfaceHeight(checkout, xy, radius), top);
  }

  const CorridorFrame frame(Eigen::Vector3d(0.5, -0.5, 0.0), Eigen::Vector3d(0.5, 0.5, 0.0));
  EXPECT_NEAR(frame.length, 1.0, 1e-12);
  EXPECT_TRUE(frame.toWorld(0.3, 0.2, 0.7).isApprox(Eigen::Vector3d(0.3, -0.2, 0.7)));
  EXPECT_TRUE(frame.toPlane(Eigen::Vector3d(0.3, -0.2, 5.0)).isApprox(Eigen::Vector2d(0.3, 0.2)));
}

TEST_F(DetourTest, ViaAroundKeepsTheSampledClearanceFromTheSkirtedObjects) {
  int planned = 0;
  int displaced = 0;
  bool low = false;
  bool high = false;
  bool laptop = false;
  int turns_over_goal = 0;
  for (std::uint32_t seed = 0; seed < 60; ++seed) {
    std::mt19937 rng(seed);
    const std::optional<DetourPlan> plan = planViaAround(task_, rng);
    if (!plan) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ++planned;
    const Detour& detour = plan->detour;
    ASSERT_EQ(detour.poses.size(), 4u);
    ASSERT_FALSE(detour.skirted.empty());
    EXPECT_GE(detour.clearance, 0.05);
    EXPECT_LE(detour.clearance, 0.35);
    const CorridorFrame frame(task_.start_object.translation(), scene_.goal.translation());
    if (std::abs(frame.toPlane(detour.poses[1].translation()).y()) > 0.1) ++displaced;
    low = low || detour.height < 0.08;
    high = high || detour.height > 0.25;
    for (std::size_t i : detour.skirted) laptop = laptop || scene_.objects[i].id == "laptop";
    // The approach pose above the goal keeps the via orientation (the object turns on the way down) or has the
    // goal's orientation already.
    const Eigen::Matrix3d approach = detour.poses[3].linear();
    const Eigen::Matrix3d expected =
        detour.turns_over_goal ? Eigen::Matrix3d(detour.poses[2].linear()) : Eigen::Matrix3d(scene_.goal.linear());
    EXPECT_TRUE(approach.isApprox(expected, 1e-12));
    EXPECT_LT((detour.poses[3].translation() - scene_.goal.translation()).head<2>().norm(), 1e-12);
    turns_over_goal += detour.turns_over_goal ? 1 : 0;

    double error1 = 0.0;
    double error2 = 0.0;
    const std::size_t first = nearestIndex(model_, scene_, plan->path, detour.poses[1].translation(), &error1);
    const std::size_t second = nearestIndex(model_, scene_, plan->path, detour.poses[2].translation(), &error2);
    ASSERT_LT(error1, 2e-3) << "the path passes through via point 1";
    ASSERT_LT(error2, 2e-3) << "the path passes through via point 2";
    ASSERT_LE(first, second);
    for (std::size_t k = first; k <= second; ++k) {
      const Eigen::Isometry3d object = model_.toolPose(plan->path[k]) * scene_.held.grasp;
      const double extent = heldHorizontalExtent(scene_.held.shape, object);
      EXPECT_LE(extent, detour.held_radius + 2e-3) << "held radius at waypoint " << k;
      for (std::size_t i : detour.skirted) {
        const double gap = uprightFootprintDistance(scene_.objects[i], object.translation().head<2>()) - extent;
        EXPECT_GE(gap, detour.clearance - 2e-3) << scene_.objects[i].id << " at waypoint " << k;
      }
    }
    for (int v = 1; v <= 2; ++v) {
      const Eigen::Isometry3d& via = detour.poses[v];
      const double bottom = via.translation().z() - scene_.held.shape.verticalHalfExtent(via.linear());
      EXPECT_GE(bottom - highestSurface(scene_, via.translation().head<2>(), detour.held_radius), detour.height - 1e-9);
    }
  }
  EXPECT_GE(planned, 20);
  // Baxter reaches little beyond the far side of this corridor, so detours go around on the near side or, when an
  // object lies wholly to one side, stay on the straight line at their height and clearance.
  EXPECT_GE(displaced, 5) << "some detours leave the straight line by more than 10 cm";
  EXPECT_TRUE(low && high) << "detours both low and high";
  EXPECT_TRUE(laptop) << "some detours skirt the laptop between pick-up and drop-off";
  EXPECT_GT(turns_over_goal, 0);
  EXPECT_LT(turns_over_goal, planned);
}

TEST_F(DetourTest, ViaLowStaysJustAboveTheSurfacesBelow) {
  int planned = 0;
  int bowed = 0;
  const double half_height = scene_.held.shape.verticalHalfExtent(task_.start_object.linear());
  const double floor =
      std::min(task_.start_object.translation().z() - half_height,
               scene_.goal.translation().z() - scene_.held.shape.verticalHalfExtent(scene_.goal.linear())) -
      0.02;
  for (std::uint32_t seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(seed);
    const std::optional<LowCarryPlan> plan = planViaLow(task_, rng);
    if (!plan) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ++planned;
    const LowCarry& carry = plan->carry;
    ASSERT_GE(carry.poses.size(), 2u);
    bowed += carry.bow != 0.0 ? 1 : 0;
    double error = 0.0;
    const std::size_t first = nearestIndex(model_, scene_, plan->path, carry.poses.front().translation(), &error);
    ASSERT_LT(error, 2e-3);
    const std::size_t last = nearestIndex(model_, scene_, plan->path, carry.poses.back().translation(), &error);
    ASSERT_LT(error, 2e-3);
    for (std::size_t k = first; k <= last; ++k) {
      const Eigen::Isometry3d object = model_.toolPose(plan->path[k]) * scene_.held.grasp;
      const Eigen::Vector2d xy = object.translation().head<2>();
      const double bottom = object.translation().z() - scene_.held.shape.verticalHalfExtent(object.linear());
      const double under = std::max(floor, highestSurface(scene_, xy, carry.held_radius));
      const double near = std::max(floor, highestSurface(scene_, xy, carry.held_radius + 2.0 * carry.spacing));
      EXPECT_GE(bottom - under, carry.clearance - 2e-3) << "clear of what is below, waypoint " << k;
      EXPECT_LE(bottom - near, carry.clearance + 2e-3) << "no higher than the surfaces nearby need, waypoint " << k;
    }
  }
  EXPECT_GE(planned, 10);
  EXPECT_GE(bowed, 1);
  EXPECT_LT(bowed, planned);
}

TEST_F(DetourTest, SamplerSetsOfEachNewGeneratorAreValidDistinctAndDeterministic) {
  CollisionWorld world(model_, planner_.sharedDisabledPairs(), scene_);
  for (const std::string name : {"via_around", "via_low"}) {
    SCOPED_TRACE(name);
    const SampleResult first = sampleWith(name, 8, 7);
    ASSERT_TRUE(first.status.ok()) << first.status.toString();
    ASSERT_EQ(first.trajectories.size(), 8u);
    EXPECT_EQ(first.stats.per_generator.at(name), 8);
    for (const Trajectory& trajectory : first.trajectories) {
      const PathCheck check = checkTrajectory(world, trajectory, planner_.settings().sampler.resolution);
      EXPECT_TRUE(check.ok()) << trajectory.id << ": " << check.message;
      EXPECT_LT(test::maxTilt(trajectory), test::degrees(120.0));
    }
    for (std::size_t i = 0; i < first.trajectories.size(); ++i) {
      for (std::size_t j = i + 1; j < first.trajectories.size(); ++j) {
        EXPECT_GE(meanJointDistance(jointPath(first.trajectories[i]), jointPath(first.trajectories[j])),
                  planner_.settings().sampler.min_distance);
      }
    }
    const SampleResult second = sampleWith(name, 8, 7);
    ASSERT_EQ(second.trajectories.size(), first.trajectories.size());
    for (std::size_t i = 0; i < first.trajectories.size(); ++i) {
      EXPECT_EQ(first.trajectories[i].id, second.trajectories[i].id);
      EXPECT_TRUE(jointPath(first.trajectories[i]) == jointPath(second.trajectories[i]));
    }
  }
}

TEST(DetourPr2Test, KitchenFixtureGivesValidAroundAndLowCarries) {
  const Result<RobotModel> model =
      RobotModel::fromUrdfFile(test::repoPath("urdf/pr2.urdf"), "base_link", "r_gripper_tool_frame");
  ASSERT_TRUE(model.ok()) << model.status().toString();
  const Scene kitchen = test::loadScene(test::repoPath("tasks/household/fixture_kitchen.yaml"));
  for (const std::string name : {"via_around", "via_low"}) {
    SCOPED_TRACE(name);
    PlannerSettings settings;
    settings.sampler.generators = {{name, 1.0}};
    settings.sampler.fallback_attempts = 0;
    const Planner planner = test::makePlanner(model.value(), settings);
    SampleRequest request;
    request.count = 5;
    request.seed = 2;
    request.time_budget = 120.0;
    const SampleResult result = planner.sample(kitchen, request);
    ASSERT_TRUE(result.status.ok()) << result.status.toString();
    CollisionWorld world(model.value(), planner.sharedDisabledPairs(), kitchen);
    for (const Trajectory& trajectory : result.trajectories) {
      EXPECT_EQ(trajectory.generator, name);
      const PathCheck check = checkTrajectory(world, trajectory, planner.settings().sampler.resolution);
      EXPECT_TRUE(check.ok()) << trajectory.id << ": " << check.message;
    }
  }
}

}  // namespace
}  // namespace coactive
