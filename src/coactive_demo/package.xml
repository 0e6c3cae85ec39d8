<?xml version="1.0"?>
<package format="2">
  <name>coactive_demo</name>
  <version>0.1.0</version>
  <description>
    The demo of the coactive stack: a simulated person (coactive_sim's hidden expert) who looks at what the
    interactive-marker server shows, clicks paths and drags waypoints exactly as Rviz does, and pushes the simulated
    Baxter's wrist in zero-G, until satisfied with each task (demo_user_node, make demo); and the offscreen Rviz
    recordings (make record).
  </description>
  <maintainer email="dev@coactive.invalid">coactive developers</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>coactive_core</depend>
  <depend>coactive_ros</depend>
  <depend>coactive_msgs</depend>
  <depend>coactive_planner</depend>
  <depend>coactive_learner</depend>
  <depend>coactive_markers</depend>
  <depend>coactive_sim</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <!-- scripts/: make demo and make record (rospy clients, rosrun, offscreen Rviz, stills, films, plots) -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>xvfb</exec_depend>
  <exec_depend>ffmpeg</exec_depend>
  <exec_depend>imagemagick</exec_depend>
  <test_depend>rosunit</test_depend>
</package>
