<?xml version="1.0"?>
<robot name="train_004">
  <link name="base">
    <inertial><origin xyz="-0.03273 0.00000 0.29668" rpy="0 0 0"/><mass value="10.55603"/><inertia ixx="0.595203" ixy="0" ixz="0" iyy="0.437427" iyz="0" izz="0.381892"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.60067" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.60067" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.26942 0.30409" rpy="0 0 0"/><geometry><box size="0.35691 0.01500 0.60817"/></geometry></visual>
    <collision><origin xyz="0.00000 0.26942 0.30409" rpy="0 0 0"/><geometry><box size="0.35691 0.01500 0.60817"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.26942 0.30409" rpy="0 0 0"/><geometry><box size="0.35691 0.01500 0.60817"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.26942 0.30409" rpy="0 0 0"/><geometry><box size="0.35691 0.01500 0.60817"/></geometry></collision>
    <visual><origin xyz="-0.17096 0.00000 0.30409" rpy="0 0 0"/><geometry><box size="0.01500 0.55385 0.60817"/></geometry></visual>
    <collision><origin xyz="-0.17096 0.00000 0.30409" rpy="0 0 0"/><geometry><box size="0.01500 0.55385 0.60817"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.12659" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.12659" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.28212" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.28212" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.43765" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.43765" rpy="0 0 0"/><geometry><box size="0.35691 0.55385 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.16693 0.00000 -0.02309" rpy="0 0 0"/><mass value="2.79106"/><inertia ixx="0.067190" ixy="0" ixz="0" iyy="0.029959" iyz="0" izz="0.088478"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51985 0.13653"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51985 0.13653"/></geometry></collision>
    <visual><origin xyz="-0.17346 0.00000 -0.05276" rpy="0 0 0"/><geometry><box size="0.31691 0.51385 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17346 0.00000 -0.05276" rpy="0 0 0"/><geometry><box size="0.31691 0.51385 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17346 0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.17346 0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></collision>
    <visual><origin xyz="-0.17346 -0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.17346 -0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></collision>
    <visual><origin xyz="-0.32441 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51385 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.32441 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51385 0.12053"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04312 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04520"/><inertia ixx="0.000091" ixy="0" ixz="0" iyy="0.000015" iyz="0" izz="0.000103"/></inertial>
    <visual><origin xyz="0.05083 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01762 0.15412 0.01762"/></geometry></visual>
    <collision><origin xyz="0.05083 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01762 0.15412 0.01762"/></geometry></collision>
    <visual><origin xyz="0.02101 0.05944 0.00000" rpy="0 0 0"/><geometry><box size="0.04202 0.01410 0.01410"/></geometry></visual>
    <collision><origin xyz="0.02101 0.05944 0.00000" rpy="0 0 0"/><geometry><box size="0.04202 0.01410 0.01410"/></geometry></collision>
    <visual><origin xyz="0.02101 -0.05944 0.00000" rpy="0 0 0"/><geometry><box size="0.04202 0.01410 0.01410"/></geometry></visual>
    <collision><origin xyz="0.02101 -0.05944 0.00000" rpy="0 0 0"/><geometry><box size="0.04202 0.01410 0.01410"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.16693 0.00000 -0.02309" rpy="0 0 0"/><mass value="2.79106"/><inertia ixx="0.067190" ixy="0" ixz="0" iyy="0.029959" iyz="0" izz="0.088478"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51985 0.13653"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51985 0.13653"/></geometry></collision>
    <visual><origin xyz="-0.17346 0.00000 -0.05276" rpy="0 0 0"/><geometry><box size="0.31691 0.51385 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17346 0.00000 -0.05276" rpy="0 0 0"/><geometry><box size="0.31691 0.51385 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17346 0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.17346 0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></collision>
    <visual><origin xyz="-0.17346 -0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.17346 -0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></collision>
    <visual><origin xyz="-0.32441 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51385 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.32441 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51385 0.12053"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03279 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02578"/><inertia ixx="0.000018" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000022"/></inertial>
    <visual><origin xyz="0.04047 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01679 0.08962 0.01679"/></geometry></visual>
    <collision><origin xyz="0.04047 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01679 0.08962 0.01679"/></geometry></collision>
    <visual><origin xyz="0.01604 0.02802 0.00000" rpy="0 0 0"/><geometry><box size="0.03208 0.01343 0.01343"/></geometry></visual>
    <collision><origin xyz="0.01604 0.02802 0.00000" rpy="0 0 0"/><geometry><box size="0.03208 0.01343 0.01343"/></geometry></collision>
    <visual><origin xyz="0.01604 -0.02802 0.00000" rpy="0 0 0"/><geometry><box size="0.03208 0.01343 0.01343"/></geometry></visual>
    <collision><origin xyz="0.01604 -0.02802 0.00000" rpy="0 0 0"/><geometry><box size="0.03208 0.01343 0.01343"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.16693 0.00000 -0.02309" rpy="0 0 0"/><mass value="2.79106"/><inertia ixx="0.067190" ixy="0" ixz="0" iyy="0.029959" iyz="0" izz="0.088478"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51985 0.13653"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51985 0.13653"/></geometry></collision>
    <visual><origin xyz="-0.17346 0.00000 -0.05276" rpy="0 0 0"/><geometry><box size="0.31691 0.51385 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17346 0.00000 -0.05276" rpy="0 0 0"/><geometry><box size="0.31691 0.51385 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17346 0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.17346 0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></collision>
    <visual><origin xyz="-0.17346 -0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.17346 -0.24942 0.00000" rpy="0 0 0"/><geometry><box size="0.31691 0.01500 0.12053"/></geometry></collision>
    <visual><origin xyz="-0.32441 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51385 0.12053"/></geometry></visual>
    <collision><origin xyz="-0.32441 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51385 0.12053"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.03165 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01787"/><inertia ixx="0.000013" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000016"/></inertial>
    <visual><origin xyz="0.03863 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01388 0.09185 0.01388"/></geometry></visual>
    <collision><origin xyz="0.03863 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01388 0.09185 0.01388"/></geometry></collision>
    <visual><origin xyz="0.01585 0.03204 0.00000" rpy="0 0 0"/><geometry><box size="0.03169 0.01111 0.01111"/></geometry></visual>
    <collision><origin xyz="0.01585 0.03204 0.00000" rpy="0 0 0"/><geometry><box size="0.03169 0.01111 0.01111"/></geometry></collision>
    <visual><origin xyz="0.01585 -0.03204 0.00000" rpy="0 0 0"/><geometry><box size="0.03169 0.01111 0.01111"/></geometry></visual>
    <collision><origin xyz="0.01585 -0.03204 0.00000" rpy="0 0 0"/><geometry><box size="0.03169 0.01111 0.01111"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.17846 0.00000 0.20436" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26938" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.01450" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.17846 0.00000 0.35988" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26938" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.03348" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.17846 0.00000 0.51541" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26938" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.00208" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
