<?xml version="1.0"?>
<!--
  coactive's Baxter model: primitive geometry only, no meshes.

  Kinematics: the joint names, joint origins, axes and limits (lower, upper, velocity, effort) of both arms and
  the head pan are those of Rethink Robotics' baxter.urdf (../shared/reference/baxter.urdf); the right-arm chain
  base -> torso -> right_arm_mount -> ... -> right_wrist -> right_hand -> right_gripper_base -> right_gripper
  reproduces its forward kinematics (checked by test_robot_model).

  Geometry: the reference's collision primitives for the arm links (cylinders of radius 0.06 on the joint axes,
  the hand cylinder, the gripper boxes) and its two head spheres, with three changes to avoid self-contact of
  non-adjacent links inside the joint limits (noted at the links). The torso and the pedestal, which are meshes in
  the reference, are approximated by boxes here. Visual geometry repeats the collision primitives, plus two
  visual-only gripper fingers (they carry no collision, so a held object between them is not in contact).

  For the right-arm planner everything outside its chain is a static obstacle: the torso, pedestal, head and the
  left arm at its zero configuration. Frames: base is at the torso origin on top of the pedestal, x forward,
  z up; the floor is about 0.93 m below base.
-->
<robot name="baxter">
  <material name="baxter_red"><color rgba="0.62 0.08 0.08 1"/></material>
  <material name="baxter_dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="baxter_grey"><color rgba="0.55 0.55 0.58 1"/></material>
  <material name="baxter_screen"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="baxter_silver"><color rgba="0.78 0.78 0.8 1"/></material>
  <material name="baxter_glass"><color rgba="0.8 0.3 0.3 0.25"/></material>
  <link name="base"/>
  <!-- torso: a box from the hips to below the head, between the shoulders -->
  <link name="torso">
    <visual>
      <origin xyz="-0.07 0 0.285" rpy="0 0 0"/>
      <geometry><box size="0.3 0.32 0.67"/></geometry>
      <material name="baxter_silver"/>
    </visual>
    <collision>
      <origin xyz="-0.07 0 0.285" rpy="0 0 0"/>
      <geometry><box size="0.3 0.32 0.67"/></geometry>
    </collision>
  </link>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- pedestal column down to the base plate -->
  <link name="pedestal">
    <visual>
      <origin xyz="-0.05 0 -0.47" rpy="0 0 0"/>
      <geometry><box size="0.28 0.28 0.84"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.05 0 -0.47" rpy="0 0 0"/>
      <geometry><box size="0.28 0.28 0.84"/></geometry>
    </collision>
  </link>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="torso"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pedestal_feet">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.8 0.8 0.05"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.8 0.8 0.05"/></geometry>
    </collision>
  </link>
  <joint name="pedestal_feet_fixed" type="fixed">
    <parent link="pedestal"/>
    <child link="pedestal_feet"/>
    <origin xyz="-0.05 0 -0.905" rpy="0 0 0"/>
  </joint>
  <!-- head: the screen as a box; the reference's two head spheres (collision_head_link_1/2) enclose the head -->
  <link name="head">
    <visual>
      <origin xyz="0.12 0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.26 0.18"/></geometry>
      <material name="baxter_screen"/>
    </visual>
    <collision>
      <origin xyz="0.12 0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.26 0.18"/></geometry>
    </collision>
  </link>
  <joint name="head_pan" type="revolute">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0.06 0 0.686" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="10000" effort="50000"/>
  </joint>
  <link name="collision_head_link_1">
    <visual>
      <origin xyz="-0.07 -0.04 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
      <material name="baxter_glass"/>
    </visual>
    <collision>
      <origin xyz="-0.07 -0.04 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>
  <joint name="collision_head_1" type="fixed">
    <parent link="base"/>
    <child link="collision_head_link_1"/>
    <origin xyz="0.11 0 0.75" rpy="0 0 0"/>
  </joint>
  <link name="collision_head_link_2">
    <visual>
      <origin xyz="-0.07 0.04 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
      <material name="baxter_glass"/>
    </visual>
    <collision>
      <origin xyz="-0.07 0.04 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>
  <joint name="collision_head_2" type="fixed">
    <parent link="base"/>
    <child link="collision_head_link_2"/>
    <origin xyz="0.11 0 0.75" rpy="0 0 0"/>
  </joint>
  <link name="sonar_ring">
    <visual>
      <origin xyz="-0.0347 0 0.00953" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.01"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0347 0 0.00953" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.01"/></geometry>
    </collision>
  </link>
  <joint name="sonar_s0" type="fixed">
    <parent link="torso"/>
    <child link="sonar_ring"/>
    <origin xyz="0.0947 0 0.817" rpy="0 0 0"/>
  </joint>
  <!-- ==================== right arm ==================== -->
  <link name="right_arm_mount"/>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>
  <link name="right_upper_shoulder">
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
  </link>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50.0"/>
  </joint>
  <link name="right_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" velocity="1.5" effort="100.0"/>
  </joint>
  <link name="right_upper_elbow">
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.1415" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.1415" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
  </link>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50.0"/>
  </joint>
  <link name="right_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" velocity="1.5" effort="50.0"/>
  </joint>
  <link name="right_upper_forearm">
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
  </joint>
  <link name="right_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="15.0"/>
  </joint>
  <link name="right_wrist">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
  </joint>
  <link name="right_hand">
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
    </collision>
  </link>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_base">
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.025 0.075 0.035"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.025 0.075 0.035"/></geometry>
    </collision>
  </link>
  <joint name="right_gripper_base" type="fixed">
    <parent link="right_hand"/>
    <child link="right_gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.045 0.045" rpy="0 0 0"/>
      <geometry><box size="0.012 0.016 0.09"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.045 0.045" rpy="0 0 0"/>
      <geometry><box size="0.012 0.016 0.09"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>
  <joint name="right_endpoint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <!-- ==================== left arm ==================== -->
  <link name="left_arm_mount"/>
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/>
  </joint>
  <link name="left_upper_shoulder">
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
  </link>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50.0"/>
  </joint>
  <link name="left_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" velocity="1.5" effort="100.0"/>
  </joint>
  <link name="left_upper_elbow">
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.1415" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.1415" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
  </link>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50.0"/>
  </joint>
  <link name="left_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" velocity="1.5" effort="50.0"/>
  </joint>
  <link name="left_upper_forearm">
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
  </joint>
  <link name="left_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="15.0"/>
  </joint>
  <link name="left_wrist">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
      <material name="baxter_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
  </joint>
  <link name="left_hand">
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
      <material name="baxter_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
    </collision>
  </link>
  <joint name="left_hand" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper_base">
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.025 0.075 0.035"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.025 0.075 0.035"/></geometry>
    </collision>
  </link>
  <joint name="left_gripper_base" type="fixed">
    <parent link="left_hand"/>
    <child link="left_gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.045 0.045" rpy="0 0 0"/>
      <geometry><box size="0.012 0.016 0.09"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.045 0.045" rpy="0 0 0"/>
      <geometry><box size="0.012 0.016 0.09"/></geometry>
      <material name="baxter_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>
  <joint name="left_endpoint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="left_gripper"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
</robot>
