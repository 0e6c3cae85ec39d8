<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- The simulated user study online (issue 12): planner_node, learner_node and proposer_node for one robot, and
       user_study_node, whose simulated users (coactive_sim profiles) each teach their own learner profile every task
       in `task_files` through those services, in the marker server's InteractionSession (no Rviz). It writes
       results_dir/study.csv and summary.md, and the launch ends with it. `make study` runs it for the grocery
       setting on Baxter (zero-G) and the household setting on the PR2 (interactive), as the paper's study did. -->
  <arg name="urdf" default="$(dirname)/../urdf/baxter.urdf" doc="URDF file of the robot"/>
  <arg name="base_link" default="base" doc="planning chain base (the scenes' frame_id)"/>
  <arg name="tip_link" default="right_gripper" doc="planning chain tip (the tool frame)"/>
  <arg name="config" default="$(dirname)/../urdf/baxter_config.yaml" doc="the robot config YAML"/>
  <arg name="task_files" default="$(dirname)/../tasks/grocery/g03_knife_checkout_a.yaml" doc="space-separated task files"/>
  <arg name="profiles" default="" doc="space-separated coactive_sim user profiles; empty: all five"/>
  <arg name="learner_suffix" default="@baxter" doc="learner profile of user p: study_p + this"/>
  <arg name="correction" default="zero_g" doc="zero_g (a push deforms the rest of the motion) or interactive"/>
  <arg name="results_dir" default="/tmp/coactive_user_study" doc="where study.csv and summary.md go (created)"/>
  <arg name="store_dir" default="/tmp/coactive_study_store" doc="learner store; use a fresh directory per run"/>
  <arg name="seed" default="1" doc="sampling, judgement and task-order seed"/>
  <arg name="num_candidates" default="80" doc="trajectories sampled per task"/>
  <arg name="max_feedbacks" default="20" doc="feedbacks per task before a user gives up"/>
  <arg name="propose_seeds" default="1" doc="candidates proposer_node improves after every feedback (0: none)"/>
  <arg name="propose_iterations" default="0" doc="STOMP iterations a proposal call shares out over its seeds (proposer_node ~iterations_per_call; 0: 10 per seed)"/>
  <arg name="refine_corrections" default="true" doc="after a correction, propose refinements of the person's corrections (false: from the robot's own candidates, as before)"/>
  <arg name="browse_pages" default="3" doc="'show other paths' a user asks for per ranking when nothing looks better"/>
  <arg name="browse_before_correcting" default="false" doc="look at other paths before trying a correction"/>
  <arg name="protocol" default="paper" doc="how a user judges: paper (any visible improvement) or jnd (by the just-noticeable difference 0.10, confirmed by a second look)"/>
  <arg name="title" default="coactive: simulated user study through the nodes" doc="heading of summary.md"/>
  <arg name="required" default="true" doc="end the launch when the study is done"/>

  <param name="robot_description" textfile="$(arg urdf)"/>
  <rosparam command="load" file="$(arg config)" ns="robot_config"/>
  <include file="$(dirname)/planner.launch">
    <arg name="urdf" value="$(arg urdf)"/>
    <arg name="base_link" value="$(arg base_link)"/>
    <arg name="tip_link" value="$(arg tip_link)"/>
    <arg name="output" value="log"/>
  </include>
  <include file="$(dirname)/learner.launch">
    <arg name="store_dir" value="$(arg store_dir)"/>
    <arg name="output" value="log"/>
  </include>
  <node pkg="coactive_proposer" type="proposer_node" name="coactive_proposer" output="log">
    <param name="base_link" value="$(arg base_link)"/>
    <param name="tip_link" value="$(arg tip_link)"/>
    <param name="iterations_per_call" value="$(arg propose_iterations)"/>
  </node>
  <node pkg="coactive_demo" type="user_study_node" name="user_study" output="screen" required="$(arg required)">
    <param name="task_files" value="$(arg task_files)"/>
    <param name="profiles" value="$(arg profiles)"/>
    <param name="learner_suffix" value="$(arg learner_suffix)"/>
    <param name="correction" value="$(arg correction)"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="num_candidates" value="$(arg num_candidates)"/>
    <param name="max_feedbacks" value="$(arg max_feedbacks)"/>
    <param name="propose_seeds" value="$(arg propose_seeds)"/>
    <param name="refine_corrections" value="$(arg refine_corrections)"/>
    <param name="browse_pages" value="$(arg browse_pages)"/>
    <param name="browse_before_correcting" value="$(arg browse_before_correcting)"/>
    <param name="protocol" value="$(arg protocol)"/>
    <param name="title" value="$(arg title)"/>
    <param name="base_link" value="$(arg base_link)"/>
    <param name="tip_link" value="$(arg tip_link)"/>
  </node>
</launch>
