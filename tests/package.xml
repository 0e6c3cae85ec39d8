<?xml version="1.0"?>
<package format="2">
  <name>coactive_tests</name>
  <version>0.1.0</version>
  <description>
    rostest integration tests that span the coactive packages: the learner node killed and restarted while a client
    streams feedback, concurrent clients, bad input, and the sample - rank - feedback loop with the planner.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>roscpp</build_depend>
  <build_depend>control_msgs</build_depend>
  <build_depend>coactive_msgs</build_depend>
  <build_depend>coactive_core</build_depend>
  <build_depend>coactive_ros</build_depend>
  <build_depend>coactive_planner</build_depend>
  <build_depend>coactive_learner</build_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>coactive_learner</test_depend>
  <test_depend>coactive_markers</test_depend>
  <test_depend>coactive_sim</test_depend>
  <test_depend>coactive_demo</test_depend>
  <test_depend>coactive_bringup</test_depend>
  <test_depend>robot_state_publisher</test_depend>
  <test_depend>rviz</test_depend>
  <test_depend>python3-pil</test_depend>
  <!-- the Python rostests: clients, the messages they publish and read, the launch check -->
  <test_depend>rospy</test_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>coactive_executor</test_depend>
  <test_depend>coactive_proposer</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>python3-rospkg</test_depend>
  <test_depend>coactive_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>visualization_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>
