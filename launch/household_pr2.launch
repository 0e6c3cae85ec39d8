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
  <arg name="config" default="$(dirname)/../urdf/pr2_config.yaml" doc="the robot config (limits, arm links, ...)"/>

  <!-- launch/robot.launch with the PR2 arm's chain and config. -->
  <include file="$(dirname)/robot.launch">
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="base_link" value="base_link"/>
    <arg name="tip_link" value="r_gripper_tool_frame"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
    <arg name="rviz_args" value="$(arg rviz_args)"/>
    <arg name="task" value="$(arg task)"/>
    <arg name="more_tasks" value="$(arg more_tasks)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="store_dir" value="$(arg store_dir)"/>
    <arg name="num_candidates" value="$(arg num_candidates)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
</launch>
