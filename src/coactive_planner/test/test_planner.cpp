// Planner core: request validation (one status per fault), CompleteTrajectory and CorrectWaypoint semantics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coactive_planner/deformation.h"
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
  const Trajectory& corrected = result.correction.trajectory;
  ASSERT_EQ(corrected.size(), original.size());
  ASSERT_EQ(result.correction.positions.size(), 1u);
  EXPECT_TRUE(corrected.waypoints[j].positions.isApprox(result.correction.positions[0]));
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
  const double moved = (result.correction.positions[0] - original.waypoints[j].positions).norm();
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
  EXPECT_EQ(result.correction.trajectory.waypoints[j].positions, target.joint_positions);

  EXPECT_EQ(planner_->correct(scene_, original, 0, target).status.code, StatusCode::kIndexOutOfRange);
  EXPECT_EQ(planner_->correct(scene_, original, 29, target).status.code, StatusCode::kIndexOutOfRange);

  WaypointTarget short_target = target;
  short_target.joint_positions.conservativeResize(5);
  EXPECT_EQ(planner_->correct(scene_, original, j, short_target).status.code, StatusCode::kWrongJointCount);

  WaypointTarget folded = target;
  folded.joint_positions << 0.0, 0.0, 0.0, 2.6, 0.0, 2.09, 0.0;
  result = planner_->correct(scene_, original, j, folded);
  EXPECT_EQ(result.status.code, StatusCode::kInCollision);
  EXPECT_TRUE(result.correction.trajectory.waypoints.empty());

  WaypointTarget far;
  far.tool_pose.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
  EXPECT_EQ(planner_->correct(scene_, original, j, far).status.code, StatusCode::kTargetUnreachable);

  Trajectory other_scene = original;
  other_scene.scene_id = "grocery/another_task";
  EXPECT_EQ(planner_->correct(scene_, other_scene, j, target).status.code, StatusCode::kSceneMismatch);
}

/// A straight carry 20 cm above the counter (11 waypoints) and the scene it is valid in.
struct StraightCarry {
  Scene scene;
  JointPath path;
  Trajectory trajectory;
};

StraightCarry straightCarry(const RobotModel& model, const Scene& base) {
  StraightCarry carry;
  carry.scene = base;
  carry.scene.objects.resize(1);
  const Eigen::Isometry3d start_tool = model.toolPose(carry.scene.start);
  std::mt19937 rng(4);
  IkSettings ik;
  for (int k = 0; k < 11; ++k) {
    Eigen::Isometry3d tool = start_tool;
    tool.translation() += Eigen::Vector3d(0.0, 0.03 * k, k == 0 ? 0.0 : 0.15);
    Result<Eigen::VectorXd> q =
        model.inverseKinematics(tool, carry.path.empty() ? carry.scene.start : carry.path.back(), rng, ik);
    if (!q.ok()) throw std::runtime_error("IK of the straight carry failed");
    carry.path.push_back(q.value());
  }
  carry.scene.goal = model.toolPose(carry.path.back()) * carry.scene.held.grasp;
  carry.trajectory.joint_names = model.jointNames();
  carry.trajectory.scene_id = carry.scene.id;
  carry.trajectory.id = "carry";
  for (const Eigen::VectorXd& q : carry.path) {
    Waypoint waypoint;
    waypoint.positions = q;
    carry.trajectory.waypoints.push_back(waypoint);
  }
  return carry;
}

/// A thin wall beside a straight carry (12 cm along +x from the start's tool, 15 cm aside): the shown path clears
/// it, a push of waypoint 5 by 24 cm along +x ends beyond it.
void addWallBeside(const RobotModel& model, StraightCarry* carry) {
  SceneObject wall;
  wall.id = "wall";
  wall.shape = Shape::box(0.02, 0.3, 0.25);
  wall.pose.translation() = model.toolPose(carry->scene.start).translation() + Eigen::Vector3d(0.12, 0.15, 0.05);
  carry->scene.objects.push_back(wall);
}

TEST_F(PlannerTest, CorrectDeformsTheWholeMotionWithinTheSmoothnessBound) {
  const Trajectory original = sampledTrajectory();
  const int j = 12;
  WaypointTarget target;
  target.tool_pose = original.waypoints[j].tool;
  target.tool_pose.translation() += Eigen::Vector3d(0.0, -0.05, 0.08);
  const CorrectResult result = planner_->correct(scene_, original, j, target);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  const CorrectionResult& c = result.correction;
  EXPECT_EQ(c.method, CorrectionMethod::kDeformed);
  int changed = 0;
  for (std::size_t k = 0; k < original.size(); ++k) {
    changed += (c.trajectory.waypoints[k].positions - original.waypoints[k].positions).norm() > 1e-4 ? 1 : 0;
  }
  EXPECT_GT(changed, 5);
  EXPECT_EQ(c.trajectory.waypoints.front().positions, original.waypoints.front().positions);
  EXPECT_EQ(c.trajectory.waypoints.back().positions, original.waypoints.back().positions);
  EXPECT_LE(c.smoothness_corrected, (c.smoothness_shown + c.smoothness_required) * (1.0 + 1e-9));
  EXPECT_NEAR(c.smoothness_shown, jerkNorm(jointPath(original)), 1e-9);
  EXPECT_NEAR(c.smoothness_corrected, jerkNorm(jointPath(c.trajectory)), 1e-9);
  // Deterministic: the same request gives the same trajectory.
  const CorrectResult again = planner_->correct(scene_, original, j, target);
  ASSERT_TRUE(again.status.ok());
  for (std::size_t k = 0; k < original.size(); ++k) {
    EXPECT_EQ(again.correction.trajectory.waypoints[k].positions, c.trajectory.waypoints[k].positions);
  }
}

TEST_F(PlannerTest, CorrectSatisfiesSeveralTargetsTogether) {
  const Trajectory original = sampledTrajectory();
  CorrectionRequest request;
  for (int k : {8, 15, 21}) {
    Eigen::VectorXd q = original.waypoints[k].positions;
    q[0] += 0.04;
    q[3] -= 0.05;
    request.targets.push_back(WaypointTarget::jointPositions(static_cast<std::size_t>(k), q));
  }
  const CorrectResult result = planner_->correct(scene_, original, request);
  ASSERT_TRUE(result.status.ok()) << result.status.toString();
  ASSERT_EQ(result.correction.positions.size(), 3u);
  for (const WaypointTarget& target : request.targets) {
    const Eigen::VectorXd& reached = result.correction.trajectory.waypoints[target.waypoint].positions;
    EXPECT_LT((reached - target.joint_positions).cwiseAbs().maxCoeff(), 1e-6) << "waypoint " << target.waypoint;
  }
  EXPECT_NE(result.correction.trajectory.id.find("_c8+15+21"), std::string::npos) << result.correction.trajectory.id;
  CollisionWorld world(model_, planner_->sharedDisabledPairs(), scene_);
  EXPECT_TRUE(checkTrajectory(world, result.correction.trajectory, planner_->settings().sampler.resolution).ok());

  request.targets.push_back(request.targets.front());
  EXPECT_EQ(planner_->correct(scene_, original, request).status.code, StatusCode::kInvalidArgument);
  request.targets.pop_back();
  request.span_begin = 10;
  request.span_end = 25;
  EXPECT_EQ(planner_->correct(scene_, original, request).status.code, StatusCode::kIndexOutOfRange)
      << "waypoint 8 lies outside the span";
}

TEST_F(PlannerTest, CorrectNarrowsTheSpanWhenTheWideDeformationCollidesAndSaysSo) {
  Scene open = scene_;
  open.objects.resize(1);  // the counter only: room for a large push
  SampleRequest sample;
  sample.count = 1;
  sample.seed = 8;
  const SampleResult sampled = planner_->sample(open, sample);
  ASSERT_TRUE(sampled.status.ok()) << sampled.status.toString();
  const Trajectory& original = sampled.trajectories.front();
  const std::size_t j = 8;
  // The largest of a few pushes that the wide deformation takes without a fallback.
  Eigen::VectorXd q;
  CorrectResult wide;
  for (double scale : {2.0, 1.5, 1.0, 0.7, 0.5}) {
    q = original.waypoints[j].positions;
    q[0] += 0.3 * scale;
    q[1] -= 0.2 * scale;
    wide = planner_->correct(open, original, j, WaypointTarget::jointPositions(j, q));
    if (wide.status.ok() && wide.correction.method == CorrectionMethod::kDeformed) break;
  }
  ASSERT_TRUE(wide.status.ok()) << wide.status.toString();
  ASSERT_EQ(wide.correction.method, CorrectionMethod::kDeformed);
  const WaypointTarget target = WaypointTarget::jointPositions(j, q);
  // A small ball where the wide deformation carries the object, far along the path from the target and clear of
  // the shown trajectory, makes the wide deformation collide.
  Scene blocked;
  double moved = 0.0;
  for (std::size_t k = j + 6; k + 1 < original.size(); ++k) {
    const Eigen::Vector3d at = wide.correction.trajectory.waypoints[k].object.translation();
    if ((at - original.waypoints[k].object.translation()).norm() < moved) continue;
    Scene candidate = open;
    SceneObject ball;
    ball.id = "ball";
    ball.shape = Shape::sphere(0.015);
    ball.pose.translation() = at;
    candidate.objects.push_back(ball);
    if (!planner_->complete(candidate, original, 0).status.ok()) continue;
    moved = (at - original.waypoints[k].object.translation()).norm();
    blocked = candidate;
  }
  ASSERT_GT(moved, 0.0) << "no waypoint where the deformation moved the object clear of the shown path";
  const CorrectResult narrowed = planner_->correct(blocked, original, j, target);
  ASSERT_TRUE(narrowed.status.ok()) << narrowed.status.toString();
  EXPECT_EQ(narrowed.correction.method, CorrectionMethod::kNarrowed);
  EXPECT_NE(narrowed.status.message.find("fell back"), std::string::npos) << narrowed.status.message;
  const CorrectionResult& c = narrowed.correction;
  EXPECT_LT((c.trajectory.waypoints[j].positions - q).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LE(c.smoothness_corrected, (c.smoothness_shown + c.smoothness_required) * (1.0 + 1e-9));
  CollisionWorld world(model_, planner_->sharedDisabledPairs(), blocked);
  EXPECT_TRUE(checkTrajectory(world, c.trajectory, planner_->settings().sampler.resolution).ok());
}

TEST_F(PlannerTest, CorrectStopsAtContactWhenAsked) {
  // Waypoint 5 of a carry 15 cm above the start is pushed 40 cm down, into the counter: refused as it is; with
  // stop_at_contact it moves down as far as it can without touching the counter, and the message says so.
  StraightCarry carry = straightCarry(model_, scene_);
  ASSERT_TRUE(planner_->complete(carry.scene, carry.trajectory, 0).status.ok());
  const Eigen::Isometry3d shown = model_.toolPose(carry.path[5]);
  CorrectionRequest request;
  request.targets = {WaypointTarget::toolPose(5, shown)};
  request.targets.front().tool_pose.translation().z() -= 0.4;
  const CorrectResult refused = planner_->correct(carry.scene, carry.trajectory, request);
  ASSERT_EQ(refused.status.code, StatusCode::kInCollision) << refused.status.toString();

  request.stop_at_contact = true;
  const CorrectResult stopped = planner_->correct(carry.scene, carry.trajectory, request);
  ASSERT_TRUE(stopped.status.ok()) << stopped.status.toString();
  EXPECT_EQ(stopped.status.message.rfind("stopped at contact: waypoint 5 moved ", 0), 0u) << stopped.status.message;
  const Eigen::Vector3d moved = stopped.correction.trajectory.waypoints[5].tool.translation() - shown.translation();
  EXPECT_LT(moved.z(), -0.03) << "down, towards the target";
  EXPECT_GT(moved.z(), -0.4 + 0.03) << "but not into the counter";
  EXPECT_LT(std::hypot(moved.x(), moved.y()), 0.01) << "along the push";
  EXPECT_TRUE(planner_->complete(carry.scene, stopped.correction.trajectory, 0).status.ok()) << "and valid";

  // A target that is valid as it is moves all the way, flag or not.
  request.targets.front().tool_pose.translation().z() = shown.translation().z() - 0.03;
  const CorrectResult direct = planner_->correct(carry.scene, carry.trajectory, request);
  ASSERT_TRUE(direct.status.ok()) << direct.status.toString();
  EXPECT_EQ(direct.status.message.find("stopped at contact"), std::string::npos) << direct.status.message;
}

TEST_F(PlannerTest, AtContactAWaypointThatCannotMoveIsHeldWhileTheOthersMove) {
  // Waypoint 7 pushed 2 m down cannot go even a tenth of the way (into the counter, then out of reach): alone it is
  // refused; pushed together with waypoint 5 (3 cm down, valid), waypoint 7 stays where it was and 5 moves.
  StraightCarry carry = straightCarry(model_, scene_);
  const Eigen::Isometry3d shown5 = model_.toolPose(carry.path[5]);
  const Eigen::Isometry3d shown7 = model_.toolPose(carry.path[7]);
  CorrectionRequest alone;
  alone.stop_at_contact = true;
  alone.targets = {WaypointTarget::toolPose(7, shown7)};
  alone.targets.front().tool_pose.translation().z() -= 2.0;
  const CorrectResult refused = planner_->correct(carry.scene, carry.trajectory, alone);
  ASSERT_FALSE(refused.status.ok()) << "the test needs a target that cannot move at all: " << refused.status.message;

  CorrectionRequest both = alone;
  both.targets.push_back(WaypointTarget::toolPose(5, shown5));
  both.targets.back().tool_pose.translation().z() -= 0.03;
  const CorrectResult held = planner_->correct(carry.scene, carry.trajectory, both);
  ASSERT_TRUE(held.status.ok()) << held.status.toString();
  EXPECT_NE(held.status.message.find("waypoint 7 held at contact"), std::string::npos) << held.status.message;
  const Trajectory& c = held.correction.trajectory;
  EXPECT_LT((c.waypoints[7].positions - carry.path[7]).cwiseAbs().maxCoeff(), 1e-9) << "held where it was";
  EXPECT_NEAR(c.waypoints[5].tool.translation().z(), shown5.translation().z() - 0.03, 1e-4) << "the other moved";
  EXPECT_TRUE(planner_->complete(carry.scene, c, 0).status.ok()) << "and valid";

  both.stop_at_contact = false;
  EXPECT_FALSE(planner_->correct(carry.scene, carry.trajectory, both).status.ok()) << "the first protocol refuses";
}

TEST_F(PlannerTest, AtContactAPushWhosePathMeetsAnObstacleStopsBeforeIt) {
  // Waypoint 5 pushed beyond a wall beside the path: the target itself is free, but every deformation to it cuts
  // through the wall. Refused without stop_at_contact; with it the whole push goes part of the way, up to the wall.
  StraightCarry carry = straightCarry(model_, scene_);
  addWallBeside(model_, &carry);
  const Eigen::Isometry3d shown = model_.toolPose(carry.path[5]);
  CorrectionRequest request;
  request.targets = {WaypointTarget::toolPose(5, shown)};
  request.targets.front().tool_pose.translation().x() += 0.24;
  ASSERT_FALSE(planner_->correct(carry.scene, carry.trajectory, request).status.ok());

  request.stop_at_contact = true;
  const CorrectResult stopped = planner_->correct(carry.scene, carry.trajectory, request);
  ASSERT_TRUE(stopped.status.ok()) << stopped.status.toString();
  EXPECT_EQ(stopped.status.message.rfind("stopped at contact: the whole push ", 0), 0u) << stopped.status.message;
  const double pushed = stopped.correction.trajectory.waypoints[5].tool.translation().x() - shown.translation().x();
  EXPECT_GT(pushed, 0.02) << "towards the target";
  EXPECT_LT(pushed, 0.24 - 0.02) << "but not through the wall";
  EXPECT_TRUE(planner_->complete(carry.scene, stopped.correction.trajectory, 0).status.ok()) << "and valid";
  const CorrectResult again = planner_->correct(carry.scene, carry.trajectory, request);
  ASSERT_TRUE(again.status.ok());
  EXPECT_EQ(again.correction.trajectory.waypoints[5].positions, stopped.correction.trajectory.waypoints[5].positions)
      << "deterministic";
}

TEST_F(PlannerTest, CorrectRefusesWhatOnlyAJerkyDetourCouldReach) {
  // Waypoint 5 of a straight carry is pushed beyond a wall beside the path: every deformation cuts through the
  // wall, and a detour around it needs far more jerk than the push alone requires, so nothing is returned.
  StraightCarry carry = straightCarry(model_, scene_);
  ASSERT_TRUE(planner_->complete(carry.scene, carry.trajectory, 0).status.ok());
  addWallBeside(model_, &carry);
  ASSERT_TRUE(planner_->complete(carry.scene, carry.trajectory, 0).status.ok()) << "the shown path clears the wall";
  WaypointTarget target;
  target.tool_pose = model_.toolPose(carry.path[5]);
  target.tool_pose.translation().x() += 0.24;  // beyond the wall
  const CorrectResult result = planner_->correct(carry.scene, carry.trajectory, 5, target);
  EXPECT_EQ(result.status.code, StatusCode::kInCollision) << result.status.toString();
  EXPECT_NE(result.status.message.find("bound"), std::string::npos) << result.status.message;
  EXPECT_TRUE(result.correction.trajectory.waypoints.empty());

  // With no time for the fallbacks, the answer is the deadline.
  CorrectionRequest hurried;
  hurried.targets = {target};
  hurried.targets.front().waypoint = 5;
  hurried.time_budget = 1e-9;
  EXPECT_EQ(planner_->correct(carry.scene, carry.trajectory, hurried).status.code, StatusCode::kDeadlineExceeded);
}

TEST_F(PlannerTest, CorrectRefusesATrajectoryThatIsNotValidInTheScene) {
  // The request that wedged planner_node: a trajectory outside the joint limits, or colliding with an object added
  // since planning. It is refused at once with its own status.
  const Trajectory original = sampledTrajectory();
  WaypointTarget target = WaypointTarget::jointPositions(10, original.waypoints[10].positions);
  target.joint_positions[0] += 0.02;
  Trajectory outside = original;
  outside.waypoints[20].positions[1] = model_.limits()[1].upper + 0.5;
  CorrectResult result = planner_->correct(scene_, outside, 10, target);
  EXPECT_EQ(result.status.code, StatusCode::kInvalidTrajectory) << result.status.toString();
  EXPECT_NE(result.status.message.find("waypoint 20"), std::string::npos) << result.status.message;

  Scene crowded = scene_;
  SceneObject block;
  block.id = "new_block";
  block.shape = Shape::box(0.3, 0.3, 0.3);
  block.pose.translation() = original.waypoints[15].object.translation();
  crowded.objects.push_back(block);
  result = planner_->correct(crowded, original, 10, target);
  EXPECT_EQ(result.status.code, StatusCode::kInvalidTrajectory) << result.status.toString();
  EXPECT_NE(result.status.message.find("new_block"), std::string::npos) << result.status.message;
}

}  // namespace
}  // namespace coactive
