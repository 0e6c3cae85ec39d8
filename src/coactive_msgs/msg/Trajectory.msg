# A candidate arm trajectory with the forward-kinematics annotations the learner needs.
# All per-waypoint arrays have one entry per joint_trajectory point; poses are in the Scene's header.frame_id.
string id                                   # unique within a candidate set, e.g. "rrtconnect_s3_0007"
string scene_id                             # Scene.id of the task this trajectory was made for
string generator                            # which sampler strategy made it, e.g. "rrt_connect", "via_tilted"
trajectory_msgs/JointTrajectory joint_trajectory  # timed joint path; time_from_start from URDF velocity limits
geometry_msgs/Pose[] object_poses           # held object's centre pose at each waypoint
geometry_msgs/Pose[] tool_poses             # tool (tip link) pose at each waypoint
geometry_msgs/Point[] shoulder_positions    # shoulder joint origin at each waypoint
geometry_msgs/Point[] elbow_positions       # elbow joint origin at each waypoint
geometry_msgs/Point[] wrist_positions       # wrist joint origin at each waypoint
