<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- The headless demo: the grocery-checkout setup on the simulated Baxter, driven by a simulated person
       (demo_user_node) who sees what the marker server shows, clicks paths through InteractiveMarkerFeedback exactly
       as Rviz publishes it, and corrects waypoints by holding and pushing the simulated wrist (zero-G). The robot
       plays through executor_node and the FollowJointTrajectory action, as a real Baxter would; the executor
       records the push as the correction. Its judgement
       is coactive_sim's simulated expert. It works through the tasks until satisfied, writes results_dir, and the
       launch ends with it. `make demo` runs this with a fresh store and Rviz stills from an offscreen display. -->
  <arg name="rviz" default="false" doc="start Rviz (record config) on $DISPLAY, e.g. Xvfb for stills"/>
  <!-- Default tasks: ones whose sampled candidate sets hold a trajectory the person can accept (many sets of the
       grocery suite do not; see src/coactive_markers/README.md). -->
  <arg name="task" default="$(dirname)/../tasks/grocery/g02_eggs_checkout_a.yaml" doc="the first task file"/>
  <!-- The first task comes back at the end, with a fresh sample: the corrections the person made on it were kept by
       the learner and are offered again. -->
  <arg name="more_tasks" default="$(dirname)/../tasks/grocery/g15_metal_box_checkout_d.yaml $(dirname)/../tasks/grocery/g07_coffee_checkout_b.yaml $(arg task)"
       doc="space-separated task files that follow"/>
  <arg name="store_dir" default="/tmp/coactive_demo_store" doc="learner store; use a fresh directory per run"/>
  <arg name="results_dir" default="" doc="where progress.csv, summary.md and stills go; empty: nothing written"/>
  <arg name="screenshot_command" default="" doc="program and arguments (no shell) taking a still, {file} = the PNG path"/>
  <arg name="user_profile" default="careful" doc="coactive_sim user profile whose s* judges"/>
  <arg name="seed" default="1" doc="sampling and judgement seed"/>
  <arg name="max_feedbacks" default="10" doc="feedbacks per task before the person gives up"/>
  <arg name="browse_pages" default="3" doc="'show other paths' the person asks for per ranking when nothing looks better"/>
  <arg name="browse_before_correcting" default="false" doc="look at other paths before trying a zero-G push"/>
  <arg name="protocol" default="paper" doc="how the person judges: paper (any visible improvement) or jnd (by the just-noticeable difference 0.10, confirmed by a second look)"/>
  <arg name="num_candidates" default="40" doc="trajectories sampled per task"/>
  <arg name="robot_speed" default="2.0" doc="playback speed factor on the simulated Baxter"/>
  <arg name="required" default="true" doc="end the launch when the demo user is done"/>

  <include file="$(dirname)/grocery_baxter.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(dirname)/../rviz/record.rviz"/>
    <arg name="rviz_args" value="--fullscreen"/>
    <arg name="task" value="$(arg task)"/>
    <arg name="more_tasks" value="$(arg more_tasks)"/>
    <arg name="profile" value="demo_$(arg user_profile)@baxter"/>
    <arg name="store_dir" value="$(arg store_dir)"/>
    <arg name="num_candidates" value="$(arg num_candidates)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="robot_speed" value="$(arg robot_speed)"/>
  </include>
  <node pkg="coactive_demo" type="demo_user_node" name="demo_user" output="screen" required="$(arg required)">
    <param name="profile" value="$(arg user_profile)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="max_feedbacks" value="$(arg max_feedbacks)"/>
    <param name="browse_pages" value="$(arg browse_pages)"/>
    <param name="browse_before_correcting" value="$(arg browse_before_correcting)"/>
    <param name="protocol" value="$(arg protocol)"/>
    <param name="correction" value="zero_g"/>
    <param name="robot_namespace" value="coactive_executor"/>
    <param name="hand_namespace" value="baxter_sim"/>
    <param name="results_dir" value="$(arg results_dir)"/>
    <param name="screenshot_command" value="$(arg screenshot_command)"/>
    <param name="base_link" value="base"/>
    <param name="tip_link" value="right_gripper"/>
    <param name="title" value="coactive demo: grocery checkout on the simulated Baxter"/>
  </node>
</launch>
