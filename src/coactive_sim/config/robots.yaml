# The URDF chain each task suite's robot plans with (Scene::robot -> model), and its limits file (acceleration
# limits for the timing; optional). Paths are relative to the repository.
robots:
  baxter: {urdf: urdf/baxter.urdf, base_link: base, tip_link: right_gripper, limits: urdf/baxter_limits.yaml}
  pr2: {urdf: urdf/pr2.urdf, base_link: base_link, tip_link: r_gripper_tool_frame, limits: urdf/pr2_limits.yaml}
