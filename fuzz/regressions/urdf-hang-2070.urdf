<?xml version="1.0"?>
<!-- Saika-3-like humanoid for footplan. Generated dimensions; see docs/robot.md for the calibration. -->
<robot name="saika3">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.0061" iyz="0" izz="0.0136"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.12 0.2 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.12 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="l_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="8.66667e-05" iyz="0" izz="0.00012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.04"/></geometry>
    </visual>
  </link>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </visual>
  </link>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00464" ixy="0" ixz="0" iyy="0.00464" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.2"/></geometry>
    </visual>
  </link>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0033675" ixy="0" ixz="0" iyy="0.0033675" iyz="0" izz="0.000735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.2"/></geometry>
    </visual>
  </link>
  <link name="l_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.33333e-05" ixy="0" ixz="0" iyy="8.33333e-05" iyz="0" izz="8.33333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
    </visual>
  </link>
  <link name="l_foot">
    <inertial>
      <origin xyz="0 0.015 -0.076" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00068" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.00212"/>
    </inertial>
    <visual>
      <origin xyz="0 0.015 -0.076" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.015 -0.096" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.02"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="l_hip_yaw_link"/>
    <origin xyz="0.03 0.065 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="60" velocity="4"/>
  </joint>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.8" effort="60" velocity="4"/>
  </joint>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/>
    <child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.35" effort="60" velocity="4"/>
  </joint>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="60" velocity="4"/>
  </joint>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/>
    <child link="l_ankle_link"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="60" velocity="4"/>
  </joint>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_link"/>
    <child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.5" effort="60" velocity="4"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.66667e-05" ixy="0" ixz="0" iyy="8.66667e-05" iyz="0" izz="0.00012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.04"/></geometry>
    </visual>
  </link>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </visual>
  </link>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00464" ixy="0" ixz="0" iyy="0.00464" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.2"/></geometry>
    </visual>
  </link>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0033675" ixy="0" ixz="0" iyy="0.0033675" iyz="0" izz="0.000735"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.2"/></geometry>
    </visual>
  </link>
  <link name="r_ankle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.33333e-05" ixy="0" ixz="0" iyy="8.33333e-05" iyz="0" izz="8.33333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
    </visual>
  </link>
  <link name="r_foot">
    <inertial>
      <origin xyz="0 -0.015 -0.076" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00068" ixy="0" ixz="0" iyy="0.0018" iyz="0" izz="0.00212"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.015 -0.076" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.015 -0.096" rpy="0 0 0"/>
      <geometry><box size="0.18 0.1 0.02"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="r_hip_yaw_link"/>
    <origin xyz="0.03 -0.065 -0.06" rpy="0 0 0"/>  <limit lower="-0.5" upper="0.5" effort="60" velocity="4"/>
  </joint>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.5" effort="60" velocity="4"/>
  </joint>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/>
    <child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.35" effort="60" velocity="4"/>
  </joint>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="60" velocity="4"/>
  </joint>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/>
    <child link="r_ankle_link"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="60" velocity="4"/>
  </joint>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_link"/>
    <child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.8" effort="60" velocity="4"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.0615" ixy="0" ixz="0" iyy="0.0456667" iyz="0" izz="0.0321667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.14 0.24 0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.14 0.24 0.3"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed" type="fixed">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00283333" ixy="0" ixz="0" iyy="0.00283333" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.12 0.12 0.14"/></geometry>
    </collision>
  </link>
  <joint name="neck_fixed" type="fixed">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0.32" rpy="0 0 0"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00146" ixy="0" ixz="0" iyy="0.00146" iyz="0" izz="0.00036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.16"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_fixed" type="fixed">
    <parent link="torso"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0.19 0.3" rpy="0 0 0"/>
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.0547" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000482279" ixy="0" ixz="0" iyy="0.000482279" iyz="0" izz="0.000166667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0547" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.1094"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.01 -0.0547" rpy="0 0 0"/>
      <geometry><box size="0.05 0.07 0.1094"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow_fixed" type="fixed">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00146" ixy="0" ixz="0" iyy="0.00146" iyz="0" izz="0.00036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.16"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_fixed" type="fixed">
    <parent link="torso"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.19 0.3" rpy="0 0 0"/>
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.0547" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000482279" ixy="0" ixz="0" iyy="0.000482279" iyz="0" izz="0.000166667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0547" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.1094"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.01 -0.0547" rpy="0 0 0"/>
      <geometry><box size="0.05 0.07 0.1094"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow_fixed" type="fixed">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.16" rpy="0 0 0"/>
  </joint>
</robot>
