<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- learner_node: /coactive_learner/rank, feedback, get_weights, set_weights, reset_weights, rollback_weights.
       Every accepted feedback is journaled durably in store_dir before it is answered. -->
  <arg name="store_dir" default="" doc="weight store directory; empty: $ROS_HOME/coactive_learner (~/.ros/coactive_learner)"/>
  <arg name="threads" default="4" doc="service threads"/>
  <arg name="respawn" default="false" doc="restart the node if it dies; it restores the last acknowledged weights"/>
  <arg name="output" default="screen"/>
  <node pkg="coactive_learner" type="learner_node" name="coactive_learner" output="$(arg output)"
        respawn="$(arg respawn)">
    <param name="store_dir" type="str" value="$(arg store_dir)"/>
    <param name="threads" type="int" value="$(arg threads)"/>
  </node>
</launch>
