<?xml version="1.0"?>
<package format="2">
  <name>coactive_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the coactive stack: scenes, annotated trajectories, planner and learner services.</description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>geometry_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
