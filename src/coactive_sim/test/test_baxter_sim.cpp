// Simulated Baxter core: playback, zero-G admittance (follows wrench/target, limits, collisions),
// release/accept/reject.
#include <gtest/gtest.h>

#include <cmath>

#include "coactive_sim/baxter_sim.h"

#ifndef COACTIVE_REPO_DIR
#error "COACTIVE_REPO_DIR must point at the repository (for urdf/baxter.urdf)"
#endif

namespace coactive {
namespace sim {
namespace {

const RobotModel& baxter() {
  static const RobotModel model = [] {
    Result<RobotModel> m =
        RobotModel::fromUrdfFile(std::string(COACTIVE_REPO_DIR) + "/urdf/baxter.urdf", "base", "right_gripper");
    if (!m.ok()) throw std::runtime_error(m.status().toString());
    return m.value();
  }();
  return model;
}

std::shared_ptr<const DisabledPairs> disabledPairs() {
  static const auto pairs = std::make_shared<const DisabledPairs>(DisabledPairs::compute(baxter(), {}));
  return pairs;
}

Eigen::VectorXd config(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

// The arm above the counter, held object a cup (base frame, counter top at z = -0.225).
const Eigen::VectorXd kStart = config({0.3, -0.55, 0.0, 1.2, 0.0, 0.9, 0.0});
const Eigen::VectorXd kGoal = config({-0.1, -0.55, 0.0, 1.2, 0.0, 0.9, 0.0});

Scene makeScene(bool with_obstacle_ahead_of = false, const Eigen::Vector3d& tool = Eigen::Vector3d::Zero()) {
  Scene scene;
  scene.id = "test/zero_g";
  scene.frame_id = "base";
  scene.joint_names = baxter().jointNames();
  scene.start = kStart;
  scene.goal.translation() = Eigen::Vector3d(0.7, -0.2, -0.16);
  scene.held.name = "cup";
  scene.held.shape = Shape::cylinder(0.04, 0.12);
  scene.held.grasp.translation() = Eigen::Vector3d(0.0, 0.0, 0.06);
  SceneObject counter;
  counter.id = "counter";
  counter.shape = Shape::box(0.9, 1.8, 0.05);
  counter.pose.translation() = Eigen::Vector3d(0.8, -0.2, -0.25);
  counter.is_table = true;
  scene.objects.push_back(counter);
  if (with_obstacle_ahead_of) {
    SceneObject wall;
    wall.id = "wall";
    wall.shape = Shape::box(0.3, 0.04, 0.3);
    wall.pose.translation() = tool + Eigen::Vector3d(0.0, -0.14, 0.05);
    scene.objects.push_back(wall);
  }
  return scene;
}

Trajectory makeTrajectory(std::size_t n = 11) {
  Trajectory t;
  t.id = "straight";
  t.scene_id = "test/zero_g";
  t.joint_names = baxter().jointNames();
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    Waypoint w;
    w.time = 0.4 * static_cast<double>(i);
    w.positions = (1.0 - s) * kStart + s * kGoal;
    t.waypoints.push_back(w);
  }
  return t;
}

BaxterSim makeSim(ZeroGSettings settings = {}) { return BaxterSim(baxter(), disabledPairs(), settings); }

void run(BaxterSim& sim, double seconds, double dt = 0.02) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) sim.step(dt);
}

/// Plays until about a third of the trajectory and takes the wrist.
void startAndGrasp(BaxterSim& sim, const Scene& scene) {
  ASSERT_TRUE(sim.execute(scene, makeTrajectory(), 1.0).ok());
  run(sim, 1.3);
  ASSERT_EQ(sim.phase(), ExecutionPhase::kExecuting);
  ASSERT_TRUE(sim.grasp().ok());
}

TEST(BaxterSim, PlaysBackToTheEnd) {
  BaxterSim sim = makeSim();
  const Scene scene = makeScene();
  ASSERT_TRUE(sim.execute(scene, makeTrajectory(), 2.0).ok());
  EXPECT_TRUE(sim.positions().isApprox(kStart));
  EXPECT_FALSE(sim.inCollision());
  run(sim, 1.0);
  EXPECT_NEAR(sim.progress(), 0.5, 1e-9);
  EXPECT_TRUE(sim.positions().isApprox(0.5 * (kStart + kGoal)));
  run(sim, 1.5);
  EXPECT_EQ(sim.phase(), ExecutionPhase::kFinished);
  EXPECT_TRUE(sim.positions().isApprox(kGoal));
}

TEST(BaxterSim, HoldingPausesPlayback) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  const double t = sim.time();
  const Eigen::VectorXd q = sim.positions();
  run(sim, 2.0);
  EXPECT_EQ(sim.phase(), ExecutionPhase::kHeld);
  EXPECT_DOUBLE_EQ(sim.time(), t);
  EXPECT_TRUE(sim.positions().isApprox(q));
}

TEST(BaxterSim, WristFollowsTheForceWithinLimits) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  const Eigen::Vector3d before = sim.toolPose().translation();
  const Eigen::Matrix3d rotation = sim.toolPose().rotation();
  sim.setWrench(Eigen::Vector3d(0.0, 0.0, 8.0), Eigen::Vector3d::Zero());  // lift: 0.16 m/s commanded
  for (int i = 0; i < 50; ++i) {
    sim.step(0.02);
    EXPECT_TRUE(baxter().withinLimits(sim.positions()));
    EXPECT_FALSE(sim.inCollision());
  }
  const Eigen::Vector3d moved = sim.toolPose().translation() - before;
  EXPECT_GT(moved.z(), 0.12);
  EXPECT_LT(moved.z(), 0.17);
  EXPECT_LT(moved.head<2>().norm(), 0.15 * moved.z());
  EXPECT_LT(Eigen::AngleAxisd(sim.toolPose().rotation() * rotation.transpose()).angle(), 0.05);
}

TEST(BaxterSim, TorqueTurnsTheWristAboutItsAxis) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  const Eigen::Matrix3d before = sim.toolPose().rotation();
  sim.setWrench(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 1.0));
  run(sim, 0.5);
  const Eigen::AngleAxisd turned(sim.toolPose().rotation() * before.transpose());
  EXPECT_GT(turned.angle(), 0.15);
  EXPECT_GT((turned.angle() * turned.axis()).z(), 0.9 * turned.angle());
}

TEST(BaxterSim, PushingForeverStopsAtTheLimits) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  sim.setWrench(Eigen::Vector3d(-20.0, 20.0, 20.0), Eigen::Vector3d(3.0, 0.0, 0.0));
  bool ever_blocked = false;
  for (int i = 0; i < 1000; ++i) {
    sim.step(0.02);
    ever_blocked = ever_blocked || sim.blocked();
    ASSERT_TRUE(baxter().withinLimits(sim.positions())) << "step " << i;
    ASSERT_FALSE(sim.inCollision());
  }
  EXPECT_TRUE(ever_blocked);
}

TEST(BaxterSim, PushingIntoAnObstacleNeverCollides) {
  // Where startAndGrasp takes the wrist: t = 1.3 s of 4 s.
  const Eigen::Vector3d tool = baxter().toolPose(kStart + 0.325 * (kGoal - kStart)).translation();
  const Scene scene = makeScene(true, tool);
  BaxterSim sim = makeSim();
  startAndGrasp(sim, scene);
  CollisionWorld check(baxter(), disabledPairs(), scene);
  ASSERT_FALSE(check.inCollision(sim.positions()));
  const Eigen::Vector3d before = sim.toolPose().translation();
  sim.setWrench(Eigen::Vector3d(0.0, -10.0, 0.0), Eigen::Vector3d::Zero());
  bool blocked = false;
  for (int i = 0; i < 200; ++i) {
    sim.step(0.02);
    blocked = blocked || sim.blocked();
    ASSERT_FALSE(check.inCollision(sim.positions())) << "step " << i;
  }
  EXPECT_TRUE(blocked);
  const double pushed = before.y() - sim.toolPose().translation().y();
  EXPECT_GT(pushed, 0.01);  // it moved towards the wall
  EXPECT_LT(pushed, 0.14);  // and stopped before reaching its centre plane
}

TEST(BaxterSim, FollowsAWristTarget) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  Eigen::Isometry3d target = sim.toolPose();
  target.translation() += Eigen::Vector3d(0.0, -0.05, 0.08);
  sim.setWristTarget(target);
  run(sim, 4.0);
  EXPECT_LT((sim.toolPose().translation() - target.translation()).norm(), 2e-3);
}

TEST(BaxterSim, LetGoTheArmRetracesItsHandGuidedPathThenFinishesTheTrajectory) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  const Eigen::VectorXd grasped = sim.positions();
  sim.setWrench(Eigen::Vector3d(0.0, 0.0, 8.0), Eigen::Vector3d::Zero());
  run(sim, 0.5);
  EXPECT_GT(sim.heldPath().size(), 5u);
  EXPECT_GT((sim.positions() - grasped).cwiseAbs().maxCoeff(), 1e-2);
  sim.release();
  EXPECT_EQ(sim.phase(), ExecutionPhase::kExecuting);
  EXPECT_TRUE(sim.heldPath().empty());
  const double paused = sim.time();
  run(sim, 0.02);
  EXPECT_DOUBLE_EQ(sim.time(), paused);  // retracing first
  run(sim, 2.0);
  EXPECT_GT(sim.time(), paused);
  run(sim, 5.0);
  EXPECT_EQ(sim.phase(), ExecutionPhase::kFinished);
  EXPECT_TRUE(sim.positions().isApprox(kGoal));
  EXPECT_FALSE(grasped.isApprox(kGoal));
}

TEST(BaxterSim, LetGoWithoutMovingPlaybackGoesOnAtOnce) {
  BaxterSim sim = makeSim();
  startAndGrasp(sim, makeScene());
  const double paused = sim.time();
  run(sim, 0.5);
  sim.release();
  EXPECT_EQ(sim.phase(), ExecutionPhase::kExecuting);
  run(sim, 0.1);
  EXPECT_GT(sim.time(), paused);
}

TEST(BaxterSim, AtRestTheWristMovesInZeroGAndNothingResumes) {
  BaxterSim sim = makeSim();
  const Eigen::VectorXd before = sim.positions();
  ASSERT_TRUE(sim.grasp().ok());
  EXPECT_EQ(sim.phase(), ExecutionPhase::kHeld);
  sim.setWrench(Eigen::Vector3d(0.0, 0.0, 8.0), Eigen::Vector3d::Zero());
  run(sim, 0.3);
  EXPECT_GT((sim.positions() - before).cwiseAbs().maxCoeff(), 1e-3);
  const Eigen::VectorXd moved = sim.positions();
  sim.release();
  EXPECT_EQ(sim.phase(), ExecutionPhase::kAborted);
  EXPECT_EQ(sim.positions(), moved);  // it stays where it was let go
}

TEST(BaxterSim, AStoppedPlaybackStaysInZeroGWhileHeldAndDoesNotResume) {
  BaxterSim sim = makeSim();
  ASSERT_TRUE(sim.execute(makeScene(), makeTrajectory(), 1.0).ok());
  run(sim, 0.5);
  sim.stop();
  EXPECT_EQ(sim.phase(), ExecutionPhase::kAborted);
  const Eigen::VectorXd stopped = sim.positions();
  run(sim, 0.5);
  EXPECT_EQ(sim.positions(), stopped);

  ASSERT_TRUE(sim.execute(makeScene(), makeTrajectory(), 1.0).ok());
  run(sim, 0.5);
  ASSERT_TRUE(sim.grasp().ok());
  sim.stop();  // the goal is cancelled while the person holds the wrist
  EXPECT_EQ(sim.phase(), ExecutionPhase::kHeld);
  sim.setWrench(Eigen::Vector3d(0.0, 0.0, 8.0), Eigen::Vector3d::Zero());
  run(sim, 0.3);
  const Eigen::VectorXd moved = sim.positions();
  sim.release();
  EXPECT_EQ(sim.phase(), ExecutionPhase::kAborted);
  EXPECT_EQ(sim.positions(), moved);
}

TEST(BaxterSim, BadRequestsChangeNothing) {
  BaxterSim sim = makeSim();
  const Scene scene = makeScene();
  ASSERT_TRUE(sim.execute(scene, makeTrajectory(), 1.0).ok());
  run(sim, 1.0);
  const double t = sim.time();
  Trajectory nan = makeTrajectory();
  nan.waypoints[2].positions[1] = std::nan("");
  EXPECT_EQ(sim.execute(scene, nan, 1.0).code, StatusCode::kNonFinite);
  Trajectory outside = makeTrajectory();
  outside.waypoints[2].positions[3] = 10.0;
  EXPECT_EQ(sim.execute(scene, outside, 1.0).code, StatusCode::kLimitsViolated);
  Trajectory wrong = makeTrajectory();
  wrong.joint_names[0] = "left_s0";
  EXPECT_EQ(sim.execute(scene, wrong, 1.0).code, StatusCode::kUnknownJoint);
  EXPECT_EQ(sim.execute(scene, makeTrajectory(1), 1.0).code, StatusCode::kWaypointCountMismatch);
  EXPECT_EQ(sim.execute(scene, makeTrajectory(), 0.0).code, StatusCode::kInvalidArgument);
  Scene other_frame = scene;
  other_frame.frame_id = "world";
  EXPECT_EQ(sim.execute(other_frame, makeTrajectory(), 1.0).code, StatusCode::kUnknownFrame);
  EXPECT_EQ(sim.phase(), ExecutionPhase::kExecuting);
  EXPECT_DOUBLE_EQ(sim.time(), t);
}

TEST(BaxterSim, SamplesJointsLinearlyInTime) {
  const Trajectory t = makeTrajectory();
  EXPECT_TRUE(sampleJoints(t, 0.2).isApprox(0.5 * (t.waypoints[0].positions + t.waypoints[1].positions)));
  EXPECT_TRUE(sampleJoints(t, -1.0).isApprox(kStart));
  EXPECT_TRUE(sampleJoints(t, 100.0).isApprox(kGoal));
  EXPECT_DOUBLE_EQ(waypointTime(t, 3), 1.2);
}

}  // namespace
}  // namespace sim
}  // namespace coactive
