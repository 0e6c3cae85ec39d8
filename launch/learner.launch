<launch>
  <!-- Loopback by default: nodes advertise 127.0.0.1 and bind every socket to it unless ROS_IP is set (README,
       "Network exposure"; nodes of other packages run through coactive_ros's loopback_only). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- learner_node: /coactive_learner/rank, feedback, get_weights, set_weights, reset_weights, rollback_weights,
       get_kept_corrections.
       Every accepted feedback is journaled durably in store_dir before it is answered. -->
  <arg name="store_dir" default="" doc="weight store directory; empty: $ROS_HOME/coactive_learner (~/.ros/coactive_learner)"/>
  <arg name="threads" default="4" doc="service threads"/>
  <arg name="respawn" default="false" doc="restart the node if it dies; it restores the last acknowledged weights"/>
  <arg name="output" default="screen"/>
  <!-- Store upkeep and request limits (coactive_learner/names.h has every parameter and its range). -->
  <arg name="snapshot_every" default="100" doc="journal records between automatic snapshots"/>
  <arg name="max_feedback_bytes" default="4194304" doc="largest SubmitFeedback request; the journal keeps it whole"/>
  <arg name="max_request_bytes" default="134217728" doc="any bigger request is refused before it is decoded"/>
  <arg name="archive_max_journals" default="100" doc="archived journals kept (0: no limit)"/>
  <arg name="archive_max_megabytes" default="1024" doc="MiB of archived journals kept (0: no limit)"/>
  <arg name="request_id_window" default="1000" doc="feedback request ids remembered, so a retry learns once"/>
  <arg name="max_kept_per_task" default="4" doc="accepted corrections kept per profile and task, offered again (0: none)"/>
  <!-- The update rule (coactive_learner/tpp_variants.h): tpp, the paper's perceptron, or tpp_scaled, the same step in
       fixed feature units (results/eval/report.md compares them). The store's LEARNER file records which. -->
  <arg name="learner" default="tpp" doc="tpp or tpp_scaled"/>
  <arg name="feature_scales" default="$(find coactive_learner)/config/feature_scales.yaml"
       doc="YAML with feature_scales: [...] for tpp_scaled"/>
  <arg name="allow_learner_change" default="false"
       doc="continue a store whose weights were learned with another rule (its LEARNER record is rewritten)"/>
  <node pkg="coactive_learner" type="learner_node" name="coactive_learner" output="$(arg output)"
        respawn="$(arg respawn)">
    <param name="store_dir" type="str" value="$(arg store_dir)"/>
    <param name="threads" type="int" value="$(arg threads)"/>
    <param name="snapshot_every" type="int" value="$(arg snapshot_every)"/>
    <param name="max_feedback_bytes" type="int" value="$(arg max_feedback_bytes)"/>
    <param name="max_request_bytes" type="int" value="$(arg max_request_bytes)"/>
    <param name="archive_max_journals" type="int" value="$(arg archive_max_journals)"/>
    <param name="archive_max_megabytes" type="int" value="$(arg archive_max_megabytes)"/>
    <param name="request_id_window" type="int" value="$(arg request_id_window)"/>
    <param name="max_kept_per_task" type="int" value="$(arg max_kept_per_task)"/>
    <param name="learner" type="str" value="$(arg learner)"/>
    <param name="allow_learner_change" type="bool" value="$(arg allow_learner_change)"/>
    <rosparam if="$(eval learner == 'tpp_scaled')" command="load" file="$(arg feature_scales)"/>
  </node>
</launch>
