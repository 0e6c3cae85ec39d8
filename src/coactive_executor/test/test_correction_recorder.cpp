// Demonstrations as corrections: the demonstrated stretch lands on the waypoints it corresponds to, ends where the
// person let go, never moves the goal or the waypoints already passed; too small or malformed demonstrations are
// refused by reason.
#include <gtest/gtest.h>

#include "coactive_executor/correction_recorder.h"

namespace coactive {
namespace {

/// 11 waypoints, 0.1 s apart, joint 0 going 0 -> 1 rad, joint 1 at 0.
Trajectory shown() {
  Trajectory t;
  t.id = "shown";
  t.joint_names = {"a", "b"};
  for (int i = 0; i <= 10; ++i) {
    Waypoint w;
    w.time = 0.1 * i;
    w.positions = Eigen::Vector2d(0.1 * i, 0.0);
    t.waypoints.push_back(w);
  }
  return t;
}

/// Taken at joint 0 = 0.35 and pushed along joint 1 by `push` while it goes on to 0.35 + `forward`.
std::vector<Eigen::VectorXd> push(double forward, double push, int samples = 20) {
  std::vector<Eigen::VectorXd> path;
  for (int i = 0; i <= samples; ++i) {
    const double f = static_cast<double>(i) / samples;
    path.push_back(Eigen::Vector2d(0.35 + forward * f, push * f));
  }
  return path;
}

TEST(DemonstratedCorrection, TheStretchLandsOnTheWaypointsItCorrespondsTo) {
  const Result<DemonstratedCorrection> c = demonstratedCorrection(shown(), 0.35, push(0.3, 0.0));
  ASSERT_TRUE(c.ok()) << c.status().toString();
  // Taken between waypoints 3 and 4: the stretch starts at 4, the span at 3 (passed), and runs to the goal.
  EXPECT_EQ(c->request.span_begin, 3u);
  EXPECT_EQ(c->request.span_end, 10u);
  ASSERT_EQ(c->request.targets.size(), 3u);  // 0.3 rad of demonstration covers waypoints 4, 5, 6
  for (std::size_t i = 0; i < c->request.targets.size(); ++i) {
    const WaypointTarget& target = c->request.targets[i];
    EXPECT_EQ(target.waypoint, 4 + i);
    EXPECT_EQ(target.mode, WaypointTarget::Mode::kJointPositions);
    EXPECT_NEAR(target.joint_positions[0], 0.35 + 0.1 * static_cast<double>(i + 1), 1e-12);
  }
  EXPECT_EQ(c->request.targets.back().joint_positions, push(0.3, 0.0).back());
  EXPECT_EQ(c->continue_from, 6u);
  EXPECT_TRUE(c->request.stop_at_contact) << "a pushed arm stops where it meets something";
}

TEST(DemonstratedCorrection, APushAsideKeepsItsShapeAndEndsWhereTheArmWasLetGo) {
  const std::vector<Eigen::VectorXd> demo = push(0.2, 0.3);
  const Result<DemonstratedCorrection> c = demonstratedCorrection(shown(), 0.35, demo);
  ASSERT_TRUE(c.ok()) << c.status().toString();
  ASSERT_GE(c->request.targets.size(), 2u);
  double last_push = 0.0;
  for (const WaypointTarget& target : c->request.targets) {
    EXPECT_GT(target.joint_positions[1], last_push);  // the push grows along the stretch
    last_push = target.joint_positions[1];
  }
  EXPECT_EQ(c->request.targets.back().joint_positions, demo.back());
}

// With the wrist's forward kinematics the stretch is read by where the wrist went, not how far the joints turned:
// here joint 1 swings 1 rad at the start of the push without moving the wrist (an elbow), then joint 0 carries the
// wrist on by 0.3. By joint-space length the first two waypoints would both land inside the swing.
TEST(DemonstratedCorrection, WithTheWristTheStretchFollowsWhereTheWristWent) {
  Trajectory t = shown();
  for (Waypoint& w : t.waypoints) w.tool.translation() = Eigen::Vector3d(w.positions[0], 0.0, 0.0);
  std::vector<Eigen::VectorXd> demo;
  for (int i = 0; i <= 20; ++i) demo.push_back(Eigen::Vector2d(0.35, 0.05 * i));        // the swing
  for (int i = 1; i <= 30; ++i) demo.push_back(Eigen::Vector2d(0.35 + 0.01 * i, 1.0));  // the wrist moves on
  const WristPosition wrist = [](const Eigen::VectorXd& q) { return Eigen::Vector3d(q[0], 0.0, 0.0); };
  const Result<DemonstratedCorrection> by_wrist = demonstratedCorrection(t, 0.35, demo, 1e-3, wrist);
  const Result<DemonstratedCorrection> by_joints = demonstratedCorrection(t, 0.35, demo);
  ASSERT_TRUE(by_wrist.ok() && by_joints.ok());
  ASSERT_EQ(by_wrist->request.targets.size(), 3u);  // released at 0.65: waypoints 4, 5, 6 (0.4, 0.5, 0.6)
  // Let go 0.05 beyond waypoint 6: the stretch carried 0.05 on, so waypoints 4 and 5 at 0.45 and 0.55, both after
  // the swing.
  EXPECT_NEAR(by_wrist->request.targets[0].joint_positions[0], 0.45, 1e-9);
  EXPECT_NEAR(by_wrist->request.targets[1].joint_positions[0], 0.55, 1e-9);
  EXPECT_NEAR(by_wrist->request.targets[0].joint_positions[1], 1.0, 1e-9);
  EXPECT_EQ(by_wrist->request.targets[2].joint_positions, demo.back());
  // By joint length (1.3 rad in all, a third at 0.433) waypoint 4 sits inside the swing, the wrist not yet moved.
  EXPECT_NEAR(by_joints->request.targets[0].joint_positions[0], 0.35, 1e-9);
}

// A person takes the wrist, steps it aside (0.3 across the path) and leads it along the path at that offset, as round
// an obstacle. Read by the wrist, every waypoint of the stretch lies on the led part at the offset, where the shown
// one lies along the path. By joint length (or by the share of the wrist's travel) waypoint 4 would land in the step
// aside, half-way out.
TEST(DemonstratedCorrection, WithTheWristAStepAsideThenAlongIsReadAsTheStretchCarriedAside) {
  Trajectory t = shown();
  for (Waypoint& w : t.waypoints) w.tool.translation() = Eigen::Vector3d(w.positions[0], 0.0, 0.0);
  std::vector<Eigen::VectorXd> demo;
  for (int i = 0; i <= 15; ++i) demo.push_back(Eigen::Vector2d(0.35, 0.02 * i));        // aside
  for (int i = 1; i <= 25; ++i) demo.push_back(Eigen::Vector2d(0.35 + 0.01 * i, 0.3));  // along, 0.3 aside
  const WristPosition wrist = [](const Eigen::VectorXd& q) { return Eigen::Vector3d(q[0], q[1], 0.0); };
  const Result<DemonstratedCorrection> c = demonstratedCorrection(t, 0.35, demo, 1e-3, wrist);
  const Result<DemonstratedCorrection> by_joints = demonstratedCorrection(t, 0.35, demo);
  ASSERT_TRUE(c.ok() && by_joints.ok()) << c.status().toString();
  // Let go at (0.6, 0.3): beside waypoint 6, the nearest by the wrist.
  ASSERT_EQ(c->request.targets.size(), 3u);
  EXPECT_EQ(c->continue_from, 6u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(c->request.targets[i].joint_positions[0], 0.4 + 0.1 * static_cast<double>(i), 1e-9) << i;
    EXPECT_NEAR(c->request.targets[i].joint_positions[1], 0.3, 1e-9) << i;
  }
  EXPECT_EQ(c->request.targets[2].joint_positions, demo.back());
  EXPECT_LT(by_joints->request.targets[0].joint_positions[1], 0.29);
}

TEST(DemonstratedCorrection, TheGoalAndTheStartAreNeverTargets) {
  const Result<DemonstratedCorrection> late = demonstratedCorrection(shown(), 0.95, push(3.0, 0.5));
  ASSERT_TRUE(late.ok()) << late.status().toString();
  for (const WaypointTarget& target : late->request.targets) {
    EXPECT_GE(target.waypoint, 1u);
    EXPECT_LE(target.waypoint, 9u);
  }
  const Result<DemonstratedCorrection> early = demonstratedCorrection(shown(), 0.0, push(0.05, 0.2));
  ASSERT_TRUE(early.ok());
  EXPECT_EQ(early->request.targets.front().waypoint, 1u);
  EXPECT_EQ(early->request.span_begin, 0u);
}

TEST(DemonstratedCorrection, TooLittleOrMalformedIsRefusedByReason) {
  const Status still = demonstratedCorrection(shown(), 0.35, push(0.0005, 0.0)).status();
  EXPECT_EQ(still.code, StatusCode::kInvalidArgument);
  EXPECT_NE(still.message.find("moved less"), std::string::npos) << still.message;
  EXPECT_FALSE(demonstratedCorrection(shown(), 0.35, {Eigen::Vector2d(0.3, 0.0)}).ok());
  std::vector<Eigen::VectorXd> wrong = push(0.3, 0.0);
  wrong[3] = Eigen::Vector3d(0.0, 0.0, 0.0);
  EXPECT_FALSE(demonstratedCorrection(shown(), 0.35, wrong).ok());
  Trajectory two = shown();
  two.waypoints.resize(2);
  EXPECT_FALSE(demonstratedCorrection(two, 0.0, push(0.3, 0.0)).ok());
}

TEST(CorrectionRecorder, RecordsOnlyWhileHeldAndDropsStandstill) {
  CorrectionRecorder recorder;
  recorder.add(Eigen::Vector2d(9.0, 9.0));  // not recording: ignored
  recorder.begin(shown(), 0.35, Eigen::Vector2d(0.35, 0.0));
  EXPECT_TRUE(recorder.recording());
  for (const Eigen::VectorXd& q : push(0.3, 0.1)) {
    recorder.add(q);
    recorder.add(q);  // a repeated joint state adds nothing
  }
  EXPECT_EQ(recorder.demonstration().size(), push(0.3, 0.1).size());
  const Result<DemonstratedCorrection> c = recorder.finish();
  EXPECT_FALSE(recorder.recording());
  ASSERT_TRUE(c.ok()) << c.status().toString();
  EXPECT_EQ(c->request.targets.back().joint_positions, push(0.3, 0.1).back());
}

}  // namespace
}  // namespace coactive
