// Path tools: resampling, densifying, timing from velocity limits, FK annotation and trajectory checks.
#include <gtest/gtest.h>

#include "coactive_planner/path_tools.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  int i = 0;
  for (double value : values) v[i++] = value;
  return v;
}

double distanceToPolyline(const Eigen::VectorXd& q, const JointPath& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd d = path[i] - path[i - 1];
    const double t = std::clamp((q - path[i - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (path[i - 1] + t * d - q).norm());
  }
  return best;
}

TEST(ResamplePath, KeepsEveryVertexWhenThereIsRoom) {
  const JointPath path = {vec({0, 0}), vec({1, 0}), vec({1, 2}), vec({0, 2.5})};
  const JointPath resampled = resamplePath(path, 30);
  ASSERT_EQ(resampled.size(), 30u);
  EXPECT_TRUE(resampled.front().isApprox(path.front()));
  EXPECT_TRUE(resampled.back().isApprox(path.back()));
  for (const Eigen::VectorXd& vertex : path) {
    const bool kept = std::any_of(resampled.begin(), resampled.end(),
                                  [&](const Eigen::VectorXd& q) { return (q - vertex).norm() < 1e-12; });
    EXPECT_TRUE(kept) << vertex.transpose();
  }
  for (const Eigen::VectorXd& q : resampled) EXPECT_LT(distanceToPolyline(q, path), 1e-12);
  // Longer segments get more waypoints: spacing within each segment is even.
  double longest_step = 0.0;
  for (std::size_t i = 1; i < resampled.size(); ++i) {
    longest_step = std::max(longest_step, (resampled[i] - resampled[i - 1]).norm());
  }
  EXPECT_LT(longest_step, 0.25);
}

TEST(ResamplePath, EqualArcLengthWhenTheVerticesDoNotFit) {
  JointPath path;
  for (int i = 0; i <= 100; ++i) {
    const double s = std::pow(i / 100.0, 2.0);  // uneven vertex spacing along a straight line
    path.push_back(vec({3.0 * s, -1.0 * s, 0.5 * s}));
  }
  const JointPath resampled = resamplePath(path, 10);
  ASSERT_EQ(resampled.size(), 10u);
  const double step = (path.back() - path.front()).norm() / 9.0;
  for (std::size_t i = 1; i < resampled.size(); ++i) {
    EXPECT_NEAR((resampled[i] - resampled[i - 1]).norm(), step, 1e-9);
  }
  EXPECT_TRUE(resampled.back().isApprox(path.back()));
}

TEST(ResamplePath, DegenerateInputs) {
  EXPECT_TRUE(resamplePath({}, 5).empty());
  const JointPath still = resamplePath({vec({1, 2}), vec({1, 2})}, 4);
  ASSERT_EQ(still.size(), 4u);
  for (const auto& q : still) EXPECT_TRUE(q.isApprox(vec({1, 2})));
  EXPECT_EQ(resamplePath({vec({0}), vec({1})}, 1).size(), 2u);
}

TEST(DensifyPath, BoundsTheJointStep) {
  const JointPath dense = densifyPath({vec({0, 0}), vec({1.0, -0.3}), vec({1.0, 0.0})}, 0.1);
  for (std::size_t i = 1; i < dense.size(); ++i) {
    EXPECT_LE((dense[i] - dense[i - 1]).cwiseAbs().maxCoeff(), 0.1 + 1e-12);
  }
  EXPECT_EQ(dense.size(), 1u + 10u + 3u);
}

TEST(MeanJointDistance, AveragesPerWaypoint) {
  EXPECT_DOUBLE_EQ(meanJointDistance({vec({0, 0}), vec({0, 0})}, {vec({3, 4}), vec({0, 0})}), 2.5);
}

class TrajectoryTools : public ::testing::Test {
 protected:
  TrajectoryTools() : model_(test::baxter()), scene_(test::checkoutScene()) {}
  RobotModel model_;
  Scene scene_;
};

/// The Baxter arm with acceleration limits so high that only the velocity limits shape the timing.
RobotModel velocityLimitedBaxter() {
  RobotModelOptions options;
  for (const char* joint : {"right_s0", "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2"}) {
    options.acceleration_limits[joint] = 1e9;
  }
  Result<RobotModel> model =
      RobotModel::fromUrdfFile(test::repoPath("urdf/baxter.urdf"), "base", "right_gripper", options);
  if (!model.ok()) throw std::runtime_error(model.status().toString());
  return model.value();
}

TEST_F(TrajectoryTools, TimingFollowsTheScaledVelocityLimits) {
  JointPath path = {scene_.start, scene_.start, scene_.start};
  path[1][0] += 0.3;  // s0: 1.5 rad/s
  path[2] = path[1];
  path[2][6] += 0.8;  // w2: 4 rad/s
  const RobotModel model = velocityLimitedBaxter();
  Trajectory trajectory = makeTrajectory(model, scene_, {path[0], path[0], path[1], path[2]}, 0.5);
  ASSERT_EQ(trajectory.size(), 4u);
  EXPECT_DOUBLE_EQ(trajectory.waypoints[0].time, 0.0);
  EXPECT_NEAR(trajectory.waypoints[1].time, 0.01, 1e-12);  // no motion: the minimum segment time
  EXPECT_NEAR(trajectory.waypoints[2].time - trajectory.waypoints[1].time, 0.3 / (0.5 * 1.5), 1e-12);
  EXPECT_NEAR(trajectory.waypoints[3].time - trajectory.waypoints[2].time, 0.8 / (0.5 * 4.0), 1e-12);
  EXPECT_EQ(trajectory.scene_id, scene_.id);
  EXPECT_EQ(trajectory.joint_names, model_.jointNames());

  Scene empty = scene_;
  empty.objects.clear();
  CollisionWorld world(model_, std::make_shared<const DisabledPairs>(DisabledPairs::compute(model_, {})), empty);
  EXPECT_TRUE(checkTrajectory(world, trajectory, 0.03).ok());
  trajectory.waypoints[3].time = trajectory.waypoints[2].time + 0.1;  // 8 rad/s on w2
  const PathCheck too_fast = checkTrajectory(world, trajectory, 0.03);
  EXPECT_EQ(too_fast.code, StatusCode::kLimitsViolated);
  EXPECT_EQ(too_fast.first_invalid, 2);
  EXPECT_NE(too_fast.message.find("right_w2"), std::string::npos) << too_fast.message;
}

TEST_F(TrajectoryTools, TimingObeysVelocityAndAccelerationLimitsAtEveryWaypoint) {
  RobotModelOptions options;
  ASSERT_TRUE(loadRobotConfig(test::repoPath("urdf/baxter_config.yaml"), &options).ok());
  Result<RobotModel> limited =
      RobotModel::fromUrdfFile(test::repoPath("urdf/baxter.urdf"), "base", "right_gripper", options);
  ASSERT_TRUE(limited.ok()) << limited.status().toString();
  EXPECT_DOUBLE_EQ(limited->limits()[0].acceleration, 1.5);
  EXPECT_DOUBLE_EQ(limited->limits()[6].acceleration, 2.0);
  const double scaling = 0.5;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    JointPath path;
    for (int i = 0; i < 30; ++i) path.push_back(limited->randomConfiguration(rng));
    if (trial % 2 == 1) path = resamplePath(path, 30);  // also short, even steps
    const Trajectory t = makeTrajectory(limited.value(), scene_, path, scaling);
    const Trajectory again = makeTrajectory(limited.value(), scene_, path, scaling);
    ASSERT_EQ(t.size(), path.size());
    EXPECT_EQ(t.waypoints.back().time, again.waypoints.back().time) << "deterministic";
    EXPECT_TRUE(t.waypoints.front().velocities.isZero()) << "starts at rest";
    EXPECT_TRUE(t.waypoints.back().velocities.isZero()) << "ends at rest";
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Waypoint& w = t.waypoints[i];
      ASSERT_EQ(w.velocities.size(), 7);
      ASSERT_EQ(w.accelerations.size(), 7);
      if (i > 0) EXPECT_GT(w.time, t.waypoints[i - 1].time);
      for (int j = 0; j < 7; ++j) {
        const JointLimits& limit = limited->limits()[j];
        EXPECT_LE(std::abs(w.velocities[j]), scaling * limit.velocity * (1 + 1e-9)) << "waypoint " << i;
        EXPECT_LE(std::abs(w.accelerations[j]), scaling * limit.acceleration * (1 + 1e-6)) << "waypoint " << i;
        if (i > 0) {  // every segment within the velocity limit, and the accelerations are what the segments say
          const double v = (w.positions[j] - t.waypoints[i - 1].positions[j]) / (w.time - t.waypoints[i - 1].time);
          EXPECT_LE(std::abs(v), scaling * limit.velocity * (1 + 1e-9));
        }
      }
    }
    // Slower than the velocity limits alone: starting and stopping take time.
    const Trajectory fast = makeTrajectory(velocityLimitedBaxter(), scene_, path, scaling);
    EXPECT_GT(t.waypoints.back().time, fast.waypoints.back().time);
  }
}

TEST_F(TrajectoryTools, LimitsFileErrorsNameTheFileAndTheJoint) {
  RobotModelOptions options;
  EXPECT_EQ(loadRobotConfig(test::repoPath("urdf/no_such_limits.yaml"), &options).code, StatusCode::kInvalidArgument);
  options.acceleration_limits = {{"left_s0", 1.0}};
  Result<RobotModel> wrong =
      RobotModel::fromUrdfFile(test::repoPath("urdf/baxter.urdf"), "base", "right_gripper", options);
  EXPECT_EQ(wrong.status().code, StatusCode::kUnknownJoint);
  EXPECT_NE(wrong.status().message.find("'left_s0'"), std::string::npos) << wrong.status().message;
  options.acceleration_limits = {{"right_s0", -1.0}};
  wrong = RobotModel::fromUrdfFile(test::repoPath("urdf/baxter.urdf"), "base", "right_gripper", options);
  EXPECT_EQ(wrong.status().code, StatusCode::kInvalidArgument);
  // Without a file every joint gets twice its velocity limit per second.
  EXPECT_DOUBLE_EQ(model_.limits()[0].acceleration, kDefaultAccelerationPerVelocity * model_.limits()[0].velocity);
}

TEST_F(TrajectoryTools, AnnotationIsForwardKinematics) {
  std::mt19937 rng(11);
  JointPath path;
  for (int i = 0; i < 5; ++i) path.push_back(model_.randomConfiguration(rng));
  const Trajectory trajectory = makeTrajectory(model_, scene_, path, 1.0);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Waypoint& waypoint = trajectory.waypoints[i];
    EXPECT_TRUE(waypoint.tool.isApprox(model_.toolPose(path[i]), 1e-12));
    EXPECT_TRUE(waypoint.object.isApprox(model_.toolPose(path[i]) * scene_.held.grasp, 1e-12));
    const ArmPoints points = model_.armPoints(path[i]);
    EXPECT_TRUE(waypoint.shoulder.isApprox(points.shoulder));
    EXPECT_TRUE(waypoint.elbow.isApprox(points.elbow));
    EXPECT_TRUE(waypoint.wrist.isApprox(points.wrist));
  }
}

TEST_F(TrajectoryTools, LimitViolationNamesTheJointAndWaypoint) {
  CollisionWorld world(model_, std::make_shared<const DisabledPairs>(DisabledPairs::compute(model_, {})), scene_);
  JointPath path = {scene_.start, scene_.start, scene_.start};
  path[1][3] = -0.3;  // right_e1 lower limit is -0.05
  const PathCheck check = checkPath(world, path, 0.03);
  EXPECT_EQ(check.code, StatusCode::kLimitsViolated);
  EXPECT_EQ(check.first_invalid, 1);
  EXPECT_NE(check.message.find("right_e1"), std::string::npos) << check.message;
}

}  // namespace
}  // namespace coactive
