<?xml version="1.0"?>
<!-- Unitree Go2 model for go2_sim_bullet (written for this project from the Go2's published
     dimensions, masses, joint limits and torque limits). Used both by the Bullet simulator
     and by robot_state_publisher (robot_description). Inertias are diagonal in each link's
     centre-of-mass frame (inertial rpy = 0), which the URDF->btMultiBody builder requires. -->
<robot name="go2">
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="grey"><color rgba="0.6 0.6 0.62 1"/></material>
  <link name="base">
    <inertial><origin xyz="0.021112 0 -0.005366" rpy="0 0 0"/><mass value="6.921"/>
      <inertia ixx="0.02448" ixy="0" ixz="0" iyy="0.098077" iyz="0" izz="0.107"/></inertial>
    <visual><geometry><box size="0.3762 0.0935 0.114"/></geometry><material name="grey"/></visual>
    <collision><geometry><box size="0.3762 0.0935 0.114"/></geometry></collision>
  </link>
  <!-- FR: front right leg -->
  <joint name="FR_hip_joint" type="revolute">
    <origin xyz="0.1934 -0.0465 0" rpy="0 0 0"/><parent link="base"/><child link="FR_hip"/>
    <axis xyz="1 0 0"/><limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="FR_hip">
    <inertial><origin xyz="-0.0054 -0.00194 -0.000105" rpy="0 0 0"/><mass value="0.678"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.000884" iyz="0" izz="0.000596"/></inertial>
    <visual><origin xyz="0 -0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 -0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry></collision>
  </link>
  <joint name="FR_thigh_joint" type="revolute">
    <origin xyz="0 -0.0955 0" rpy="0 0 0"/><parent link="FR_hip"/><child link="FR_thigh"/>
    <axis xyz="0 1 0"/><limit lower="-1.5708" upper="3.4907" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="FR_thigh">
    <inertial><origin xyz="-0.00374 0.0223 -0.0327" rpy="0 0 0"/><mass value="1.152"/>
      <inertia ixx="0.00584" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.00103"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry></collision>
  </link>
  <joint name="FR_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="FR_thigh"/><child link="FR_calf"/>
    <axis xyz="0 1 0"/><limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.7"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="FR_calf">
    <inertial><origin xyz="0.00548 0 -0.115" rpy="0 0 0"/><mass value="0.154"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0000329"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><cylinder radius="0.012" length="0.18"/></geometry><material name="dark"/></visual>
    <!-- knee sphere: with the foot sphere it forms one tapered capsule along the shin -->
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision>
  </link>
  <joint name="FR_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="FR_calf"/><child link="FR_foot"/>
  </joint>
  <link name="FR_foot">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.04"/>
      <inertia ixx="0.0000096" ixy="0" ixz="0" iyy="0.0000096" iyz="0" izz="0.0000096"/></inertial>
    <visual><geometry><sphere radius="0.022"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <!-- FL: front left leg -->
  <joint name="FL_hip_joint" type="revolute">
    <origin xyz="0.1934 0.0465 0" rpy="0 0 0"/><parent link="base"/><child link="FL_hip"/>
    <axis xyz="1 0 0"/><limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="FL_hip">
    <inertial><origin xyz="-0.0054 0.00194 -0.000105" rpy="0 0 0"/><mass value="0.678"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.000884" iyz="0" izz="0.000596"/></inertial>
    <visual><origin xyz="0 0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry></collision>
  </link>
  <joint name="FL_thigh_joint" type="revolute">
    <origin xyz="0 0.0955 0" rpy="0 0 0"/><parent link="FL_hip"/><child link="FL_thigh"/>
    <axis xyz="0 1 0"/><limit lower="-1.5708" upper="3.4907" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="FL_thigh">
    <inertial><origin xyz="-0.00374 -0.0223 -0.0327" rpy="0 0 0"/><mass value="1.152"/>
      <inertia ixx="0.00584" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.00103"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry></collision>
  </link>
  <joint name="FL_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="FL_thigh"/><child link="FL_calf"/>
    <axis xyz="0 1 0"/><limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.7"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="FL_calf">
    <inertial><origin xyz="0.00548 0 -0.115" rpy="0 0 0"/><mass value="0.154"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0000329"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><cylinder radius="0.012" length="0.18"/></geometry><material name="dark"/></visual>
    <!-- knee sphere: with the foot sphere it forms one tapered capsule along the shin -->
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision>
  </link>
  <joint name="FL_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="FL_calf"/><child link="FL_foot"/>
  </joint>
  <link name="FL_foot">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.04"/>
      <inertia ixx="0.0000096" ixy="0" ixz="0" iyy="0.0000096" iyz="0" izz="0.0000096"/></inertial>
    <visual><geometry><sphere radius="0.022"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <!-- RR: rear right leg -->
  <joint name="RR_hip_joint" type="revolute">
    <origin xyz="-0.1934 -0.0465 0" rpy="0 0 0"/><parent link="base"/><child link="RR_hip"/>
    <axis xyz="1 0 0"/><limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="RR_hip">
    <inertial><origin xyz="0.0054 -0.00194 -0.000105" rpy="0 0 0"/><mass value="0.678"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.000884" iyz="0" izz="0.000596"/></inertial>
    <visual><origin xyz="0 -0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 -0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry></collision>
  </link>
  <joint name="RR_thigh_joint" type="revolute">
    <origin xyz="0 -0.0955 0" rpy="0 0 0"/><parent link="RR_hip"/><child link="RR_thigh"/>
    <axis xyz="0 1 0"/><limit lower="-0.5236" upper="4.5379" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="RR_thigh">
    <inertial><origin xyz="-0.00374 0.0223 -0.0327" rpy="0 0 0"/><mass value="1.152"/>
      <inertia ixx="0.00584" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.00103"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry></collision>
  </link>
  <joint name="RR_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="RR_thigh"/><child link="RR_calf"/>
    <axis xyz="0 1 0"/><limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.7"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="RR_calf">
    <inertial><origin xyz="0.00548 0 -0.115" rpy="0 0 0"/><mass value="0.154"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0000329"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><cylinder radius="0.012" length="0.18"/></geometry><material name="dark"/></visual>
    <!-- knee sphere: with the foot sphere it forms one tapered capsule along the shin -->
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision>
  </link>
  <joint name="RR_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="RR_calf"/><child link="RR_foot"/>
  </joint>
  <link name="RR_foot">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.04"/>
      <inertia ixx="0.0000096" ixy="0" ixz="0" iyy="0.0000096" iyz="0" izz="0.0000096"/></inertial>
    <visual><geometry><sphere radius="0.022"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <!-- RL: rear left leg -->
  <joint name="RL_hip_joint" type="revolute">
    <origin xyz="-0.1934 0.0465 0" rpy="0 0 0"/><parent link="base"/><child link="RL_hip"/>
    <axis xyz="1 0 0"/><limit lower="-1.0472" upper="1.0472" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="RL_hip">
    <inertial><origin xyz="0.0054 0.00194 -0.000105" rpy="0 0 0"/><mass value="0.678"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.000884" iyz="0" izz="0.000596"/></inertial>
    <visual><origin xyz="0 0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0.080 0" rpy="1.5708 0 0"/><geometry><cylinder radius="0.046" length="0.04"/></geometry></collision>
  </link>
  <joint name="RL_thigh_joint" type="revolute">
    <origin xyz="0 0.0955 0" rpy="0 0 0"/><parent link="RL_hip"/><child link="RL_thigh"/>
    <axis xyz="0 1 0"/><limit lower="-0.5236" upper="4.5379" effort="23.7" velocity="30.1"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="RL_thigh">
    <inertial><origin xyz="-0.00374 -0.0223 -0.0327" rpy="0 0 0"/><mass value="1.152"/>
      <inertia ixx="0.00584" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.00103"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><box size="0.034 0.0245 0.213"/></geometry></collision>
  </link>
  <joint name="RL_calf_joint" type="revolute">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="RL_thigh"/><child link="RL_calf"/>
    <axis xyz="0 1 0"/><limit lower="-2.7227" upper="-0.83776" effort="45.43" velocity="15.7"/>
    <dynamics damping="0.0" friction="0.0"/>
  </joint>
  <link name="RL_calf">
    <inertial><origin xyz="0.00548 0 -0.115" rpy="0 0 0"/><mass value="0.154"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.0011" iyz="0" izz="0.0000329"/></inertial>
    <visual><origin xyz="0 0 -0.1065" rpy="0 0 0"/><geometry><cylinder radius="0.012" length="0.18"/></geometry><material name="dark"/></visual>
    <!-- knee sphere: with the foot sphere it forms one tapered capsule along the shin -->
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.016"/></geometry></collision>
  </link>
  <joint name="RL_foot_joint" type="fixed">
    <origin xyz="0 0 -0.213" rpy="0 0 0"/><parent link="RL_calf"/><child link="RL_foot"/>
  </joint>
  <link name="RL_foot">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.04"/>
      <inertia ixx="0.0000096" ixy="0" ixz="0" iyy="0.0000096" iyz="0" izz="0.0000096"/></inertial>
    <visual><geometry><sphere radius="0.022"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.022"/></geometry></collision>
  </link>
  <!-- Sensors on the head. Lidar level on top of the head; camera at the face; IMU near the trunk centre. -->
  <joint name="lidar_joint" type="fixed"><origin xyz="0.22 0 0.11" rpy="0 0 0"/><parent link="base"/><child link="lidar_link"/></joint>
  <link name="lidar_link">
    <visual><geometry><cylinder radius="0.038" length="0.06"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="camera_joint" type="fixed"><origin xyz="0.326 0 0.043" rpy="0 0 0"/><parent link="base"/><child link="camera_link"/></joint>
  <link name="camera_link">
    <visual><geometry><box size="0.01 0.06 0.02"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="camera_optical_joint" type="fixed"><origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/><parent link="camera_link"/><child link="camera_optical_frame"/></joint>
  <link name="camera_optical_frame"/>
  <joint name="imu_joint" type="fixed"><origin xyz="-0.02557 0 0.04232" rpy="0 0 0"/><parent link="base"/><child link="imu_link"/></joint>
  <link name="imu_link"/>
</robot>
