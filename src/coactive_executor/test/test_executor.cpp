// The executor's ROS-free part: settings checks, the joint-name mapping against the controller's joints, and speed
// scaling that keeps velocities and accelerations consistent with the timing.
#include <gtest/gtest.h>

#include "coactive_executor/executor.h"

namespace coactive {
namespace {

TEST(ExecutorSettings, InvalidValuesNameTheField) {
  ExecutorSettings s;
  EXPECT_TRUE(s.validate().ok());
  s.controller_joints = {"a", "b", "a"};
  EXPECT_NE(s.validate().message.find("twice"), std::string::npos);
  s.controller_joints = {"a", "b"};
  s.goal_tolerance = {{"c", 0.1}};
  EXPECT_NE(s.validate().message.find("goal_tolerance.c"), std::string::npos);
  s.goal_tolerance = {{"a", -0.1}};
  EXPECT_FALSE(s.validate().ok());
  s.goal_tolerance.clear();
  s.action.clear();
  EXPECT_NE(s.validate().message.find("action"), std::string::npos);
}

TEST(ExecutorSettings, JointNamesAreMappedAndMustMatchTheController) {
  ExecutorSettings s;
  s.joint_name_map = {{"s0", "right_s0"}, {"s1", "right_s1"}};
  s.controller_joints = {"right_s1", "right_s0"};
  Result<std::vector<std::string>> names = controllerJointNames({"s0", "s1"}, s);
  ASSERT_TRUE(names.ok()) << names.status().toString();
  EXPECT_EQ(names.value(), (std::vector<std::string>{"right_s0", "right_s1"}));
  const Status unknown = controllerJointNames({"s0", "e0"}, s).status();
  EXPECT_EQ(unknown.code, StatusCode::kUnknownJoint);
  EXPECT_NE(unknown.message.find("'e0'"), std::string::npos);
  const Status missing = controllerJointNames({"s0"}, s).status();
  EXPECT_EQ(missing.code, StatusCode::kWrongJointCount);
  EXPECT_NE(missing.message.find("right_s1"), std::string::npos);
  s.controller_joints.clear();  // no list: whatever the trajectory names, mapped
  EXPECT_EQ(controllerJointNames({"s1", "w0"}, s).value(), (std::vector<std::string>{"right_s1", "w0"}));
}

TEST(ExecutorSettings, SpeedScalesTimesVelocitiesAndAccelerationsConsistently) {
  Trajectory t;
  t.id = "t";
  t.joint_names = {"a"};
  for (int i = 0; i < 3; ++i) {
    Waypoint w;
    w.time = i * 1.0;
    w.positions = Eigen::VectorXd::Constant(1, 0.1 * i);
    w.velocities = Eigen::VectorXd::Constant(1, 0.1);
    w.accelerations = Eigen::VectorXd::Constant(1, 0.2);
    t.waypoints.push_back(w);
  }
  Result<Trajectory> fast = scaledForSpeed(t, 2.0);
  ASSERT_TRUE(fast.ok());
  EXPECT_DOUBLE_EQ(fast->waypoints[2].time, 1.0);
  EXPECT_DOUBLE_EQ(fast->waypoints[1].velocities[0], 0.2);
  EXPECT_DOUBLE_EQ(fast->waypoints[1].accelerations[0], 0.8);
  EXPECT_EQ(fast->waypoints[1].positions, t.waypoints[1].positions);
  EXPECT_DOUBLE_EQ(scaledForSpeed(t, 0.0)->waypoints[2].time, 2.0) << "0 means 1";
  EXPECT_FALSE(scaledForSpeed(t, 11.0).ok());
  EXPECT_FALSE(scaledForSpeed(t, -1.0).ok());
  Trajectory untimed = t;
  for (Waypoint& w : untimed.waypoints) w.time = 0.0;
  EXPECT_EQ(scaledForSpeed(untimed, 1.0).status().code, StatusCode::kInvalidTrajectory);
}

}  // namespace
}  // namespace coactive
