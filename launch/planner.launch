<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- planner_node: /coactive_planner/sample_trajectories, complete_trajectory and correct_waypoint for the chain
       base_link -> tip_link of the robot in `urdf` (loaded as robot_description). -->
  <arg name="urdf" default="$(dirname)/../urdf/baxter.urdf" doc="URDF file of the robot"/>
  <arg name="base_link" default="base" doc="planning chain base (the scenes' frame_id)"/>
  <arg name="tip_link" default="right_gripper" doc="planning chain tip (the tool frame)"/>
  <arg name="limits_file" default="" doc="a robot config file (urdf/*_config.yaml) read on top of the robot_config parameters; empty: none"/>
  <arg name="drop_unloadable_meshes" default="false"
       doc="leave out (with a warning) collision meshes that cannot be loaded instead of refusing to start"/>
  <arg name="threads" default="2" doc="sampler worker threads"/>
  <arg name="max_count" default="200" doc="cap on trajectories per request"/>
  <arg name="output" default="screen"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="coactive_planner" type="planner_node" name="coactive_planner" output="$(arg output)" required="true">
    <param name="base_link" type="str" value="$(arg base_link)"/>
    <param name="tip_link" type="str" value="$(arg tip_link)"/>
    <param name="limits_file" type="str" value="$(arg limits_file)"/>
    <param name="drop_unloadable_meshes" type="bool" value="$(arg drop_unloadable_meshes)"/>
    <param name="threads" type="int" value="$(arg threads)"/>
    <param name="max_count" type="int" value="$(arg max_count)"/>
  </node>
</launch>
