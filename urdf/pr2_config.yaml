# Robot config of pr2 for coactive (launch/robot.launch loads it as the robot_config parameters; the
# evaluation reads it with coactive_planner's loadRobotConfig). Every key is optional.
#
# Joint acceleration limits of the PR2-style right arm (rad/s^2), for the planner's timing (coactive_planner
# timeParameterize); URDFs carry no acceleration limits. Chosen by this project at about the velocity limit per
# second (the URDF velocity limits are 2.088 / 2.082 / 3.27 / 3.3 / 3.6 / 3.078 / 3.6 rad/s); not measured on a
# robot. The timing uses velocity_scaling (0.5) of both limits.
acceleration_limits:
  r_shoulder_pan_joint: 2.0
  r_shoulder_lift_joint: 2.0
  r_upper_arm_roll_joint: 3.0
  r_elbow_flex_joint: 3.0
  r_forearm_roll_joint: 3.5
  r_wrist_flex_joint: 3.0
  r_wrist_roll_joint: 3.5

# Links whose origins are the shoulder, elbow and wrist points of the learner's phi_robot features (SPEC section 4).
arm_links:
  shoulder: r_shoulder_lift_link
  elbow: r_elbow_flex_link
  wrist: r_wrist_flex_link
# Joints outside the planning chain, by name (radians); unlisted ones sit at 0 (clamped into their limits).
other_joint_positions: {}
# Rviz's fixed frame for this robot (the chain's base link, the scenes' frame_id).
rviz_fixed_frame: base_link
# executor_node (coactive_executor): the PR2 right arm controller's FollowJointTrajectory action.
executor:
  action: /r_arm_controller/follow_joint_trajectory
  controller_joints: [r_shoulder_pan_joint, r_shoulder_lift_joint, r_upper_arm_roll_joint, r_elbow_flex_joint, r_forearm_roll_joint, r_wrist_flex_joint, r_wrist_roll_joint]
