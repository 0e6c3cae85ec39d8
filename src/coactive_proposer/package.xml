<?xml version="1.0"?>
<package format="2">
  <name>coactive_proposer</name>
  <version>0.1.0</version>
  <description>
    Planning for the learned preferences: proposer_node improves the top candidates under a profile's learned score
    w . phi (the planner core's Planner::propose with the learner's features), so the robot shows what it now
    believes the person wants.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>coactive_core</depend>
  <depend>coactive_msgs</depend>
  <depend>coactive_ros</depend>
  <depend>coactive_planner</depend>
  <depend>coactive_learner</depend>
  <depend>roscpp</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
