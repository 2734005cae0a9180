<?xml version="1.0"?>
<robot name="quadruped">
  <link name="torso">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 0.0"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
      <material name="torso-colour"><color rgba="0.85 0.65 0.3 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 0.0"/>
      <geometry><box size="0.3 0.2 0.1"/></geometry>
    </collision>
  </link>
  <link name="RF-prox">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.13 -0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
      <material name="RF-prox-colour"><color rgba="0.85 0.212 0.17 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.13 -0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RF-hip" type="continuous">
    <parent link="torso"/>
    <child link="RF-prox"/>
    <origin xyz="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="RF-dist">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
      <material name="RF-dist-colour"><color rgba="0.55 0.138 0.11 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RF-knee" type="continuous">
    <parent link="RF-prox"/>
    <child link="RF-dist"/>
    <origin xyz="0.13 -0.08 -0.10500000000000001"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="LF-prox">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.13 0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
      <material name="LF-prox-colour"><color rgba="0.17 0.383 0.85 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.13 0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="LF-hip" type="continuous">
    <parent link="torso"/>
    <child link="LF-prox"/>
    <origin xyz="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="LF-dist">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
      <material name="LF-dist-colour"><color rgba="0.11 0.248 0.55 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="LF-knee" type="continuous">
    <parent link="LF-prox"/>
    <child link="LF-dist"/>
    <origin xyz="0.13 0.08 -0.10500000000000001"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="RH-prox">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="-0.13 -0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
      <material name="RH-prox-colour"><color rgba="0.85 0.212 0.17 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.13 -0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RH-hip" type="continuous">
    <parent link="torso"/>
    <child link="RH-prox"/>
    <origin xyz="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="RH-dist">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
      <material name="RH-dist-colour"><color rgba="0.55 0.138 0.11 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="RH-knee" type="continuous">
    <parent link="RH-prox"/>
    <child link="RH-dist"/>
    <origin xyz="-0.13 -0.08 -0.10500000000000001"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="LH-prox">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="-0.13 0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
      <material name="LH-prox-colour"><color rgba="0.17 0.383 0.85 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.13 0.08 -0.10500000000000001"/>
      <geometry><capsule length="0.05" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="LH-hip" type="continuous">
    <parent link="torso"/>
    <child link="LH-prox"/>
    <origin xyz="0.0 0.0 0.0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="LH-dist">
    <contact>
      <lateral_friction value="1.0"/>
      <inertia_scaling value="3.0"/>
    </contact>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
      <material name="LH-dist-colour"><color rgba="0.11 0.248 0.55 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 -0.08"/>
      <geometry><capsule length="0.02" radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="LH-knee" type="continuous">
    <parent link="LH-prox"/>
    <child link="LH-dist"/>
    <origin xyz="-0.13 0.08 -0.10500000000000001"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
