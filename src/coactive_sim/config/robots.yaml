# The URDF chain each task suite's robot plans with (Scene::robot -> model), and its robot config (acceleration
# limits for the timing, arm links; optional; the file launch/robot.launch loads). Paths are relative to the repository.
robots:
  baxter: {urdf: urdf/baxter.urdf, base_link: base, tip_link: right_gripper, config: urdf/baxter_config.yaml}
  pr2: {urdf: urdf/pr2.urdf, base_link: base_link, tip_link: r_gripper_tool_frame, config: urdf/pr2_config.yaml}
