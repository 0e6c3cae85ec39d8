<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- make record: the grocery setup on the simulated Baxter with Rviz (record config) on $DISPLAY (an Xvfb display),
       one task, a fresh store; run_record.py films the top trajectory before and after a simulated person trains it. -->
  <arg name="task" default="$(dirname)/../tasks/grocery/g03_knife_checkout_a.yaml" doc="the task to film"/>
  <arg name="store_dir" default="" doc="learner store directory (run_record.py passes a fresh one); empty: the learner's default"/>
  <arg name="rviz" default="true" doc="start Rviz (record config) on $DISPLAY"/>
  <include file="$(dirname)/grocery_baxter.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(dirname)/../rviz/record.rviz"/>
    <arg name="rviz_args" value="--fullscreen"/>
    <arg name="task" value="$(arg task)"/>
    <arg name="more_tasks" value=""/>
    <arg name="profile" value="record@baxter"/>
    <arg name="store_dir" value="$(arg store_dir)"/>
    <arg name="num_candidates" value="40"/>
    <arg name="robot_speed" value="1.0"/>
  </include>
</launch>
