<?xml version="1.0"?>
<package format="2">
  <name>coactive_ros</name>
  <version>0.1.0</version>
  <description>
    The thin ROS layer shared by the coactive nodes: conversions between coactive_msgs and the coactive_core model,
    typed and range-checked parameter readers, the node, service and topic names of the stack's interfaces, and one
    client library for the planner's and the learner's services.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>coactive_core</depend>
  <depend>coactive_msgs</depend>
  <depend>roscpp</depend>
  <depend>xmlrpcpp</depend>
  <depend>geometry_msgs</depend>
  <depend>trajectory_msgs</depend>
</package>
