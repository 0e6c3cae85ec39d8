// CollisionWorld and DisabledPairs: known colliding and free configurations, the held object, dense path checks,
// the same answers as every enabled pair through FCL.
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <thread>

#include "coactive_core/fcl_shapes.h"
#include "coactive_planner/collision_world.h"
#include "coactive_planner/path_tools.h"
#include "every_pair_checker.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

bool involves(const Contact& contact, const std::string& body) {
  return contact.body_a == body || contact.body_b == body;
}

Eigen::Isometry3d topDown(const Eigen::Vector3d& position, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())).matrix();
  pose.translation() = position;
  return pose;
}

class CollisionWorldTest : public ::testing::Test {
 protected:
  CollisionWorldTest()
      : model_(test::baxter()),
        disabled_(std::make_shared<const DisabledPairs>(DisabledPairs::compute(model_, CollisionSettings{}))),
        scene_(test::checkoutScene()) {}

  Eigen::VectorXd solve(const Eigen::Isometry3d& tool, const Eigen::VectorXd& seed, bool position_only = false) {
    IkSettings ik;
    ik.position_only = position_only;
    ik.max_attempts = 30;
    std::mt19937 rng(7);
    Result<Eigen::VectorXd> q = model_.inverseKinematics(tool, seed, rng, ik);
    EXPECT_TRUE(q.ok()) << q.status().toString();
    return q.ok() ? q.value() : seed;
  }

  Scene counterOnly() const {
    Scene scene = scene_;
    scene.objects.resize(1);
    EXPECT_EQ(scene.objects[0].id, "counter");
    return scene;
  }

  RobotModel model_;
  std::shared_ptr<const DisabledPairs> disabled_;
  Scene scene_;
};

TEST_F(CollisionWorldTest, DisabledPairsHoldAdjacentLinksButNotDistantOnes) {
  const auto& moving = model_.movingGeometry();
  auto index = [&](const std::string& link) {
    for (std::size_t k = 0; k < moving.size(); ++k) {
      if (moving[k].link == link) return static_cast<int>(k);
    }
    ADD_FAILURE() << "no collision geometry on " << link;
    return 0;
  };
  EXPECT_TRUE(disabled_->movingPair(index("right_upper_shoulder"), index("right_lower_shoulder")));
  EXPECT_TRUE(disabled_->movingPair(index("right_wrist"), index("right_lower_forearm")));
  EXPECT_FALSE(disabled_->movingPair(index("right_upper_shoulder"), index("right_wrist")));
  EXPECT_FALSE(disabled_->movingPair(index("right_lower_shoulder"), index("right_gripper")));
  for (const DisabledPairs::Entry& entry : disabled_->entries()) {
    if (entry.reason == DisabledReason::kAdjacent) {
      const std::string& other =
          entry.other_is_static ? model_.staticGeometry()[entry.other].link : model_.movingGeometry()[entry.other].link;
      EXPECT_TRUE(model_.ignoreCollision(moving[entry.moving].link, other));
    }
  }
  EXPECT_FALSE(disabled_->describe(model_).empty());
}

TEST_F(CollisionWorldTest, DisabledPairsAreDeterministic) {
  const DisabledPairs again = DisabledPairs::compute(model_, CollisionSettings{});
  ASSERT_EQ(again.entries().size(), disabled_->entries().size());
  for (std::size_t i = 0; i < again.entries().size(); ++i) {
    EXPECT_EQ(again.entries()[i].moving, disabled_->entries()[i].moving);
    EXPECT_EQ(again.entries()[i].other, disabled_->entries()[i].other);
    EXPECT_EQ(again.entries()[i].reason, disabled_->entries()[i].reason);
  }
}

TEST_F(CollisionWorldTest, StartOfTheCheckoutIsFreeWithTheCupRestingOnTheCounter) {
  CollisionWorld world(model_, disabled_, scene_);
  Contact contact;
  EXPECT_FALSE(world.inCollision(scene_.start, &contact)) << contact.body_a << " / " << contact.body_b;
}

TEST_F(CollisionWorldTest, ArmThroughTheCounterCollidesAndRaisedArmIsFree) {
  CollisionWorld world(model_, disabled_, counterOnly());
  const Eigen::VectorXd raised = solve(topDown({0.6, -0.5, 0.15}, 2.7), scene_.start);
  Contact contact;
  EXPECT_FALSE(world.inCollision(raised, &contact)) << contact.body_a << " / " << contact.body_b;

  const Eigen::VectorXd through = solve(topDown({0.6, -0.5, -0.35}, 2.7), scene_.start);
  ASSERT_TRUE(world.inCollision(through, &contact));
  EXPECT_TRUE(involves(contact, "object:counter")) << contact.body_a << " / " << contact.body_b;
}

TEST_F(CollisionWorldTest, HeldObjectInsideAnObstacleCollides) {
  Scene scene = scene_;
  SceneObject crate;
  crate.id = "crate";
  crate.shape = Shape::box(0.05, 0.05, 0.05);
  crate.pose = model_.toolPose(scene.start) * scene.held.grasp;  // inside the cup, below the gripper
  scene.objects.push_back(crate);
  CollisionWorld world(model_, disabled_, scene);
  Contact contact;
  ASSERT_TRUE(world.inCollision(scene.start, &contact));
  EXPECT_TRUE(involves(contact, "held:cup_of_water")) << contact.body_a << " / " << contact.body_b;
  EXPECT_TRUE(involves(contact, "object:crate")) << contact.body_a << " / " << contact.body_b;

  world.setHeldObjectEnabled(false);
  EXPECT_FALSE(world.inCollision(scene.start, &contact));
}

TEST_F(CollisionWorldTest, ContactMarginAllowsRestingButNotSinkingIntoTheCounter) {
  Scene scene = scene_;
  scene.objects[0].pose.translation().z() += 0.005;  // the cup now sinks 5 mm: within the 1 cm margin
  EXPECT_FALSE(CollisionWorld(model_, disabled_, scene).inCollision(scene.start));
  scene.objects[0].pose.translation().z() += 0.015;  // 2 cm deep
  Contact contact;
  ASSERT_TRUE(CollisionWorld(model_, disabled_, scene).inCollision(scene.start, &contact));
  EXPECT_TRUE(involves(contact, "held:cup_of_water")) << contact.body_a << " / " << contact.body_b;
  EXPECT_TRUE(involves(contact, "object:counter")) << contact.body_a << " / " << contact.body_b;

  CollisionSettings no_margin;
  no_margin.held_object_margin = 0.0;
  scene = scene_;
  scene.objects[0].pose.translation().z() += 0.005;
  EXPECT_TRUE(CollisionWorld(model_, disabled_, scene, no_margin).inCollision(scene.start));
}

TEST_F(CollisionWorldTest, HeldObjectOverlappingTheGripperIsNotACollision) {
  Scene scene = counterOnly();
  scene.held.grasp = Eigen::Isometry3d::Identity();  // the cup's centre at the tool frame, inside the fingers
  const Eigen::VectorXd raised = solve(topDown({0.6, -0.5, 0.15}, 2.7), scene_.start);
  CollisionWorld world(model_, disabled_, scene);
  Contact contact;
  EXPECT_FALSE(world.inCollision(raised, &contact)) << contact.body_a << " / " << contact.body_b;

  // The same cylinder as a scene object does overlap the gripper.
  SceneObject copy;
  copy.id = "cup_copy";
  copy.shape = scene.held.shape;
  copy.pose = model_.toolPose(raised);
  scene.objects.push_back(copy);
  ASSERT_TRUE(CollisionWorld(model_, disabled_, scene).inCollision(raised, &contact));
  EXPECT_TRUE(involves(contact, "object:cup_copy"));
}

TEST_F(CollisionWorldTest, ArmFoldedOntoItselfAndIntoTheTorsoCollide) {
  CollisionWorld world(model_, disabled_);
  Eigen::VectorXd folded(7);
  folded << 0.0, 0.0, 0.0, 2.6, 0.0, 2.09, 0.0;
  Contact contact;
  ASSERT_TRUE(world.inCollision(folded, &contact));
  EXPECT_EQ(contact.body_a.rfind("link:right_", 0), 0u) << contact.body_a;
  EXPECT_EQ(contact.body_b.rfind("link:right_", 0), 0u) << contact.body_b;

  Eigen::Isometry3d inside_torso = Eigen::Isometry3d::Identity();
  inside_torso.translation() = Eigen::Vector3d(0.0, -0.12, 0.3);
  const Eigen::VectorXd reaching = solve(inside_torso, scene_.start, true);
  ASSERT_TRUE(world.inCollision(reaching, &contact));
  EXPECT_TRUE(involves(contact, "link:torso")) << contact.body_a << " / " << contact.body_b;
}

TEST_F(CollisionWorldTest, DenseCheckCatchesACollisionBetweenFreeWaypoints) {
  Scene scene = counterOnly();
  SceneObject wall;
  wall.id = "wall";
  wall.shape = Shape::box(0.4, 0.02, 0.3);
  wall.pose.translation() = Eigen::Vector3d(0.62, -0.45, -0.05);
  scene.objects.push_back(wall);
  CollisionWorld world(model_, disabled_, scene);
  const Eigen::VectorXd a = solve(topDown({0.62, -0.62, 0.05}, 2.7), scene_.start);
  const Eigen::VectorXd b = solve(topDown({0.62, -0.28, 0.05}, 2.7), a);
  ASSERT_FALSE(world.inCollision(a));
  ASSERT_FALSE(world.inCollision(b));

  const PathCheck dense = checkPath(world, {a, b}, 0.03);
  EXPECT_EQ(dense.code, StatusCode::kInCollision);
  EXPECT_EQ(dense.first_invalid, 0);
  EXPECT_TRUE(involves(dense.contact, "object:wall")) << dense.message;
  // Checking only the waypoints themselves would have passed this path.
  EXPECT_TRUE(checkPath(world, {a, b}, 100.0).ok());

  Eigen::VectorXd where;
  EXPECT_TRUE(world.segmentInCollision(a, b, 0.03, nullptr, &where));
  EXPECT_TRUE(world.inCollision(where));
}

TEST_F(CollisionWorldTest, CountsChecksAndCopiesAreIndependent) {
  CollisionWorld world(model_, disabled_, scene_);
  world.inCollision(scene_.start);
  Eigen::VectorXd turned = scene_.start;
  turned[6] += 0.05;  // the wrist turns the cup about its own axis
  EXPECT_FALSE(world.segmentInCollision(scene_.start, turned, 0.0101));
  EXPECT_EQ(world.checkCount(), 6u);
  CollisionWorld copy(world);
  EXPECT_EQ(copy.checkCount(), 0u);

  std::mt19937 rng(3);
  std::vector<Eigen::VectorXd> samples;
  for (int i = 0; i < 400; ++i) samples.push_back(model_.randomConfiguration(rng));
  std::vector<char> expected;
  for (const auto& q : samples) expected.push_back(world.inCollision(q));
  std::vector<char> first(samples.size());
  std::vector<char> second(samples.size());
  CollisionWorld other(world);
  std::thread a([&] {
    for (std::size_t i = 0; i < samples.size(); ++i) first[i] = copy.inCollision(samples[i]);
  });
  std::thread b([&] {
    for (std::size_t i = 0; i < samples.size(); ++i) second[i] = other.inCollision(samples[samples.size() - 1 - i]);
  });
  a.join();
  b.join();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(first[i], expected[i]);
    EXPECT_EQ(second[samples.size() - 1 - i], expected[i]);
  }
  EXPECT_GT(std::count(expected.begin(), expected.end(), 1), 0);
  EXPECT_GT(std::count(expected.begin(), expected.end(), 0), 0);
}

TEST(CollisionWorldBounds, BroadPhaseAndBoundsGiveTheAnswersOfEveryPairThroughFcl) {
  const Result<RobotModel> pr2 =
      RobotModel::fromUrdfFile(test::repoPath("urdf/pr2.urdf"), "base_link", "r_gripper_tool_frame");
  ASSERT_TRUE(pr2.ok()) << pr2.status().toString();
  const RobotModel baxter = test::baxter();
  const std::vector<std::pair<const RobotModel*, Scene>> cases = {
      {&baxter, test::checkoutScene()},
      {&pr2.value(), test::loadScene(test::repoPath("tasks/household/fixture_kitchen.yaml"))}};
  for (const auto& [model, scene] : cases) {
    const CollisionSettings settings;
    auto disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(*model, settings));
    CollisionWorld world(*model, disabled, scene, settings);
    EveryPairChecker reference(*model, *disabled, scene, settings.held_object_margin);
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.3);
    int colliding = 0;
    for (int i = 0; i < 3000; ++i) {
      Eigen::VectorXd q = model->randomConfiguration(rng);
      if (i % 2 == 1) {
        for (int j = 0; j < q.size(); ++j) q[j] = scene.start[j] + noise(rng);
        q = model->clampToLimits(q);
      }
      const bool expected = reference.inCollision(q);
      ASSERT_EQ(world.inCollision(q), expected) << model->name() << " configuration " << i << ": " << q.transpose();
      colliding += expected ? 1 : 0;
    }
    EXPECT_GT(colliding, 300) << model->name();
    EXPECT_LT(colliding, 2700) << model->name();
  }
}

TEST(CollisionWorldReference, ReferenceBaxterLoadsWithoutItsMeshesAndChecks) {
  const RobotModel model = test::referenceBaxter();
  bool skipped_torso = false;
  for (const std::string& warning : model.warnings()) skipped_torso |= warning.find("torso") != std::string::npos;
  EXPECT_TRUE(skipped_torso);
  auto disabled = std::make_shared<const DisabledPairs>(DisabledPairs::compute(model, CollisionSettings{}));
  const Scene scene = test::checkoutScene();
  CollisionWorld world(model, disabled, scene);
  EXPECT_FALSE(world.inCollision(scene.start));
  Eigen::VectorXd folded(7);
  folded << 0.0, 0.0, 0.0, 2.6, 0.0, 2.09, 0.0;
  EXPECT_TRUE(world.inCollision(folded));
}

}  // namespace
}  // namespace coactive
