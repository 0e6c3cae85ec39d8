<?xml version="1.0"?>
<package format="2">
  <name>coactive_markers</name>
  <version>0.1.0</version>
  <description>
    Interactive-marker server of the coactive stack (the paper's PR2 interface): the top three trajectories as
    red, green and blue paths with a "prefer this trajectory" menu (re-rank feedback), 6-DoF markers on the top
    trajectory's waypoints (interactive feedback), the scene coloured by attribute and the robot animating the
    top trajectory. ROS-light core (marker construction, feedback parsing, the interaction session) plus thin
    ROS wiring; it talks to the planner and the learner through coactive_ros's service client only.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>coactive_msgs</depend>
  <depend>coactive_core</depend>
  <depend>coactive_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>interactive_markers</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>liburdfdom-dev</depend>
  <depend>eigen</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
