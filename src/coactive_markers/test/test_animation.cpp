// Trajectory playback for display: interpolation in time, looping, and the joints outside the trajectory.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include "coactive_core/testing.h"
#include "coactive_markers/animation.h"

namespace coactive {
namespace markers {
namespace {

TEST(Animation, InterpolatesBetweenWaypointsAndClamps) {
  Trajectory t = testing::makeTrajectory("a", 5, 0.2);
  EXPECT_DOUBLE_EQ(playbackDuration(t), 2.0);
  EXPECT_TRUE(sampleTrajectory(t, 1.0).positions.isApprox(t.waypoints[2].positions));
  EXPECT_TRUE(
      sampleTrajectory(t, 0.25).positions.isApprox(0.5 * (t.waypoints[0].positions + t.waypoints[1].positions)));
  EXPECT_TRUE(sampleTrajectory(t, -3.0).positions.isApprox(t.waypoints[0].positions));
  EXPECT_TRUE(sampleTrajectory(t, 99.0).positions.isApprox(t.waypoints[4].positions));
  EXPECT_TRUE(sampleTrajectory(t, 1.25).object.translation().isApprox(
      0.5 * (t.waypoints[2].object.translation() + t.waypoints[3].object.translation())));
}

TEST(Animation, SlerpsTheObjectOrientation) {
  Trajectory t = testing::makeTrajectory("a", 2, 0.0);
  t.waypoints[1].object.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::AngleAxisd mid(sampleTrajectory(t, 0.25).object.rotation());
  EXPECT_NEAR(mid.angle(), M_PI / 4, 1e-9);
}

TEST(Animation, UntimedTrajectoryPlaysAtATenthPerWaypoint) {
  Trajectory t = testing::makeTrajectory("a", 4, 0.1);
  for (auto& w : t.waypoints) w.time = 0.0;
  EXPECT_NEAR(playbackDuration(t), 0.3, 1e-12);
  EXPECT_TRUE(sampleTrajectory(t, 0.1).positions.isApprox(t.waypoints[1].positions));
}

TEST(Animation, LoopsWithAPauseAtTheEnd) {
  EXPECT_DOUBLE_EQ(loopedTime(0.5, 2.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(loopedTime(2.5, 2.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(loopedTime(3.5, 2.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(loopedTime(-1.0, 2.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(loopedTime(5.0, 0.0, 0.0), 0.0);
}

TEST(Animation, HeldJointsAreTheOtherMovableJoints) {
  const char* urdf = R"(<robot name="r">
    <link name="base"/><link name="l1"/><link name="l2"/><link name="head"/><link name="finger"/><link name="f2"/>
    <link name="cam"/>
    <joint name="j0" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j1" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="head_pan" type="revolute"><parent link="base"/><child link="head"/><axis xyz="0 0 1"/>
      <limit lower="0.2" upper="1" effort="1" velocity="1"/></joint>
    <joint name="gripper" type="prismatic"><parent link="l2"/><child link="finger"/><axis xyz="1 0 0"/>
      <limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
    <joint name="gripper_mimic" type="prismatic"><parent link="l2"/><child link="f2"/><axis xyz="1 0 0"/>
      <limit lower="0" upper="0.04" effort="1" velocity="1"/><mimic joint="gripper"/></joint>
    <joint name="cam_fixed" type="fixed"><parent link="head"/><child link="cam"/></joint>
  </robot>)";
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf);
  ASSERT_TRUE(model);
  const auto held = heldJointPositions(*model, {"j0", "j1"}, {{"gripper", 0.03}});
  ASSERT_EQ(held.size(), 2u);
  EXPECT_EQ(held[0].first, "gripper");
  EXPECT_DOUBLE_EQ(held[0].second, 0.03);
  EXPECT_EQ(held[1].first, "head_pan");
  EXPECT_DOUBLE_EQ(held[1].second, 0.2);  // 0 clamped into [0.2, 1]
}

}  // namespace
}  // namespace markers
}  // namespace coactive
