<?xml version="1.0"?>
<robot name="train_017">
  <link name="base">
    <inertial><origin xyz="-0.03577 0.00000 0.23513" rpy="0 0 0"/><mass value="10.92090"/><inertia ixx="0.499561" ixy="0" ixz="0" iyy="0.460966" iyz="0" izz="0.474814"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50908" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50908" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.25805 0.25829" rpy="0 0 0"/><geometry><box size="0.48955 0.01500 0.51658"/></geometry></visual>
    <collision><origin xyz="0.00000 0.25805 0.25829" rpy="0 0 0"/><geometry><box size="0.48955 0.01500 0.51658"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.25805 0.25829" rpy="0 0 0"/><geometry><box size="0.48955 0.01500 0.51658"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.25805 0.25829" rpy="0 0 0"/><geometry><box size="0.48955 0.01500 0.51658"/></geometry></collision>
    <visual><origin xyz="-0.23728 0.00000 0.25829" rpy="0 0 0"/><geometry><box size="0.01500 0.53110 0.51658"/></geometry></visual>
    <collision><origin xyz="-0.23728 0.00000 0.25829" rpy="0 0 0"/><geometry><box size="0.01500 0.53110 0.51658"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06912" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06912" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.28535" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.28535" rpy="0 0 0"/><geometry><box size="0.48955 0.53110 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.23376 0.00000 -0.03215" rpy="0 0 0"/><mass value="4.28077"/><inertia ixx="0.102029" ixy="0" ixz="0" iyy="0.090863" iyz="0" izz="0.165138"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49710 0.19723"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49710 0.19723"/></geometry></collision>
    <visual><origin xyz="-0.23978 0.00000 -0.08312" rpy="0 0 0"/><geometry><box size="0.44955 0.49110 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23978 0.00000 -0.08312" rpy="0 0 0"/><geometry><box size="0.44955 0.49110 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23978 0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></visual>
    <collision><origin xyz="-0.23978 0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></collision>
    <visual><origin xyz="-0.23978 -0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></visual>
    <collision><origin xyz="-0.23978 -0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></collision>
    <visual><origin xyz="-0.45705 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49110 0.18123"/></geometry></visual>
    <collision><origin xyz="-0.45705 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49110 0.18123"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01689 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01736"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.01689 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01529" length="0.03379"/></geometry></visual>
    <collision><origin xyz="0.01689 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01529" length="0.03379"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.23376 0.00000 -0.03215" rpy="0 0 0"/><mass value="4.28077"/><inertia ixx="0.102029" ixy="0" ixz="0" iyy="0.090863" iyz="0" izz="0.165138"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49710 0.19723"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49710 0.19723"/></geometry></collision>
    <visual><origin xyz="-0.23978 0.00000 -0.08312" rpy="0 0 0"/><geometry><box size="0.44955 0.49110 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23978 0.00000 -0.08312" rpy="0 0 0"/><geometry><box size="0.44955 0.49110 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23978 0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></visual>
    <collision><origin xyz="-0.23978 0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></collision>
    <visual><origin xyz="-0.23978 -0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></visual>
    <collision><origin xyz="-0.23978 -0.23805 0.00000" rpy="0 0 0"/><geometry><box size="0.44955 0.01500 0.18123"/></geometry></collision>
    <visual><origin xyz="-0.45705 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49110 0.18123"/></geometry></visual>
    <collision><origin xyz="-0.45705 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49110 0.18123"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.02007 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03200"/><inertia ixx="0.000009" ixy="0" ixz="0" iyy="0.000009" iyz="0" izz="0.000009"/></inertial>
    <visual><origin xyz="0.02007 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01904" length="0.04015"/></geometry></visual>
    <collision><origin xyz="0.02007 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01904" length="0.04015"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.24478 0.00000 0.17723" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.38212" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.01174" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.24478 0.00000 0.39346" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.38212" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.03746" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
