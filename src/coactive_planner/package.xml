<?xml version="1.0"?>
<package format="2">
  <name>coactive_planner</name>
  <version>0.1.0</version>
  <description>
    Robot model from URDF (FK, Jacobian, IK), FCL collision world and the OMPL trajectory sampler of the coactive
    stack (ROS-free core library on coactive_core), and planner_node serving them.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>coactive_core</depend>
  <depend>coactive_ros</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>coactive_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>eigen</depend>
  <depend>liburdfdom-dev</depend>
  <depend>ompl</depend>
  <depend>libfcl-dev</depend>
  <depend>assimp</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>kdl_parser</test_depend>
  <test_depend>liborocos-kdl-dev</test_depend>
</package>
