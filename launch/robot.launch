<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- Any robot: the planner, the learner, the interactive-marker server (re-rank: right-click a green or blue path,
       "prefer this trajectory"; interactive: drag a waypoint marker, "submit correction"), robot_state_publisher and
       Rviz, for the chain base_link -> tip_link of `urdf`. Everything robot-specific is in `config`, a YAML loaded
       as the global robot_config parameters (keys: acceleration_limits, velocity_limits, other_joint_positions,
       arm_links, rviz_fixed_frame; coactive_planner/robot_model.h, loadRobotConfig): every node that models the
       robot reads it. grocery_baxter.launch and household_pr2.launch are this file with their robot's arguments. -->
  <!-- The defaults are our Baxter's right arm, so that the file also runs (and is checked) on its own. -->
  <arg name="urdf" default="$(dirname)/../urdf/baxter.urdf" doc="URDF file of the robot"/>
  <arg name="base_link" default="base" doc="planning chain base (the scenes' frame_id)"/>
  <arg name="tip_link" default="right_gripper" doc="planning chain tip (the tool frame)"/>
  <arg name="config" default="$(dirname)/../urdf/baxter_config.yaml" doc="the robot config YAML"/>
  <arg name="fixed_frame" default="$(arg base_link)"
       doc="Rviz fixed frame (a launch file cannot read it from the config: pass the config's rviz_fixed_frame)"/>
  <arg name="simulated_baxter" default="false"
       doc="start the simulated Baxter (baxter_sim): the robot behind the FollowJointTrajectory action, with zero-G"/>
  <arg name="execute" default="$(arg simulated_baxter)"
       doc="start executor_node: the top trajectory plays on the robot through the config's FollowJointTrajectory
            action (the simulated Baxter, or a real robot serving that action), and holding it records a correction"/>
  <arg name="held_topic" default="/baxter_sim/cuff_held"
       doc="std_msgs/Bool, true while a person holds the arm (the simulated cuff; on a real robot a cuff, a pedal)"/>
  <arg name="joint_states_topic" default="/joint_states" doc="the arm's sensor_msgs/JointState"/>
  <arg name="propose" default="true"
       doc="start proposer_node: after each feedback the top sampled candidate is improved under the learned score and
            shown beside it (one proposal among the three shown paths keeps them diverse)"/>
  <arg name="rviz" default="true" doc="start Rviz"/>
  <arg name="rviz_config" default="$(dirname)/../rviz/interactive.rviz" doc="Rviz config"/>
  <arg name="rviz_args" default="" doc="extra Rviz arguments, e.g. --fullscreen for offscreen recording"/>
  <arg name="task" default="$(dirname)/../tasks/grocery/g03_knife_checkout_a.yaml" doc="the first task file"/>
  <arg name="more_tasks" default="" doc="space-separated task files that follow on 'next task'"/>
  <arg name="profile" default="user" doc="learner profile (a user on a robot, e.g. alice@baxter)"/>
  <arg name="store_dir" default="" doc="learner weight store directory; empty: the learner's default"/>
  <arg name="learner" default="tpp" doc="the learner's update rule: tpp or tpp_scaled"/>
  <arg name="num_candidates" default="60" doc="trajectories sampled per task"/>
  <arg name="seed" default="1" doc="sampling seed; task k uses seed + k"/>
  <arg name="robot_speed" default="1.0" doc="playback speed factor on the robot"/>
  <arg name="drop_unloadable_meshes" default="false" doc="leave out collision meshes that cannot be loaded"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <rosparam command="load" file="$(arg config)" ns="robot_config"/>
  <include file="$(dirname)/planner.launch">
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="base_link" value="$(arg base_link)"/>
    <arg name="tip_link" value="$(arg tip_link)"/>
    <arg name="drop_unloadable_meshes" value="$(arg drop_unloadable_meshes)"/>
  </include>
  <include file="$(dirname)/learner.launch">
    <arg name="store_dir" value="$(arg store_dir)"/>
    <arg name="learner" value="$(arg learner)"/>
  </include>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"
        launch-prefix="$(find coactive_ros)/scripts/loopback_only"/>
  <node if="$(arg simulated_baxter)" pkg="coactive_sim" type="baxter_sim_node" name="baxter_sim" output="screen">
    <param name="base_link" value="$(arg base_link)"/>
    <param name="tip_link" value="$(arg tip_link)"/>
  </node>
  <node if="$(arg propose)" pkg="coactive_proposer" type="proposer_node" name="coactive_proposer" output="screen">
    <param name="base_link" value="$(arg base_link)"/>
    <param name="tip_link" value="$(arg tip_link)"/>
    <param name="drop_unloadable_meshes" type="bool" value="$(arg drop_unloadable_meshes)"/>
  </node>
  <node if="$(arg execute)" pkg="coactive_executor" type="executor_node" name="coactive_executor" output="screen">
    <param name="base_link" value="$(arg base_link)"/>
    <param name="tip_link" value="$(arg tip_link)"/>
    <param name="held_topic" value="$(arg held_topic)"/>
    <param name="joint_states_topic" value="$(arg joint_states_topic)"/>
  </node>
  <node pkg="coactive_markers" type="marker_server_node" name="coactive_markers" output="screen">
    <param name="task_files" value="$(arg task) $(arg more_tasks)"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="num_candidates" value="$(arg num_candidates)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="base_link" value="$(arg base_link)"/>
    <param if="$(arg propose)" name="propose_seeds" value="1"/>
    <param if="$(arg execute)" name="animate" value="false"/>
    <param if="$(arg execute)" name="robot_namespace" value="coactive_executor"/>
    <param if="$(arg execute)" name="robot_speed" value="$(arg robot_speed)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(arg rviz_config) -f $(arg fixed_frame) $(arg rviz_args)"
        launch-prefix="$(find coactive_ros)/scripts/loopback_only"/>
</launch>
