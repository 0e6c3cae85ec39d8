<?xml version="1.0"?>
<package format="2">
  <name>coactive_learner</name>
  <version>0.1.0</version>
  <description>
    Trajectory features (phi_O, phi_E), the Trajectory Preference Perceptron and baseline rankers behind one Ranker
    interface, ranking metrics (nDCG, regret) and the weight store of the coactive stack, as ROS-free core libraries.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>coactive_core</depend>
  <depend>coactive_ros</depend>
  <depend>coactive_msgs</depend>
  <depend>roscpp</depend>
  <depend>eigen</depend>
  <depend>libfcl-dev</depend>
  <depend>libdlib-dev</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
