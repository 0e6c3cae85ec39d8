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
