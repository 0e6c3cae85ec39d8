<?xml version="1.0"?>
<!--
  coactive's PR2-style model: one 7-DoF right arm on a torso and a base, primitive geometry only, no meshes.

  Kinematics: joint names, origins, axes and limits (lower, upper, velocity, effort) are those of Willow Garage's
  pr2_description macros (../shared/reference/pr2/): shoulder.urdf.xacro (r_shoulder_pan_joint,
  r_shoulder_lift_joint, r_upper_arm_roll_joint), upper_arm.urdf.xacro (r_elbow_flex_joint, r_forearm_roll_joint),
  forearm.urdf.xacro (r_wrist_flex_joint, r_wrist_roll_joint), gripper.urdf.xacro (r_gripper_palm_joint,
  r_gripper_tool_joint), expanded for side="r", reflect=-1, VELOCITY_LIMIT_SCALE=0.6 (common.xacro):
    shoulder pan  [-pi/4-1.5, -pi/4+1.5] = [-2.2853981634, 0.7146018366], velocity 0.6*3.48 = 2.088
    shoulder lift [-0.5236, 1.3963],  velocity 0.6*3.47 = 2.082
    upper arm roll [-1.55-2.35, -1.55+2.35] = [-3.9, 0.8], velocity 0.6*5.45 = 3.27
    elbow flex    [-2.3213, 0.0],     velocity 0.6*5.5 = 3.3
    forearm roll  continuous,         velocity 0.6*6 = 3.6
    wrist flex    [-2.18, 0.0],       velocity 0.6*5.13 = 3.078
    wrist roll    continuous,         velocity 0.6*6 = 3.6
  The right shoulder mounts on torso_lift_link at (0, -0.188, 0) (pr2.urdf.xacro); torso_lift_link sits on
  base_link at (-0.05, 0, 0.739675) plus the torso lift (pr2.urdf.xacro, torso.urdf.xacro).
  The tip is r_gripper_tool_frame, 0.18 m along the palm x axis (between the fingertips).

  Geometry: the meshes of the macros are replaced by cylinders, spheres and boxes that approximate each link;
  where the macros give primitives (base laser box, bellow box, shoulder lift radius and length) they are used.
  Around the elbow and the wrist the tubes stop short of the joint and a sphere covers the joint, so that the
  forearm and the palm touch the upper arm / forearm only near the ends of the flex ranges. Visual geometry
  repeats the collision primitives, plus visual-only fingers (no collision, so a held object between them is not
  in contact). The base, torso, head and tilting laser are static obstacles for the arm planner. There is no left
  arm: at its zero configuration (how a planner holds joints outside its chain) it would stick straight out in
  front of the robot at shoulder height.

  Frames: base_link is 0.051 m above the floor (base_footprint_joint of base.urdf.xacro), x forward, z up.
-->
<robot name="pr2">
  <material name="pr2_white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="pr2_grey"><color rgba="0.45 0.45 0.48 1"/></material>
  <material name="pr2_dark"><color rgba="0.2 0.2 0.22 1"/></material>
  <material name="pr2_blue"><color rgba="0.1 0.25 0.6 1"/></material>
  <material name="pr2_green"><color rgba="0.15 0.5 0.2 1"/></material>
  <material name="pr2_red"><color rgba="0.7 0.1 0.1 1"/></material>
  <!-- base: a box over the casters (base_size_x/y of base.urdf.xacro), top 0.30 m above the floor -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.65 0.65 0.25"/></geometry>
      <material name="pr2_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.65 0.65 0.25"/></geometry>
    </collision>
  </link>
  <link name="base_laser_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.03"/></geometry>
      <material name="pr2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.03"/></geometry>
    </collision>
  </link>
  <joint name="base_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_laser_link"/>
    <origin xyz="0.275 0 0.252" rpy="0 0 0"/>
  </joint>
  <link name="base_bellow_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.37 0.3"/></geometry>
      <material name="pr2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.37 0.3"/></geometry>
    </collision>
  </link>
  <joint name="base_bellow_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_bellow_link"/>
    <origin xyz="-0.29 0 0.8" rpy="0 0 0"/>
  </joint>
  <!-- torso_lift_joint is prismatic in torso.urdf.xacro (0 to 0.33 m). Here it is FIXED at mid-travel, 0.165 m:
       the arm planner moves the seven arm joints only, and mid-travel puts the shoulder axes
       0.739675 + 0.165 = 0.904675 m above base_link (0.956 m above the floor), from where the arm
       reaches both a 0.75 m table and a 0.9 m kitchen counter with the object upright. -->
  <!-- torso: the spine behind and between the shoulders -->
  <link name="torso_lift_link">
    <visual>
      <origin xyz="-0.20 0 -0.33" rpy="0 0 0"/>
      <geometry><box size="0.28 0.3 0.95"/></geometry>
      <material name="pr2_white"/>
    </visual>
    <collision>
      <origin xyz="-0.20 0 -0.33" rpy="0 0 0"/>
      <geometry><box size="0.28 0.3 0.95"/></geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.904675" rpy="0 0 0"/>
  </joint>
  <!-- head and its sensor package as one box, above the head pan origin of pr2.urdf.xacro -->
  <link name="head_tilt_link">
    <visual>
      <origin xyz="0.04 0 0.09" rpy="0 0 0"/>
      <geometry><box size="0.22 0.34 0.16"/></geometry>
      <material name="pr2_grey"/>
    </visual>
    <collision>
      <origin xyz="0.04 0 0.09" rpy="0 0 0"/>
      <geometry><box size="0.22 0.34 0.16"/></geometry>
    </collision>
  </link>
  <joint name="head_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
  </joint>
  <link name="laser_tilt_mount_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.1 0.06"/></geometry>
      <material name="pr2_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.1 0.06"/></geometry>
    </collision>
  </link>
  <joint name="laser_tilt_mount_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="laser_tilt_mount_link"/>
    <origin xyz="0.09893 0 0.227" rpy="0 0 0"/>
  </joint>
  <!-- ==================== right arm ==================== -->
  <!-- shoulder housing below and behind the pan axis -->
  <link name="r_shoulder_pan_link">
    <visual>
      <origin xyz="-0.04 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.3"/></geometry>
      <material name="pr2_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.04 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2853981634" upper="0.7146018366" velocity="2.088" effort="30"/>
  </joint>
  <!-- shoulder_lift_radius / shoulder_lift_length of shoulder.urdf.xacro, on the lift axis (y) -->
  <link name="r_shoulder_lift_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1"/></geometry>
      <material name="pr2_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/>
    <child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" velocity="2.082" effort="30"/>
  </joint>
  <link name="r_upper_arm_roll_link"/>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/>
    <child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" velocity="3.27" effort="30"/>
  </joint>
  <!-- upper arm tube on the roll axis, from the shoulder lift cylinder to short of the elbow -->
  <link name="r_upper_arm_link">
    <visual>
      <origin xyz="0.215 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
      <material name="pr2_green"/>
    </visual>
    <collision>
      <origin xyz="0.215 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="r_upper_arm_joint" type="fixed">
    <parent link="r_upper_arm_roll_link"/>
    <child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_elbow_flex_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="pr2_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_link"/>
    <child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" velocity="3.3" effort="30"/>
  </joint>
  <link name="r_forearm_roll_link"/>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/>
    <child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit velocity="3.6" effort="30"/>
  </joint>
  <!-- forearm tube on the roll axis, between the elbow and the wrist spheres -->
  <link name="r_forearm_link">
    <visual>
      <origin xyz="0.175 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
      <material name="pr2_grey"/>
    </visual>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.05" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="r_forearm_joint" type="fixed">
    <parent link="r_forearm_roll_link"/>
    <child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_wrist_flex_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
      <material name="pr2_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_link"/>
    <child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" velocity="3.078" effort="10"/>
  </joint>
  <link name="r_wrist_roll_link"/>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/>
    <child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit velocity="3.6" effort="10"/>
  </joint>
  <!-- palm box; the fingers are visual only -->
  <link name="r_gripper_palm_link">
    <visual>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.05"/></geometry>
      <material name="pr2_red"/>
    </visual>
    <visual>
      <origin xyz="0.16 0.035 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.012 0.02"/></geometry>
      <material name="pr2_dark"/>
    </visual>
    <visual>
      <origin xyz="0.16 -0.035 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.012 0.02"/></geometry>
      <material name="pr2_dark"/>
    </visual>
    <collision>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/>
    <child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_tool_frame"/>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
</robot>
