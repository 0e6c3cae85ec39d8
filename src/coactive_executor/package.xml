<?xml version="1.0"?>
<package format="2">
  <name>coactive_executor</name>
  <version>0.1.0</version>
  <description>
    executor_node: executes the trajectory a person accepted on a real or simulated arm through its
    control_msgs/FollowJointTrajectory action server (Baxter's joint trajectory action server, PR2's arm controllers,
    ros_control's joint_trajectory_controller, the simulated Baxter's), serving the stack's execute_trajectory /
    state interface, with the joint-name mapping and tolerances from the robot config, and records physical
    corrections while a held signal is true.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>coactive_core</depend>
  <depend>coactive_msgs</depend>
  <depend>coactive_ros</depend>
  <depend>coactive_planner</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>control_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>trajectory_msgs</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
