<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- Grocery-checkout setting on Baxter: the planner, the learner, the interactive-marker server (re-rank: right-click
       a green or blue path, "prefer this trajectory") and the simulated Baxter playing the top trajectory (zero-G:
       hold the wrist on ~grasp or press the Rviz cuff marker, push it with ~wrist_wrench or drag the cuff, let go). -->
  <arg name="rviz" default="true" doc="start Rviz with the interactive config"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/interactive.rviz" doc="Rviz config"/>
  <arg name="rviz_args" default="" doc="extra Rviz arguments, e.g. --fullscreen for offscreen recording"/>
  <arg name="task" default="$(dirname)/../tasks/grocery/g03_knife_checkout_a.yaml" doc="the first task file"/>
  <arg name="more_tasks" default="$(dirname)/../tasks/grocery/g02_eggs_checkout_a.yaml $(dirname)/../tasks/grocery/g04_cup_checkout_a.yaml"
       doc="space-separated task files that follow on 'next task'"/>
  <arg name="profile" default="user@baxter" doc="learner profile (a user on a robot)"/>
  <arg name="store_dir" default="" doc="learner weight store directory; empty: the learner's default"/>
  <arg name="num_candidates" default="60" doc="trajectories sampled per task"/>
  <arg name="seed" default="1" doc="sampling seed; task k uses seed + k"/>
  <arg name="robot_speed" default="1.0" doc="playback speed factor on the simulated Baxter"/>
  <arg name="urdf" default="$(dirname)/../urdf/baxter.urdf" doc="robot model"/>
  <arg name="config" default="$(dirname)/../urdf/baxter_config.yaml" doc="the robot config (limits, arm links, ...)"/>

  <!-- launch/robot.launch with Baxter's chain and config, and the simulated Baxter. -->
  <include file="$(dirname)/robot.launch">
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="base_link" value="base"/>
    <arg name="tip_link" value="right_gripper"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="simulated_baxter" value="true"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
    <arg name="rviz_args" value="$(arg rviz_args)"/>
    <arg name="task" value="$(arg task)"/>
    <arg name="more_tasks" value="$(arg more_tasks)"/>
    <arg name="profile" value="$(arg profile)"/>
    <arg name="store_dir" value="$(arg store_dir)"/>
    <arg name="num_candidates" value="$(arg num_candidates)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="robot_speed" value="$(arg robot_speed)"/>
  </include>
</launch>
