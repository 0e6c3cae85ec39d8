// Planner core: request validation (one status per fault), CompleteTrajectory and CorrectWaypoint semantics.
#include <gtest/gtest.h>

#include "coactive_planner/path_tools.h"
#include "coactive_planner/planner.h"
#include "planner_test_support.h"

namespace coactive {
namespace {

class PlannerTest : public ::testing::Test {
 protected:
  PlannerTest() : model_(test::baxter()), scene_(test::checkoutScene()) {
    PlannerSettings settings;
    settings.limits.max_count = 50;
    settings.limits.max_objects = 20;
    settings.limits.max_waypoints = 200;
    planner_ = std::make_unique<Planner>(test::makePlanner(model_, settings));
  }

  Status sampleStatus(const Scene& scene, int count = 2) {
    SampleRequest request;
    request.count = count;
    request.seed = 1;
    return planner_->sample(scene, request).status;
  }

  Trajectory sampledTrajectory(std::uint32_t seed = 8) {
    SampleRequest request;
    request.count = 1;
    request.seed = seed;
    const SampleResult result = planner_->sample(scene_, request);
    EXPECT_TRUE(result.status.ok()) << result.status.toString();
    return result.trajectories.at(0);
  }

  /// A joint path as a client would send it (names and positions only).
  Trajectory pathOf(const JointPath& path) const {
    Trajectory trajectory;
    trajectory.joint_names = model_.jointNames();
    for (const Eigen::VectorXd& q : path) {
      Waypoint waypoint;
      waypoint.positions = q;
      trajectory.waypoints.push_back(waypoint);
    }
    return trajectory;
  }

  RobotModel model_;
  Scene scene_;
  std::unique_ptr<Planner> planner_;
};

TEST_F(PlannerTest, EachBadRequestGetsItsOwnStatus) {
  Scene scene = scene_;
  scene.start[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(sampleStatus(scene).code, StatusCode::kNonFinite);

  scene = scene_;
  scene.joint_names.pop_back();
  scene.start.conservativeResize(6);
  Status status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kWrongJointCount);
  EXPECT_NE(status.message.find("6"), std::string::npos) << status.message;

  scene = scene_;
  scene.joint_names[4] = "left_w0";
  status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kUnknownJoint);
  EXPECT_NE(status.message.find("left_w0"), std::string::npos) << status.message;

  scene = scene_;
  scene.joint_names[4] = scene.joint_names[3];
  EXPECT_EQ(sampleStatus(scene).code, StatusCode::kInvalidArgument);

  scene = scene_;
  scene.frame_id = "world";
  status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kUnknownFrame);
  EXPECT_NE(status.message.find("'base'"), std::string::npos) << status.message;

  scene = scene_;
  scene.start << 0.0, 0.0, 0.0, 2.6, 0.0, 2.09, 0.0;  // folded onto itself
  status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kStartInCollision);
  EXPECT_NE(status.message.find("link:right_"), std::string::npos) << status.message;

  scene = scene_;
  scene.start[3] = -0.5;
  status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kStartOutOfLimits);
  EXPECT_NE(status.message.find("right_e1"), std::string::npos) << status.message;

  scene = scene_;
  scene.goal.translation().x() = 3.0;
  EXPECT_EQ(sampleStatus(scene).code, StatusCode::kGoalUnreachable);

  EXPECT_EQ(sampleStatus(scene_, 0).code, StatusCode::kCountOutOfRange);
  status = sampleStatus(scene_, 51);
  EXPECT_EQ(status.code, StatusCode::kCountOutOfRange);
  EXPECT_NE(status.message.find("50"), std::string::npos) << status.message;

  scene = scene_;
  scene.objects[3].id = scene.objects[1].id;
  status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kDuplicateId);
  EXPECT_NE(status.message.find(scene.objects[1].id), std::string::npos) << status.message;

  scene = scene_;
  scene.objects[2].shape.dimensions.y() = -0.1;
  status = sampleStatus(scene);
  EXPECT_EQ(status.code, StatusCode::kInvalidShape);
  EXPECT_NE(status.message.find("egg_carton"), std::string::npos) << status.message;

  scene = scene_;
  scene.held.shape.dimensions.x() = 0.0;
  EXPECT_EQ(sampleStatus(scene).code, StatusCode::kInvalidShape);

  scene = scene_;
  while (scene.objects.size() <= 20) {
    SceneObject extra = scene.objects.back();
    extra.id = "extra_" + std::to_string(scene.objects.size());
    scene.objects.push_back(extra);
  }
  EXPECT_EQ(sampleStatus(scene).code, StatusCode::kRequestTooLarge);

  SampleRequest request;
  request.count = 2;
  request.num_waypoints = 201;
  EXPECT_EQ(planner_->sample(scene_, request).status.code, StatusCode::kRequestTooLarge);
  request.num_waypoints = 1;
  EXPECT_EQ(planner_->sample(scene_, request).status.code, StatusCode::kInvalidArgument);
  request.num_waypoints = 0;
  request.time_budget = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner_->sample(scene_, request).status.code, StatusCode::kNonFinite);
  request.time_budget = -1.0;
  EXPECT_EQ(planner_->sample(scene_, request).status.code, StatusCode::kInvalidArgument);

  // ... and a good request still works afterwards.
  EXPECT_TRUE(sampleStatus(scene_).ok());
}

TEST_F(PlannerTest, AcceptsJointNamesInAnyOrder) {
  Scene reversed = scene_;
  std::reverse(reversed.joint_names.begin(), reversed.joint_names.end());
  reversed.start = scene_.start.reverse();
  Result<Scene> prepared = planner_->prepareScene(reversed, true);
  ASSERT_TRUE(prepared.ok()) << prepared.status().toString();
  EXPECT_EQ(prepared->joint_names, model_.jointNames());
  EXPECT_TRUE(prepared->start.isApprox(scene_.start));
}

TEST_F(PlannerTest, CompleteAnnotatesAndAcceptsAValidPath) {
  const Trajectory sampled = sampledTrajectory();
  Trajectory path = pathOf(jointPath(sampled));
  std::reverse(path.joint_names.begin(), path.joint_names.end());
  for (Waypoint& waypoint : path.waypoints) waypoint.positions = Eigen::VectorXd(waypoint.positions.reverse());
  const CompleteResult result = planner_->complete(scene_, path, 0);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  EXPECT_EQ(result.first_invalid_waypoint, -1);
  EXPECT_TRUE(result.colliding_pair.empty());
  ASSERT_EQ(result.trajectory.size(), sampled.size());
  EXPECT_EQ(result.trajectory.joint_names, model_.jointNames());
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    EXPECT_TRUE(result.trajectory.waypoints[k].positions.isApprox(sampled.waypoints[k].positions));
    EXPECT_TRUE(result.trajectory.waypoints[k].object.isApprox(sampled.waypoints[k].object, 1e-9));
    EXPECT_NEAR(result.trajectory.waypoints[k].time, sampled.waypoints[k].time, 1e-9);
  }
  EXPECT_EQ(result.trajectory.scene_id, scene_.id);
  EXPECT_FALSE(result.trajectory.id.empty());

  const CompleteResult resampled = planner_->complete(scene_, pathOf(jointPath(sampled)), 50);
  ASSERT_TRUE(resampled.status.ok()) << resampled.status.toString();
  EXPECT_EQ(resampled.trajectory.size(), 50u);
}

TEST_F(PlannerTest, CompleteFlagsCollisionsAndLimitViolations) {
  // Down through the counter: the first segments are fine, then the gripper sinks into it.
  JointPath path;
  for (int k = 0; k <= 10; ++k) {
    Eigen::VectorXd q = scene_.start;
    q[1] += 0.04 * k;  // s1 lowers the arm
    path.push_back(q);
  }
  CompleteResult result = planner_->complete(scene_, pathOf(path), 0);
  EXPECT_EQ(result.status.code, StatusCode::kInCollision);
  EXPECT_GE(result.first_invalid_waypoint, 0);
  ASSERT_EQ(result.colliding_pair.size(), 2u);
  EXPECT_TRUE(result.colliding_pair[0] == "object:counter" || result.colliding_pair[1] == "object:counter" ||
              result.colliding_pair[0] == "object:laptop" || result.colliding_pair[1] == "object:laptop")
      << result.colliding_pair[0] << " / " << result.colliding_pair[1];
  EXPECT_EQ(result.trajectory.size(), path.size());  // annotated even though it collides

  JointPath out_of_limits = {scene_.start, scene_.start, scene_.start};
  out_of_limits[1][5] = 2.5;  // right_w1 upper limit 2.094
  result = planner_->complete(scene_, pathOf(out_of_limits), 0);
  EXPECT_EQ(result.status.code, StatusCode::kLimitsViolated);
  EXPECT_EQ(result.first_invalid_waypoint, 1);
  EXPECT_TRUE(result.colliding_pair.empty());
  EXPECT_NE(result.status.message.find("right_w1"), std::string::npos) << result.status.message;

  Trajectory unknown = pathOf(path);
  unknown.joint_names[0] = "head_pan";
  EXPECT_EQ(planner_->complete(scene_, unknown, 0).status.code, StatusCode::kUnknownJoint);
  EXPECT_EQ(planner_->complete(scene_, pathOf({}), 0).status.code, StatusCode::kInvalidArgument);
  EXPECT_EQ(planner_->complete(scene_, pathOf(path), 500).status.code, StatusCode::kRequestTooLarge);
  Trajectory not_finite = pathOf(path);
  not_finite.waypoints[3].positions[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(planner_->complete(scene_, not_finite, 0).status.code, StatusCode::kNonFinite);
}

TEST_F(PlannerTest, CorrectMovesAWaypointToAReachableToolPose) {
  const Trajectory original = sampledTrajectory();
  const int j = 15;
  WaypointTarget target;
  target.mode = WaypointTarget::Mode::kToolPose;
  target.tool_pose = original.waypoints[j].tool;
  target.tool_pose.translation() += Eigen::Vector3d(0.0, 0.04, 0.06);
  const CorrectResult result = planner_->correct(scene_, original, j, target);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  const Trajectory& corrected = result.trajectory;
  ASSERT_EQ(corrected.size(), original.size());
  EXPECT_TRUE(corrected.waypoints[j].positions.isApprox(result.waypoint_positions));
  EXPECT_LT((corrected.waypoints[j].tool.translation() - target.tool_pose.translation()).norm(), 1e-3);
  EXPECT_TRUE(corrected.waypoints.front().positions.isApprox(original.waypoints.front().positions));
  EXPECT_TRUE(corrected.waypoints.back().positions.isApprox(original.waypoints.back().positions));
  CollisionWorld world(model_, planner_->sharedDisabledPairs(), scene_);
  const PathCheck check = checkTrajectory(world, corrected, planner_->settings().sampler.resolution);
  EXPECT_TRUE(check.ok()) << check.message;
  // Smooth: the neighbours moved towards the new configuration, so no step is much larger than before.
  double original_step = 0.0;
  double corrected_step = 0.0;
  for (std::size_t k = 1; k < original.size(); ++k) {
    original_step =
        std::max(original_step, (original.waypoints[k].positions - original.waypoints[k - 1].positions).norm());
    corrected_step =
        std::max(corrected_step, (corrected.waypoints[k].positions - corrected.waypoints[k - 1].positions).norm());
  }
  const double moved = (result.waypoint_positions - original.waypoints[j].positions).norm();
  EXPECT_LE(corrected_step, original_step + moved);
  EXPECT_GT((corrected.waypoints[j - 1].positions - original.waypoints[j - 1].positions).norm(), 0.0);
  EXPECT_EQ(corrected.scene_id, scene_.id);
  EXPECT_NE(corrected.id, original.id);
}

TEST_F(PlannerTest, CorrectWithJointPositionsAndItsFailures) {
  const Trajectory original = sampledTrajectory();
  const int j = 10;
  WaypointTarget target;
  target.mode = WaypointTarget::Mode::kJointPositions;
  target.joint_positions = original.waypoints[j].positions;
  target.joint_positions[0] += 0.05;
  target.joint_positions[6] -= 0.1;
  CorrectResult result = planner_->correct(scene_, original, j, target);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  EXPECT_EQ(result.trajectory.waypoints[j].positions, target.joint_positions);

  EXPECT_EQ(planner_->correct(scene_, original, 0, target).status.code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(planner_->correct(scene_, original, 29, target).status.code, StatusCode::kIndexOutOfRange);

  WaypointTarget short_target = target;
  short_target.joint_positions.conservativeResize(5);
  EXPECT_EQ(planner_->correct(scene_, original, j, short_target).status.code, StatusCode::kWrongJointCount);

  WaypointTarget folded = target;
  folded.joint_positions << 0.0, 0.0, 0.0, 2.6, 0.0, 2.09, 0.0;
  result = planner_->correct(scene_, original, j, folded);
  EXPECT_EQ(result.status.code, StatusCode::kInCollision);
  EXPECT_TRUE(result.trajectory.waypoints.empty());

  WaypointTarget far;
  far.tool_pose.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
  EXPECT_EQ(planner_->correct(scene_, original, j, far).status.code, StatusCode::kTargetUnreachable);

  Trajectory other_scene = original;
  other_scene.scene_id = "grocery/another_task";
  EXPECT_EQ(planner_->correct(scene_, other_scene, j, target).status.code, StatusCode::kSceneMismatch);
}

TEST_F(PlannerTest, CorrectReplansWhenBlendingWouldCollide) {
  // A straight carry 20 cm above the counter; waypoint 5 is pushed over a wall placed beside the path, so any
  // blend of the neighbours cuts through the wall and the segments must be replanned around it.
  Scene scene = scene_;
  scene.objects.resize(1);
  const Eigen::Isometry3d start_tool = model_.toolPose(scene.start);
  std::mt19937 rng(4);
  IkSettings ik;
  JointPath path;
  for (int k = 0; k < 11; ++k) {
    Eigen::Isometry3d tool = start_tool;
    tool.translation() += Eigen::Vector3d(0.0, 0.03 * k, k == 0 ? 0.0 : 0.15);
    Result<Eigen::VectorXd> q = model_.inverseKinematics(tool, path.empty() ? scene.start : path.back(), rng, ik);
    ASSERT_TRUE(q.ok());
    path.push_back(q.value());
  }
  scene.goal = model_.toolPose(path.back()) * scene.held.grasp;
  Trajectory trajectory = pathOf(path);
  trajectory.scene_id = scene.id;
  ASSERT_TRUE(planner_->complete(scene, trajectory, 0).status.ok());

  SceneObject wall;
  wall.id = "wall";
  wall.shape = Shape::box(0.02, 0.3, 0.25);
  wall.pose.translation() = start_tool.translation() + Eigen::Vector3d(0.12, 0.15, 0.05);
  scene.objects.push_back(wall);
  ASSERT_TRUE(planner_->complete(scene, trajectory, 0).status.ok()) << "the original path must clear the wall";

  WaypointTarget target;
  target.tool_pose = model_.toolPose(path[5]);
  target.tool_pose.translation().x() += 0.24;  // beyond the wall
  const CorrectResult result = planner_->correct(scene, trajectory, 5, target);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  EXPECT_EQ(result.trajectory.size(), path.size());
  CollisionWorld world(model_, planner_->sharedDisabledPairs(), scene);
  EXPECT_TRUE(checkTrajectory(world, result.trajectory, planner_->settings().sampler.resolution).ok());
  EXPECT_LT((result.trajectory.waypoints[5].tool.translation() - target.tool_pose.translation()).norm(), 1e-3);
}

}  // namespace
}  // namespace coactive
