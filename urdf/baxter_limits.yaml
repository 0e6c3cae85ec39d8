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
