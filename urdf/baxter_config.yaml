# Robot config of baxter for coactive (launch/robot.launch loads it as the robot_config parameters; the
# evaluation reads it with coactive_planner's loadRobotConfig). Every key is optional.
#
# Joint acceleration limits of the Baxter right arm (rad/s^2), for the planner's timing (coactive_planner
# timeParameterize); URDFs carry no acceleration limits. Chosen by this project, conservatively, at about the
# velocity limit per second for the shoulder and elbow joints and half of it for the wrists (the URDF velocity
# limits are 1.5 / 1.5 / 1.5 / 1.5 / 4.0 / 4.0 / 4.0 rad/s); not measured on a robot. The timing uses
# velocity_scaling (0.5) of both limits.
acceleration_limits:
  right_s0: 1.5
  right_s1: 1.5
  right_e0: 1.5
  right_e1: 1.5
  right_w0: 2.0
  right_w1: 2.0
  right_w2: 2.0

# Links whose origins are the shoulder, elbow and wrist points of the learner's phi_robot features (SPEC section 4).
arm_links:
  shoulder: right_lower_shoulder
  elbow: right_lower_elbow
  wrist: right_lower_forearm
# Joints outside the planning chain, by name (radians); unlisted ones sit at 0 (clamped into their limits).
other_joint_positions: {}
# Rviz's fixed frame for this robot (the chain's base link, the scenes' frame_id).
rviz_fixed_frame: base
# executor_node (coactive_executor): the real robot's FollowJointTrajectory action (Baxter's joint trajectory action
# server for the right arm), the joints it drives, and goal tolerances (rad). The simulated Baxter serves the same
# action under the same name (baxter_sim_node reads executor/action), so one launch drives either.
executor:
  action: /robot/limb/right/follow_joint_trajectory
  controller_joints: [right_s0, right_s1, right_e0, right_e1, right_w0, right_w1, right_w2]
  goal_time_tolerance: 0.5
  goal_tolerance: {right_s0: 0.02, right_s1: 0.02, right_e0: 0.02, right_e1: 0.02, right_w0: 0.02, right_w1: 0.02, right_w2: 0.02}
