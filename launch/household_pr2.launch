<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- Household setting on the PR2 arm (the paper's Rviz interface, Figs. 3 and 4): the planner, the learner, the
       interactive-marker server and robot_state_publisher animating the top trajectory. Feedback: re-rank (right-click
       a green or blue path, "prefer this trajectory") and interactive (drag a waypoint marker, "submit correction"). -->
  <arg name="rviz" default="true" doc="start Rviz with the interactive config"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/interactive_pr2.rviz" doc="Rviz config"/>
  <arg name="rviz_args" default="" doc="extra Rviz arguments, e.g. --fullscreen for offscreen recording"/>
  <arg name="task" default="$(dirname)/../tasks/household/h10_bowl_kitchen.yaml" doc="the first task file"/>
  <arg name="more_tasks" default="$(dirname)/../tasks/household/h05_eggs_kitchen.yaml $(dirname)/../tasks/household/h08_knife_kitchen.yaml"
       doc="space-separated task files that follow on 'next task'"/>
  <arg name="profile" default="user@pr2" doc="learner profile (a user on a robot)"/>
  <arg name="store_dir" default="" doc="learner weight store directory; empty: the learner's default"/>
  <arg name="num_candidates" default="60" doc="trajectories sampled per task"/>
  <arg name="seed" default="1" doc="sampling seed; task k uses seed + k"/>
  <arg name="urdf" default="$(dirname)/../urdf/pr2.urdf" doc="robot model"/>
  <arg name="limits_file" default="$(dirname)/../urdf/pr2_limits.yaml" doc="the robot's acceleration limits"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <include file="$(dirname)/planner.launch">
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="limits_file" value="$(arg limits_file)"/>
    <arg name="base_link" value="base_link"/>
    <arg name="tip_link" value="r_gripper_tool_frame"/>
  </include>
  <include file="$(dirname)/learner.launch">
    <arg name="store_dir" value="$(arg store_dir)"/>
  </include>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"
        launch-prefix="$(find coactive_ros)/scripts/loopback_only"/>
  <node pkg="coactive_markers" type="marker_server_node" name="coactive_markers" output="screen">
    <param name="task_files" value="$(arg task) $(arg more_tasks)"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="num_candidates" value="$(arg num_candidates)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config) -f base_link $(arg rviz_args)"
        launch-prefix="$(find coactive_ros)/scripts/loopback_only"/>
</launch>
