<?xml version="1.0"?>
<package format="2">
  <name>coactive_sim</name>
  <version>0.1.0</version>
  <description>
    Simulated users of the coactive stack (a hidden expert score s* written independently of the learner's
    features, Likert labels, noisy re-rank and waypoint-correction feedback) and the experiment harness that
    reproduces the paper's evaluation.
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>coactive_core</depend>
  <depend>coactive_ros</depend>
  <depend>coactive_planner</depend>
  <depend>coactive_learner</depend>
  <depend>yaml-cpp</depend>
  <depend>eigen</depend>
  <depend>roscpp</depend>
  <depend>coactive_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>interactive_markers</depend>
  <depend>actionlib</depend>
  <depend>control_msgs</depend>
  <depend>roslib</depend>
  <exec_depend>python3-matplotlib</exec_depend>  <!-- scripts/plot_eval.py (make eval) -->
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
</package>
