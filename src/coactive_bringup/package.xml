<?xml version="1.0"?>
<package format="2">
  <name>coactive_bringup</name>
  <version>0.1.0</version>
  <description>
    The robot setups of coactive as ROS users reach them: the launch files (planner, learner, grocery_baxter,
    household_pr2, demo, record), the robot descriptions and their limits, the Rviz configurations and the task files.
    They live in the repository's top-level launch/, urdf/, rviz/ and tasks/ (linked here) and are installed into
    this package's share directory, so `roslaunch coactive_bringup demo.launch` works from the devel and the install
    space. Also the `coactive` Python package: task files as coactive_msgs/Scene messages and thin clients of the
    planner and learner services, with a worked example (scripts/coactive_example.py).
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <exec_depend>coactive_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>shape_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>coactive_planner</exec_depend>
  <exec_depend>coactive_learner</exec_depend>
  <exec_depend>coactive_markers</exec_depend>
  <exec_depend>coactive_sim</exec_depend>
  <exec_depend>coactive_demo</exec_depend>
  <exec_depend>coactive_executor</exec_depend>
  <exec_depend>coactive_proposer</exec_depend>
  <exec_depend>coactive_ros</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>roslaunch</exec_depend>
</package>
